import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: object
# part_1: body
create_curve(name='part_profile_1', control_points=[[0.01672, 0.0, 0.0], [0.01402, 0.1605, 0.0], [0.01734, 0.2057, 0.0], [0.01068, 0.2274, 0.0], [0.01739, 0.2612, 0.0], [0.01223, 0.3634, 0.0], [0.01101, 0.8822, 0.0], [0.007043, 0.9055, 0.0], [0.0, 0.9148, 0.0]], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1])
bezier_rotation(name='body_1', profile_name='part_profile_1', location=[-0.1291, 0.4178, -0.1301], rotation=[0.707928, 0.706061, -0.012599, -0.012566], thickness=0.0)
transform_object('body_1', location=[0.00370614, -0.174615, -0.182378], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.01105)

# part_2: body
create_curve(name='part_profile_2', control_points=[[0.0, 0.9193, 0.0], [0.008448, 0.91, 0.0], [0.01113, 0.8744, 0.0], [0.01235, 0.4009, 0.0], [0.01711, 0.3662, 0.0], [0.01343, 0.3204, 0.0], [0.01934, 0.298, 0.0], [0.01263, 0.1632, 0.0], [0.01627, 0.0, 0.0]], handle_type=[1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1])
bezier_rotation(name='body_2', profile_name='part_profile_2', location=[-0.1309, 0.4283, 0.13], rotation=[0.722997, 0.690641, -0.012338, -0.011786], thickness=0.0)
transform_object('body_2', location=[0.00370614, -0.174615, -0.182378], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.01105)

# part_3: body
create_curve(name='part_profile_3', control_points=[[0.0, 0.0, 0.0], [0.0107, 0.01083, 0.0], [0.01289, 0.5125, 0.0], [0.01606, 0.5807, 0.0], [0.01271, 0.6148, 0.0], [0.01587, 0.6359, 0.0], [0.0133, 0.6471, 0.0], [0.01832, 0.6692, 0.0], [0.01496, 0.8963, 0.0]], handle_type=[1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1])
bezier_rotation(name='body_3', profile_name='part_profile_3', location=[0.1392, -0.4998, -0.1264], rotation=[0.706099, -0.708098, -0.003231, 0.00324], thickness=0.0)
transform_object('body_3', location=[0.00370614, -0.174615, -0.182378], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.01105)

# part_4: tube
create_circle(name='part_section_4', radius=0.0152769, center='MEDIAN')
create_curve(name='tube_4', profile_name='part_section_4', control_points=[[0.141209, -0.673162, -0.00878132], [0.139793, -0.0617819, -0.0323387], [0.114719, 0.0302234, -0.0686353], [0.136356, 0.12415, -0.0416404], [0.135243, 0.262764, -0.0492232]], points_radius=[0.629, 1.072, 2.237, 1.125, 1.108], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_5: rod
create_primitive(name='rod_5', primitive_type='cylinder', location=[-0.13966, 0.0263814, -0.184299], scale=[0.00990826, 0.00990826, 0.0777495], rotation=[0.0116004, 0.999931, -0.000400012, 0.00170005])

# part_6: cylinder
create_primitive(name='cylinder_6', primitive_type='cylinder', location=[-0.0827991, 0.0218317, -0.315028], scale=[0.00996387, 0.00997196, 0.0297652], rotation=[0.0965021, -0.698206, -0.094138, 0.703088])

# part_7: rod
create_primitive(name='rod_7', primitive_type='cylinder', location=[0.0143221, 0.0216295, -0.315735], scale=[0.0100094, 0.00990826, 0.0710766], rotation=[0.469423, -0.529526, -0.464623, 0.532326])

# part_8: shell
create_curve(name='part_loop1_8', control_points=[[0.142725, 0.0316389, -0.25755], [0.149499, 0.027898, -0.257469], [0.151723, 0.0207196, -0.257054], [0.148589, 0.0138445, -0.256528], [0.14131, 0.0113168, -0.256175], [0.134232, 0.0146533, -0.256215], [0.131806, 0.0221351, -0.25664], [0.135041, 0.0294146, -0.257206]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop2_8', control_points=[[0.140804, 0.0330544, -0.183176], [0.147477, 0.0293135, -0.183182], [0.150308, 0.0223373, -0.18321], [0.147174, 0.0151588, -0.183248], [0.139692, 0.0130356, -0.18327], [0.132412, 0.0158666, -0.183269], [0.130289, 0.0234494, -0.183238], [0.133424, 0.0305267, -0.1832]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop3_8', control_points=[[0.140602, 0.0344698, -0.111807], [0.147679, 0.0314367, -0.111585], [0.150409, 0.024056, -0.111413], [0.147174, 0.0166754, -0.111382], [0.13949, 0.0144511, -0.111534], [0.132615, 0.0179898, -0.111756], [0.130087, 0.0251682, -0.111928], [0.133525, 0.0319422, -0.111938]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
rebase_object('part_loop1_8', location=[0.00370614, -0.174615, -0.182378], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.01105)
rebase_object('part_loop2_8', location=[0.00370614, -0.174615, -0.182378], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.01105)
rebase_object('part_loop3_8', location=[0.00370614, -0.174615, -0.182378], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.01105)
transform_object(['part_loop1_8', 'part_loop2_8', 'part_loop3_8'], location=[-0.00366565, 0.172707, 0.180385], rotation=[1.0, 0.0, 0.0, 0.0], scale=0.989073)
bridge_edge_loops(name='shell_8', profile_name=['part_loop1_8', 'part_loop2_8', 'part_loop3_8'], number_cuts=8, smoothness=0.5, interpolation='PATH', fill_caps='both')
transform_object('shell_8', location=[0.00370614, -0.174615, -0.182378], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.01105)

# part_9: block
create_primitive(name='block_9', primitive_type='cube', location=[-0.139964, 0.0283024, -0.0929813], scale=[0.0214039, 0.00919952, 0.00924097], rotation=[0.455149, -0.530294, -0.530623, -0.479653])

# part_10: rod
create_primitive(name='rod_10', primitive_type='cylinder', location=[0.00455209, 0.0281002, -0.0356752], scale=[0.00996589, 0.00996994, 0.0664157], rotation=[0.566735, -0.425406, -0.561624, 0.427106])

# part_11: block
create_primitive(name='block_11', primitive_type='cube', location=[0.00370098, 0.314833, -0.182369], scale=[0.0100721, 0.199985, 0.199985], rotation=[0.007056, 0.702908, -0.711184, 0.009346])
create_primitive(name='part_add1_11', primitive_type='cube', location=[0.135243, 0.248003, -0.312399], scale=[0.0313627, 0.0147815, 0.0137401], rotation=[0.618322, -0.2075, -0.312233, 0.690747])
boolean_operation(name1='block_11', name2='part_add1_11', operation='UNION')

# part_12: cylinder
create_primitive(name='cylinder_12', primitive_type='cylinder', location=[-0.127427, 0.267112, -0.312601], scale=[0.0159745, 0.0159745, 0.0240629], rotation=[0.016399, 0.016199, 0.702858, 0.710957])

# part_13: cylinder
create_primitive(name='cylinder_13', primitive_type='cylinder', location=[-0.128033, 0.272673, -0.0508409], scale=[0.0159745, 0.0159745, 0.0242651], rotation=[0.502784, 0.497184, 0.473385, -0.525283])

# part_14: cylinder
create_primitive(name='cylinder_14', primitive_type='cylinder', location=[0.133828, 0.273178, -0.0500321], scale=[0.0160757, 0.0160757, 0.0224453], rotation=[0.491185, -0.508684, -0.519684, -0.479485])
