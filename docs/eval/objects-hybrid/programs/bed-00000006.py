import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: bed
# part_1: cylinder
create_primitive(name='cylinder_1', primitive_type='cylinder', location=[-0.323158, -0.198262, -0.469976], scale=[0.0318254, 0.0160128, 0.0495396], rotation=[0.476716, 0.458316, 0.542918, -0.517618])

# part_2: bed frame
create_curve(name='part_loop1_2', control_points=[[0.331165, 0.132302, 0.314551], [0.371997, 0.126497, 0.373398], [0.396517, 0.0671398, 0.409427], [0.390412, -0.00627587, 0.401521], [0.351881, -0.0200799, 0.346077], [0.322258, -0.0157064, 0.303443], [0.291133, 0.0216034, 0.258206], [0.28793, 0.102878, 0.252602]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop2_2', control_points=[[0.000885608, 0.0833027, 0.432846], [8.01741e-05, 0.0621558, 0.516313], [-0.00752802, -0.02023, 0.502201], [-0.013701, -0.092758, 0.529523], [-0.0183146, -0.133611, 0.458366], [-0.0176641, -0.114395, 0.376201], [-0.0102882, -0.0337608, 0.385208], [-0.00801341, -0.0152661, 0.431145]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop3_2', control_points=[[-0.341073, -0.0223617, 0.458166], [-0.33747, -0.0259546, 0.494195], [-0.33737, -0.0611027, 0.495196], [-0.336169, -0.0917172, 0.507706], [-0.338771, -0.1202, 0.480984], [-0.342073, -0.101885, 0.447258], [-0.342574, -0.0734125, 0.442854], [-0.343374, -0.0461407, 0.434647]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
rebase_object('part_loop1_2', location=[0.0, -0.000204012, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0008)
rebase_object('part_loop2_2', location=[0.0, -0.000204012, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0008)
rebase_object('part_loop3_2', location=[0.0, -0.000204012, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0008)
transform_object(['part_loop1_2', 'part_loop2_2', 'part_loop3_2'], location=[0.0, 0.000203849, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=0.999201)
bridge_edge_loops(name='bed frame_2', profile_name=['part_loop1_2', 'part_loop2_2', 'part_loop3_2'], number_cuts=8, smoothness=0.5, interpolation='PATH', fill_caps='both')
transform_object('bed frame_2', location=[0.0, -0.000204012, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0008)

# part_3: headboard
create_primitive(name='headboard_3', primitive_type='cone', location=[0.246797, -0.00190537, -0.432346], scale=[0.0935748, 0.245196, 0.068855], rotation=[0.99999, 0.0, -0.00449995, 0.0])

# part_4: bed frame
create_curve(name='part_loop1_4', control_points=[[0.339972, -0.103687, 0.504703], [0.343975, -0.0653261, 0.505104], [0.321157, -0.0256944, 0.502902], [0.27492, -0.0311788, 0.498298], [0.267914, -0.0722716, 0.497598], [0.231385, -0.110092, 0.494095], [0.281325, -0.118198, 0.498999], [0.310949, -0.122702, 0.501901]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop2_4', control_points=[[0.346377, -0.041477, 0.276721], [0.344475, -0.000970725, 0.28733], [0.328362, 0.0715634, 0.310048], [0.290933, -0.0169574, 0.29994], [0.241893, -0.0149058, 0.315652], [0.21287, -0.078947, 0.308947], [0.267714, -0.123903, 0.280824], [0.342174, -0.114696, 0.260108]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop3_4', control_points=[[0.344876, -0.0329702, 0.0595476], [0.343775, 0.00841087, 0.0605884], [0.320456, 0.0796798, 0.0634607], [0.242194, 0.0678404, 0.0671737], [0.223379, -0.00286914, 0.0664531], [0.272418, -0.0346215, 0.0632105], [0.270316, -0.121901, 0.061249], [0.351581, -0.113995, 0.0572958]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop4_4', control_points=[[0.346777, -0.0398457, -0.159928], [0.347077, 0.0163292, -0.161629], [0.306545, 0.0800702, -0.168034], [0.218274, 0.0795698, -0.177442], [0.21327, -0.00784412, -0.17524], [0.190152, -0.0804982, -0.17534], [0.255704, -0.131109, -0.166633], [0.340572, -0.121301, -0.157926]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop5_4', control_points=[[0.346177, -0.0756143, -0.376201], [0.341973, -0.0372236, -0.383206], [0.319756, 0.0170097, -0.393715], [0.276821, -0.0265751, -0.387109], [0.238591, -0.0461607, -0.384808], [0.22548, -0.101885, -0.3751], [0.274119, -0.141717, -0.366393], [0.339872, -0.137414, -0.365192]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
rebase_object('part_loop1_4', location=[0.0, -0.000204012, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0008)
rebase_object('part_loop2_4', location=[0.0, -0.000204012, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0008)
rebase_object('part_loop3_4', location=[0.0, -0.000204012, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0008)
rebase_object('part_loop4_4', location=[0.0, -0.000204012, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0008)
rebase_object('part_loop5_4', location=[0.0, -0.000204012, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0008)
transform_object(['part_loop1_4', 'part_loop2_4', 'part_loop3_4', 'part_loop4_4', 'part_loop5_4'], location=[0.0, 0.000203849, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=0.999201)
bridge_edge_loops(name='bed frame_4', profile_name=['part_loop1_4', 'part_loop2_4', 'part_loop3_4', 'part_loop4_4', 'part_loop5_4'], number_cuts=8, smoothness=0.5, interpolation='PATH', fill_caps='both')
transform_object('bed frame_4', location=[0.0, -0.000204012, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0008)

# part_5: bed frame
create_primitive(name='bed frame_5', primitive_type='cube', location=[-0.011209, -0.0747636, -0.0432346], scale=[0.47568, 0.278823, 0.0529423], rotation=[0.532531, -0.530731, -0.465427, -0.467027])

# part_6: bed frame
create_primitive(name='bed frame_6', primitive_type='cube', location=[-0.252802, -0.0220615, -0.0661028], scale=[0.345676, 0.103583, 0.0793434], rotation=[0.703663, -0.017434, -0.710115, -0.017036])
create_primitive(name='part_add1_6', primitive_type='cube', location=[-0.332766, -0.0538769, -0.469976], scale=[0.0682646, 0.0144516, 0.0170436], rotation=[0.121415, 0.65282, -0.712632, 0.226361])
boolean_operation(name1='bed frame_6', name2='part_add1_6', operation='UNION')
create_primitive(name='part_cut2_6', primitive_type='cone', location=[-0.260608, -0.0222717, -0.0595276], scale=[0.352982, 0.0654924, 0.00376501], rotation=[0.494449, -0.50554, -0.494571, -0.50532])
boolean_operation(name1='bed frame_6', name2='part_cut2_6', operation='DIFFERENCE')

# part_7: plate
create_primitive(name='plate_7', primitive_type='cube', location=[-0.271917, -0.124103, 0.357886], scale=[0.0532426, 0.071257, 0.00030024], rotation=[0.550495, -0.550495, -0.443796, -0.443796])

# part_8: panel
create_curve(name='panel_8', control_points=[[0.171637, -0.0972516, -0.47558], [0.154023, -0.0682884, -0.47558], [0.0844075, -0.0477921, -0.47558], [-0.125901, -0.0445795, -0.47558], [-0.163331, -0.0616431, -0.47558], [-0.184648, -0.0980422, -0.47558]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=True)
fill_grid(name='panel_8')

# part_9: block
create_primitive(name='block_9', primitive_type='cube', location=[-0.254604, 0.028619, 0.38831], scale=[0.0844675, 0.107886, 0.0542434], rotation=[0.706502, 0.707702, 0.000300001, 0.00340001])

# part_10: panel
create_curve(name='panel_10', control_points=[[0.246597, -0.0284066, 0.354784], [0.141513, -0.026475, 0.410928], [0.126401, -0.0268053, 0.40032], [0.0814151, -0.0271556, 0.38761], [0.048829, -0.0258845, 0.426241], [0.0385708, -0.0237028, 0.493795], [0.118895, -0.0244734, 0.472378], [0.144415, -0.0247737, 0.463971], [0.176441, -0.0248637, 0.46257], [0.264511, -0.0258545, 0.434647]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
fill_grid(name='panel_10', thickness=0.00636008)

# part_11: tube
create_arc_by_3Dpoints(name='part_section_11', control_points=[[0.00234988, 0.0341673, 0.0], [-0.000784327, -0.00200961, 0.0], [0.00433547, -0.0379603, 0.0]])
create_curve(name='tube_11', profile_name='part_section_11', control_points=[[0.301641, -0.0229122, 0.284127], [0.280424, -0.0234626, 0.215873], [0.301341, -0.0220915, 0.0636909], [0.284527, -0.022682, -0.0281025], [0.277922, -0.0231423, -0.118695], [0.279523, -0.022702, -0.211069], [0.297538, -0.0228921, -0.352382]], points_radius=[0.417, 0.917, 0.492, 1.076, 1.404, 1.486, 0.694], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_12: headboard
create_primitive(name='headboard_12', primitive_type='cone', location=[-0.159127, 0.116589, -0.43745], scale=[0.181745, 0.113291, 0.0629503], rotation=[0.0, 0.0, 0.0, 1.0])

# part_13: tube
create_arc_by_3Dpoints(name='part_section_13', control_points=[[0.00289531, 0.0494395, 0.0], [-0.00372097, 0.00160628, 0.0], [0.0066323, -0.0455564, 0.0]])
create_curve(name='tube_13', profile_name='part_section_13', control_points=[[0.360088, 0.0145378, 0.367494], [0.329964, 0.0668396, 0.365692], [0.28773, 0.0817815, 0.358887], [0.156225, 0.0866554, 0.431045]], points_radius=[1.638, 1.318, 1.166, 0.444], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_14: mattress
create_primitive(name='mattress_14', primitive_type='cube', location=[0.0171137, 0.107382, -0.0466373], scale=[0.43735, 0.297138, 0.0293234], rotation=[0.506498, -0.512898, -0.491598, -0.488598])
