import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: bookcase
# part_1: block
create_primitive(name='block_1', primitive_type='torus', location=[-0.2455, -0.40644, -0.0158], scale=[0.09019, 0.06783, 0.4364], rotation=[0.972636, 0.119119, 0.092807, 0.17657])
create_primitive(name='part_add1_1', primitive_type='cube', location=[-0.2429, -0.40604, -0.01751], scale=[0.08965, 0.03608, 0.02371], rotation=[0.469372, 0.384673, 0.694988, -0.385628])
boolean_operation(name1='block_1', name2='part_add1_1', operation='UNION')

# part_2: books
create_primitive(name='books_2', primitive_type='torus', location=[-0.07545, -0.40404, -0.02046], scale=[0.08303, 0.07607, 0.4595], rotation=[0.566935, -0.340974, -0.645428, 0.381765])
create_primitive(name='part_add1_2', primitive_type='cylinder', location=[-0.04261, -0.40254, -0.02033], scale=[0.08307, 0.03906, 0.02847], rotation=[0.018418, -0.050479, 0.982734, 0.177049])
boolean_operation(name1='books_2', name2='part_add1_2', operation='UNION')

# part_3: books
create_curve(name='part_loop1_3', control_points=[[0.3365, -0.20314, 0.01208], [0.3365, -0.26094, 0.1125], [0.3365, -0.36684, 0.1124], [0.3365, -0.48714, 0.1059], [0.3365, -0.51044, -0.01718], [0.3365, -0.44974, -0.116], [0.3365, -0.34654, -0.1012], [0.3365, -0.18484, -0.1438]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop2_3', control_points=[[0.1735, -0.27024, -0.00027], [0.1709, -0.25794, 0.08345], [0.159, -0.34184, 0.1821], [0.1486, -0.47864, 0.1351], [0.1509, -0.51914, -0.00269], [0.1609, -0.47274, -0.1354], [0.1722, -0.34014, -0.1167], [0.1821, -0.22894, -0.1115]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop3_3', control_points=[[-0.005921, -0.27424, -0.001971], [0.006058, -0.26784, 0.07771], [-0.02009, -0.34254, 0.1113], [-0.06633, -0.46534, 0.1391], [-0.0964, -0.50194, 0.009464], [-0.09816, -0.46704, -0.1247], [-0.04758, -0.34314, -0.1193], [-0.01014, -0.25764, -0.09419]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop4_3', control_points=[[-0.1522, -0.23884, -0.01354], [-0.1622, -0.19024, 0.0444], [-0.202, -0.24364, 0.08128], [-0.2228, -0.30354, 0.07549], [-0.2242, -0.35314, 0.03933], [-0.1999, -0.36424, -0.01748], [-0.1692, -0.32314, -0.046], [-0.1435, -0.27324, -0.05787]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop5_3', control_points=[[-0.3863, -0.26284, 0.02256], [-0.3509, -0.29254, 0.06074], [-0.319, -0.28924, 0.1211], [-0.299, -0.35004, 0.1049], [-0.2993, -0.39694, 0.06387], [-0.3369, -0.35984, 0.02801], [-0.352, -0.34324, 0.01516], [-0.3825, -0.31054, -0.01178]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
rebase_object('part_loop1_3', location=[0.0, -0.00034, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop2_3', location=[0.0, -0.00034, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop3_3', location=[0.0, -0.00034, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop4_3', location=[0.0, -0.00034, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop5_3', location=[0.0, -0.00034, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
transform_object(['part_loop1_3', 'part_loop2_3', 'part_loop3_3', 'part_loop4_3', 'part_loop5_3'], location=[0.0, 0.00034, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
bridge_edge_loops(name='books_3', profile_name=['part_loop1_3', 'part_loop2_3', 'part_loop3_3', 'part_loop4_3', 'part_loop5_3'], number_cuts=8, smoothness=0.5, interpolation='PATH', fill_caps='both')
transform_object('books_3', location=[0.0, -0.00034, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)

# part_4: plate
create_primitive(name='plate_4', primitive_type='cube', location=[0.0318, -0.48484, -0.0145], scale=[0.054, 0.0646, 0.0004], rotation=[0.582735, -0.582735, -0.400524, -0.400524])

# part_5: books
create_primitive(name='books_5', primitive_type='torus', location=[0.01271, -0.15344, -0.009018], scale=[0.1079, 0.07987, 1.2884], rotation=[0.568109, -0.392559, -0.57226, 0.442344])
create_primitive(name='part_add1_5', primitive_type='cube', location=[0.0149, -0.15584, -0.009765], scale=[0.3106, 0.04621, 0.03212], rotation=[0.020621, 0.034541, -0.985817, -0.16293])
boolean_operation(name1='books_5', name2='part_add1_5', operation='UNION')
create_primitive(name='part_add2_5', primitive_type='cylinder', location=[-0.1904, -0.16774, -0.003736], scale=[0.02464, 0.08013, 0.02664], rotation=[0.535912, -0.416564, 0.364582, 0.637458])
boolean_operation(name1='books_5', name2='part_add2_5', operation='UNION')
create_primitive(name='part_cut3_5', primitive_type='cone', location=[-0.4473, -0.15934, 0.006545], scale=[0.2562, 0.1865, 2.7275], rotation=[0.410938, 0.575462, 0.429409, 0.561766])
boolean_operation(name1='books_5', name2='part_cut3_5', operation='INTERSECT')

# part_6: books
create_primitive(name='books_6', primitive_type='cube', location=[-0.1026, 0.04286, -0.1058], scale=[0.3651, 0.2287, 0.0042], rotation=[0.707107, 0.0, 0.0, -0.707107])

# part_7: tube
create_arc_by_3Dpoints(name='part_section_7', control_points=[[-0.009973, -0.02132, 0.0], [0.007184, 0.009084, 0.0], [-0.0181, 0.03315, 0.0]])
create_curve(name='tube_7', profile_name='part_section_7', control_points=[[0.2669, -0.28814, 0.08156], [0.2478, -0.28804, 0.03494], [0.2614, -0.28804, -0.02145], [0.2572, -0.28804, -0.04432], [0.1256, -0.28644, -0.08297], [0.0146, -0.28584, -0.08429]], points_radius=[0.949, 1.518, 1.554, 1.585, 0.608, 1.0], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_8: shelf
create_curve(name='part_loop1_8', control_points=[[0.3365, 0.18356, 0.003358], [0.3365, 0.17096, 0.08955], [0.3365, 0.08227, 0.1082], [0.3365, 0.02275, 0.0542], [0.3365, 0.01747, -0.01014], [0.3365, 0.008814, -0.1013], [0.3365, 0.10036, -0.1141], [0.3365, 0.18366, -0.08254]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop2_8', control_points=[[-0.09834, 0.15366, 0.0124], [-0.133, 0.14356, 0.06693], [-0.1378, 0.13256, 0.1303], [-0.1988, 0.13376, 0.1154], [-0.2584, 0.13636, 0.0926], [-0.2148, 0.14626, 0.04061], [-0.2273, 0.16026, -0.04238], [-0.1506, 0.16016, -0.03164]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop3_8', control_points=[[-0.3365, 0.17236, -0.1312], [-0.3365, 0.24206, -0.04065], [-0.3365, 0.29096, 0.09015], [-0.3365, 0.15116, 0.1159], [-0.3365, 0.06396, 0.1163], [-0.3365, -0.03518, 0.06776], [-0.3365, -0.04179, -0.05554], [-0.3365, 0.06492, -0.1046]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
rebase_object('part_loop1_8', location=[0.0, -0.00034, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop2_8', location=[0.0, -0.00034, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop3_8', location=[0.0, -0.00034, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
transform_object(['part_loop1_8', 'part_loop2_8', 'part_loop3_8'], location=[0.0, 0.00034, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
bridge_edge_loops(name='shelf_8', profile_name=['part_loop1_8', 'part_loop2_8', 'part_loop3_8'], number_cuts=8, smoothness=0.5, interpolation='PATH', fill_caps='both')
transform_object('shelf_8', location=[0.0, -0.00034, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)

# part_9: panel
create_curve(name='panel_9', control_points=[[-0.002143, 0.09311, 0.006049], [0.3014, 0.09724, 0.07621], [0.2762, 0.09874, -0.0737], [0.03208, 0.09423, -0.0374]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=True)
fill_grid(name='panel_9', thickness=0.0194)

# part_10: shell
create_curve(name='part_loop1_10', control_points=[[0.3365, 0.39736, 0.0008433], [0.3365, 0.37046, 0.1018], [0.3365, 0.26866, 0.1029], [0.3365, 0.17446, 0.08872], [0.3365, 0.16356, -0.006237], [0.3365, 0.19196, -0.08787], [0.3365, 0.27476, -0.09913], [0.3365, 0.33006, -0.05772]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop2_10', control_points=[[0.2725, 0.34106, -0.02579], [0.2062, 0.29916, 0.008872], [0.2049, 0.28396, 0.1014], [0.1598, 0.27056, 0.02869], [0.1398, 0.26446, -0.002418], [0.09459, 0.25166, -0.07881], [0.1616, 0.29376, -0.1124], [0.2312, 0.32906, -0.09381]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop3_10', control_points=[[0.01235, 0.43056, 0.01109], [0.0029, 0.42776, 0.0693], [0.004202, 0.36956, 0.08235], [0.006539, 0.29166, 0.09622], [0.01944, 0.29006, 0.01875], [0.02893, 0.30196, -0.04294], [0.03138, 0.36206, -0.07937], [0.02346, 0.43146, -0.05645]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop4_10', control_points=[[-0.1733, 0.43506, -0.005682], [-0.1886, 0.41836, 0.04598], [-0.2008, 0.36796, 0.07934], [-0.1992, 0.30506, 0.05991], [-0.1836, 0.29516, 0.0008672], [-0.1654, 0.28806, -0.06664], [-0.1558, 0.35696, -0.08605], [-0.1569, 0.42296, -0.06782]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop5_10', control_points=[[-0.3918, 0.39186, -0.05962], [-0.3813, 0.35886, -0.02149], [-0.3769, 0.33366, 0.02812], [-0.3474, 0.28036, 0.01891], [-0.3246, 0.25456, -0.03416], [-0.321, 0.26906, -0.09706], [-0.3446, 0.32206, -0.1201], [-0.3767, 0.38766, -0.1321]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
rebase_object('part_loop1_10', location=[0.0, -0.00034, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop2_10', location=[0.0, -0.00034, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop3_10', location=[0.0, -0.00034, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop4_10', location=[0.0, -0.00034, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop5_10', location=[0.0, -0.00034, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
transform_object(['part_loop1_10', 'part_loop2_10', 'part_loop3_10', 'part_loop4_10', 'part_loop5_10'], location=[0.0, 0.00034, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
bridge_edge_loops(name='shell_10', profile_name=['part_loop1_10', 'part_loop2_10', 'part_loop3_10', 'part_loop4_10', 'part_loop5_10'], number_cuts=8, smoothness=0.5, interpolation='PATH', fill_caps='both')
transform_object('shell_10', location=[0.0, -0.00034, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)

# part_11: cylinder
create_primitive(name='cylinder_11', primitive_type='cylinder', location=[-0.3097, 0.36136, 0.0532], scale=[0.0353, 0.0353, 0.0772], rotation=[0.915179, 0.231595, -0.319793, 0.0808981])

# part_12: block
create_primitive(name='block_12', primitive_type='cone', location=[-0.2188, 0.31806, -0.008666], scale=[0.08153, 0.03817, 0.09327], rotation=[0.06228, 0.996162, 0.052169, -0.03258])
create_primitive(name='part_cut1_12', primitive_type='cylinder', location=[-0.2056, 0.29896, 0.02179], scale=[0.03311, 0.01377, 1.0406], rotation=[0.784917, -0.022409, -0.171738, -0.594903])
boolean_operation(name1='block_12', name2='part_cut1_12', operation='DIFFERENCE')

# part_13: tube
create_arc_by_3Dpoints(name='part_section_13', control_points=[[0.00677, -0.02198, -0.00258], [0.00796, 0.01485, -0.00091], [-0.01551, -0.01424, 0.00144]])
create_curve(name='tube_13', profile_name='part_section_13', control_points=[[0.33926, 0.35026, -0.07494], [0.31476, 0.33979, -0.09923], [0.28782, 0.34293, -0.11218], [0.16058, 0.3796, -0.11249]], points_radius=[1.68328, 1.41791, 1.02384, 0.36239], handle_type=[1, 1, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.00065, fill_caps='none')

# part_14: top board
create_primitive(name='top board_14', primitive_type='cube', location=[0.0, 0.46346, 0.0], scale=[0.11, 0.3365, 0.0362], rotation=[0.5, -0.5, -0.5, -0.5])
