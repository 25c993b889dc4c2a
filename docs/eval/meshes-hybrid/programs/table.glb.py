import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: object
# part_1: body
create_curve(name='part_profile_1', control_points=[[0.0, 0.0, 0.0], [0.0181, 0.0, 0.0], [0.01486, 0.02269, 0.0], [0.01468, 0.1966, 0.0], [0.01737, 0.2078, 0.0], [0.0139, 0.2761, 0.0], [0.01064, 0.8473, 0.0], [0.008295, 0.9058, 0.0], [0.0, 0.9148, 0.0]], handle_type=[1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1])
bezier_rotation(name='body_1', profile_name='part_profile_1', location=[-0.1309, 0.4179, -0.1313], rotation=[0.708552, 0.705459, -0.011902, -0.01185], thickness=0.0)
transform_object('body_1', location=[0.00370614, -0.174615, -0.182378], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.01105)

# part_2: body
create_curve(name='part_profile_2', control_points=[[0.0, 0.0, 0.0], [0.009026, 0.00865, 0.0], [0.01007, 0.0321, 0.0], [0.01306, 0.5934, 0.0], [0.01787, 0.6633, 0.0], [0.01385, 0.6862, 0.0], [0.01768, 0.7089, 0.0], [0.01553, 0.9193, 0.0], [0.0, 0.9193, 0.0]], handle_type=[1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1])
bezier_rotation(name='body_2', profile_name='part_profile_2', location=[-0.1614, -0.4896, 0.1716], rotation=[0.691454, -0.722249, 0.010885, -0.01137], thickness=0.0)
transform_object('body_2', location=[0.00370614, -0.174615, -0.182378], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.01105)

# part_3: body
create_curve(name='part_profile_3', control_points=[[0.0, 0.0, 0.0], [0.009249, 0.00944, 0.0], [0.01813, 0.673, 0.0], [0.01513, 0.8894, 0.0], [0.0, 0.9009, 0.0]], handle_type=[1, 1, 1, 1, 0, 0, 1, 1, 1, 1])
bezier_rotation(name='body_3', profile_name='part_profile_3', location=[0.1378, -0.5, -0.1259], rotation=[0.705719, -0.708482, -0.002559, 0.002569], thickness=0.0)
transform_object('body_3', location=[0.00370614, -0.174615, -0.182378], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.01105)

# part_4: tube
create_curve(name='part_section_4', control_points=[[0.01098, -0.0150747, 0.0], [0.0124662, 0.0153376, 0.0], [-0.012264, 0.012082, 0.0], [-0.0128807, -0.00872837, 0.0]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=True, center='POINT')
create_curve(name='tube_4', profile_name='part_section_4', control_points=[[0.141714, -0.673162, -0.00969126], [0.139793, -0.0624896, -0.0323387], [0.115022, 0.0289091, -0.0690397], [0.136254, 0.119701, -0.0409326], [0.134536, 0.260237, -0.0504365]], points_radius=[0.591, 1.172, 2.238, 1.212, 1.075], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_5: rod
create_primitive(name='rod_5', primitive_type='cylinder', location=[-0.13966, 0.0263814, -0.184299], scale=[0.00990826, 0.00990826, 0.0777495], rotation=[0.0116004, 0.999931, -0.000400012, 0.00170005])

# part_6: cylinder
create_primitive(name='cylinder_6', primitive_type='cylinder', location=[-0.0799075, 0.0218317, -0.314926], scale=[0.00990826, 0.00980716, 0.0261861], rotation=[0.281897, 0.651093, 0.282297, 0.645693])

# part_7: rod
create_primitive(name='rod_7', primitive_type='cylinder', location=[0.0143221, 0.0216295, -0.315735], scale=[0.0100094, 0.00990826, 0.0710766], rotation=[0.469423, -0.529526, -0.464623, 0.532326])

# part_8: shell
create_curve(name='part_loop1_8', control_points=[[0.142725, 0.0316389, -0.256781], [0.149802, 0.0282013, -0.256306], [0.151016, 0.0208207, -0.256245], [0.148893, 0.0135411, -0.256407], [0.14131, 0.0110135, -0.256933], [0.134232, 0.0146533, -0.257398], [0.131705, 0.0221351, -0.25756], [0.13494, 0.0295157, -0.257317]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop2_8', control_points=[[0.140299, 0.0323466, -0.220343], [0.147174, 0.0290102, -0.220009], [0.149701, 0.0217306, -0.219726], [0.146264, 0.0147544, -0.219655], [0.138883, 0.0122268, -0.219848], [0.132008, 0.0157655, -0.220181], [0.130087, 0.0229439, -0.220454], [0.133322, 0.0295157, -0.220515]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop3_8', control_points=[[0.140804, 0.0330544, -0.183176], [0.14778, 0.0297179, -0.18318], [0.150207, 0.0223373, -0.18321], [0.147073, 0.0152599, -0.183248], [0.139692, 0.0127323, -0.183271], [0.132615, 0.0160688, -0.183268], [0.130289, 0.0234494, -0.183238], [0.133525, 0.0304256, -0.1832]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop4_8', control_points=[[0.140501, 0.0344698, -0.146304], [0.147275, 0.0309312, -0.146162], [0.150106, 0.0237527, -0.146132], [0.14687, 0.0165743, -0.146243], [0.139389, 0.0140467, -0.146415], [0.132412, 0.0174842, -0.146557], [0.130087, 0.0248649, -0.146577], [0.13312, 0.0319422, -0.146476]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop5_8', control_points=[[0.140602, 0.0345709, -0.111676], [0.147679, 0.0314367, -0.11204], [0.15051, 0.024056, -0.112201], [0.147174, 0.0166754, -0.11206], [0.139389, 0.0141478, -0.111676], [0.13221, 0.0176864, -0.111302], [0.130087, 0.0251682, -0.11117], [0.133525, 0.0319422, -0.111322]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
rebase_object('part_loop1_8', location=[0.00370614, -0.174615, -0.182378], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.01105)
rebase_object('part_loop2_8', location=[0.00370614, -0.174615, -0.182378], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.01105)
rebase_object('part_loop3_8', location=[0.00370614, -0.174615, -0.182378], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.01105)
rebase_object('part_loop4_8', location=[0.00370614, -0.174615, -0.182378], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.01105)
rebase_object('part_loop5_8', location=[0.00370614, -0.174615, -0.182378], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.01105)
transform_object(['part_loop1_8', 'part_loop2_8', 'part_loop3_8', 'part_loop4_8', 'part_loop5_8'], location=[-0.00366565, 0.172707, 0.180385], rotation=[1.0, 0.0, 0.0, 0.0], scale=0.989073)
bridge_edge_loops(name='shell_8', profile_name=['part_loop1_8', 'part_loop2_8', 'part_loop3_8', 'part_loop4_8', 'part_loop5_8'], number_cuts=8, smoothness=0.5, interpolation='PATH', fill_caps='both')
transform_object('shell_8', location=[0.00370614, -0.174615, -0.182378], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.01105)

# part_9: cylinder
create_primitive(name='cylinder_9', primitive_type='cylinder', location=[-0.139964, 0.0285046, -0.0919905], scale=[0.0100094, 0.0100094, 0.0257817], rotation=[0.707109, -0.00700009, -0.00930012, -0.707009])

# part_10: rod
create_primitive(name='rod_10', primitive_type='cylinder', location=[0.00455209, 0.0281002, -0.0356752], scale=[0.00996589, 0.00996994, 0.0664157], rotation=[0.566735, -0.425406, -0.561624, 0.427106])

# part_11: tube
create_curve(name='part_section_11', control_points=[[-0.0140738, 0.00761015, 0.0], [-0.0145995, -0.00856155, 0.0], [-0.000837451, -0.0167935, 0.0], [0.0140333, -0.00910751, 0.0], [0.014276, 0.00716125, 0.0], [-0.00055092, 0.016197, 0.0]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=True, center='POINT')
create_arc_by_3Dpoints(name='tube_11', profile_name='part_section_11', control_points=[[0.133424, 0.29077, -0.315028], [0.134738, 0.253968, -0.310276], [0.137164, 0.216964, -0.314219]], points_radius=[1.086, 1.041], thickness=0.0, fill_caps='both')

# part_12: cylinder
create_primitive(name='cylinder_12', primitive_type='cylinder', location=[-0.127427, 0.266, -0.312601], scale=[0.015833, 0.0161565, 0.024164], rotation=[0.328297, 0.302027, -0.646387, 0.619019])

# part_13: cylinder
create_primitive(name='cylinder_13', primitive_type='cylinder', location=[-0.128134, 0.272369, -0.0508409], scale=[0.0159745, 0.0159745, 0.0239618], rotation=[0.502784, 0.497184, 0.473385, -0.525283])

# part_14: cylinder
create_primitive(name='cylinder_14', primitive_type='cylinder', location=[0.133929, 0.271662, -0.0499309], scale=[0.0160757, 0.0160757, 0.0209287], rotation=[0.491185, -0.508684, -0.519684, -0.479485])

# part_15: plate
create_primitive(name='plate_15', primitive_type='cube', location=[0.00370614, 0.314429, -0.182378], scale=[0.200086, 0.200086, 0.010616], rotation=[0.503634, 0.498533, 0.490233, -0.507434])
