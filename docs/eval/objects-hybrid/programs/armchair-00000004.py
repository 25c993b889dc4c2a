import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: armchair
# part_1: back cushion
create_circle(name='part_section_1', radius=0.1122, center='MEDIAN')
create_curve(name='back cushion_1', profile_name='part_section_1', control_points=[[0.05706, -0.36565, -0.3669], [0.09682, -0.098, -0.3091], [0.3028, 0.35535, -0.3739], [-0.03923, 0.17115, -0.3569], [-0.3233, 0.33595, -0.3778], [-0.1346, -0.06712, -0.3051], [-0.2501, -0.24105, -0.3434], [-0.4351, -0.29875, -0.2607]], points_radius=[0.955, 1.032, 0.88, 1.061, 0.858, 1.137, 1.332, 1.25], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_2: ring
create_primitive(name='ring_2', primitive_type='torus', location=[-0.4893, -0.32595, -0.2579], scale=[0.055, 0.055, 0.0951], rotation=[0.606508, 0.506807, -0.392805, -0.470106])

# part_3: tube
create_arc_by_3Dpoints(name='part_section_3', control_points=[[-0.05024, -0.05911, 0.0], [0.02827, -0.005664, 0.0], [-0.05715, 0.03586, 0.0]])
create_curve(name='tube_3', profile_name='part_section_3', control_points=[[-0.5029, -0.29075, -0.2056], [-0.4216, -0.36075, -0.01968], [-0.4913, -0.31415, 0.09405], [-0.5039, -0.29395, 0.386], [-0.4002, -0.29135, 0.457]], points_radius=[0.93, 1.145, 0.989, 0.714, 1.035], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_4: base
create_arc_by_3Dpoints(name='part_section_4', control_points=[[-0.02562, 0.2281, 0.0], [-0.005362, -0.03135, 0.0], [0.08152, -0.2766, 0.0]])
create_curve(name='base_4', profile_name='part_section_4', control_points=[[0.4593, -0.33095, -0.4297], [0.2907, -0.37005, -0.1581], [0.4281, -0.32535, 0.2152], [0.2179, -0.34205, 0.2251], [0.1418, -0.36685, 0.03464], [-0.04598, -0.36735, 0.003418], [-0.09617, -0.36755, 0.2175], [-0.5002, -0.36215, 0.3371]], points_radius=[0.682, 0.933, 1.432, 1.131, 0.751, 1.075, 1.037, 0.711], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_5: base
create_curve(name='part_loop1_5', control_points=[[-0.2955, -0.44255, -0.2386], [-0.3368, -0.42055, -0.2052], [-0.358, -0.36735, -0.1881], [-0.3368, -0.31425, -0.2052], [-0.2955, -0.29225, -0.2386], [-0.2542, -0.31425, -0.272], [-0.233, -0.36735, -0.2891], [-0.2542, -0.42055, -0.272]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop2_5', control_points=[[-0.1786, -0.23755, 0.1573], [-0.2195, -0.21225, 0.1068], [-0.239, -0.20605, 0.05691], [-0.2344, -0.22305, -0.0001325], [-0.1924, -0.26545, -0.02135], [-0.1468, -0.30035, 0.005149], [-0.1243, -0.30715, 0.06383], [-0.1087, -0.30025, 0.1567]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop3_5', control_points=[[-0.2343, -0.06945, 0.1002], [-0.2192, -0.06768, 0.1716], [-0.2937, -0.07645, 0.2826], [-0.3515, -0.08325, 0.1585], [-0.4404, -0.09372, 0.09241], [-0.3722, -0.08569, 0.005556], [-0.2794, -0.07477, -0.1018], [-0.2416, -0.07031, 0.05589]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
rebase_object('part_loop1_5', location=[0.0, 0.000149995, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop2_5', location=[0.0, 0.000149995, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop3_5', location=[0.0, 0.000149995, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
transform_object(['part_loop1_5', 'part_loop2_5', 'part_loop3_5'], location=[0.0, -0.000149995, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
bridge_edge_loops(name='base_5', profile_name=['part_loop1_5', 'part_loop2_5', 'part_loop3_5'], number_cuts=8, smoothness=0.5, interpolation='PATH', fill_caps='both')
transform_object('base_5', location=[0.0, 0.000149995, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)

# part_6: bar
create_primitive(name='bar_6', primitive_type='cube', location=[0.0223, -0.29855, 0.4287], scale=[0.0621, 0.3223, 0.0018], rotation=[0.703991, 0.00909988, 0.00919988, -0.710091])

# part_7: tube
create_arc_by_3Dpoints(name='part_section_7', control_points=[[0.02307, -0.01573, 0.0], [0.006904, 0.01843, 0.0], [-0.02102, -0.007033, 0.0]])
create_curve(name='tube_7', profile_name='part_section_7', control_points=[[-0.03863, -0.12865, -0.4325], [-0.08764, -0.31855, -0.444], [-0.1055, -0.36045, -0.4107], [-0.1391, -0.39735, -0.3355]], points_radius=[1.0, 0.985, 1.212, 1.0], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_8: base
create_curve(name='part_loop1_8', control_points=[[0.2373, -0.43965, -0.4133], [0.3371, -0.45795, -0.4057], [0.3632, -0.36375, -0.4208], [0.4571, -0.29915, -0.4278], [0.3838, -0.21995, -0.4447], [0.284, -0.20155, -0.4523], [0.1997, -0.25835, -0.4462], [0.1659, -0.35995, -0.4302]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop2_8', control_points=[[0.3697, -0.38645, -0.4253], [0.3999, -0.34655, -0.3657], [0.385, -0.29115, -0.3262], [0.3373, -0.24435, -0.3196], [0.2796, -0.23065, -0.3509], [0.2456, -0.25805, -0.4019], [0.255, -0.31055, -0.4429], [0.3042, -0.35315, -0.4447]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop3_8', control_points=[[0.2908, -0.06219, -0.3664], [0.3338, -0.09892, -0.3205], [0.3278, -0.16655, -0.2923], [0.2799, -0.21985, -0.2986], [0.2305, -0.20395, -0.3389], [0.1854, -0.18875, -0.376], [0.1664, -0.12255, -0.42], [0.2297, -0.07318, -0.4016]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop4_8', control_points=[[0.2808, -0.06662, -0.1991], [0.2852, -0.09129, -0.2751], [0.2788, -0.17175, -0.263], [0.2715, -0.21245, -0.2069], [0.2658, -0.21965, -0.1423], [0.2647, -0.17515, -0.09045], [0.2692, -0.10585, -0.08785], [0.276, -0.06998, -0.1417]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop5_8', control_points=[[0.2315, -0.05604, -0.2859], [0.3103, -0.07272, -0.2859], [0.3222, -0.16205, -0.2859], [0.253, -0.21695, -0.2859], [0.186, -0.18075, -0.2859], [0.1212, -0.16085, -0.2859], [0.06374, -0.06779, -0.2859], [0.1747, -0.04891, -0.2859]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
rebase_object('part_loop1_8', location=[0.0, 0.000149995, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop2_8', location=[0.0, 0.000149995, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop3_8', location=[0.0, 0.000149995, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop4_8', location=[0.0, 0.000149995, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop5_8', location=[0.0, 0.000149995, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
transform_object(['part_loop1_8', 'part_loop2_8', 'part_loop3_8', 'part_loop4_8', 'part_loop5_8'], location=[0.0, -0.000149995, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
bridge_edge_loops(name='base_8', profile_name=['part_loop1_8', 'part_loop2_8', 'part_loop3_8', 'part_loop4_8', 'part_loop5_8'], number_cuts=8, smoothness=0.5, interpolation='PATH', fill_caps='both')
transform_object('base_8', location=[0.0, 0.000149995, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)

# part_9: armrest
create_curve(name='part_loop1_9', control_points=[[0.3722, -0.20465, -0.4376], [0.3165, -0.09768, -0.4451], [0.3993, -0.03204, -0.4339], [0.3848, 0.07364, -0.4359], [0.4834, 0.07308, -0.4225], [0.5543, 0.004163, -0.4129], [0.496, -0.07144, -0.4208], [0.4976, -0.19455, -0.4206]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop2_9', control_points=[[0.3788, -0.20315, -0.2001], [0.3316, -0.11065, -0.2047], [0.3368, -0.01862, -0.2124], [0.3887, 0.10215, -0.2252], [0.5273, 0.08352, -0.232], [0.5161, -0.05275, -0.2204], [0.5249, -0.11645, -0.2158], [0.5128, -0.28695, -0.2013]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop3_9', control_points=[[0.3383, -0.27855, -0.1179], [0.337, -0.17535, -0.01976], [0.2691, -0.08012, 0.04903], [0.3766, -0.03285, 0.1293], [0.5143, -0.06595, 0.1425], [0.5026, -0.16575, 0.04338], [0.5377, -0.23205, -0.008473], [0.4839, -0.31855, -0.1087]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop4_9', control_points=[[0.3381, -0.12765, 0.265], [0.3507, -0.03084, 0.1907], [0.3057, 0.06674, 0.1151], [0.4255, 0.13145, 0.06655], [0.5498, 0.07949, 0.1079], [0.5092, -0.01714, 0.1819], [0.5289, -0.07609, 0.2275], [0.4627, -0.15645, 0.2886]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop5_9', control_points=[[0.3801, -0.0623, 0.429], [0.3617, 0.000174265, 0.429], [0.3742, 0.06163, 0.429], [0.4333, 0.08069, 0.429], [0.4844, 0.05876, 0.429], [0.5286, 0.0126, 0.429], [0.4958, -0.04318, 0.429], [0.4513, -0.16105, 0.429]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
rebase_object('part_loop1_9', location=[0.0, 0.000149995, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop2_9', location=[0.0, 0.000149995, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop3_9', location=[0.0, 0.000149995, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop4_9', location=[0.0, 0.000149995, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop5_9', location=[0.0, 0.000149995, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
transform_object(['part_loop1_9', 'part_loop2_9', 'part_loop3_9', 'part_loop4_9', 'part_loop5_9'], location=[0.0, -0.000149995, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
bridge_edge_loops(name='armrest_9', profile_name=['part_loop1_9', 'part_loop2_9', 'part_loop3_9', 'part_loop4_9', 'part_loop5_9'], number_cuts=8, smoothness=0.5, interpolation='PATH', fill_caps='both')
transform_object('armrest_9', location=[0.0, 0.000149995, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)

# part_10: base
create_primitive(name='base_10', primitive_type='cube', location=[0.1132, -0.13875, 0.3228], scale=[0.385, 0.1062, 0.066], rotation=[0.706155, 0.708054, -0.0014999, -0.0014999])

# part_11: plate
create_primitive(name='plate_11', primitive_type='cube', location=[-0.3439, -0.19775, -0.3346], scale=[0.1044, 0.0804, 0.0034], rotation=[0.562578, 0.557479, 0.424284, -0.438983])

# part_12: armrest
create_primitive(name='armrest_12', primitive_type='cylinder', location=[-0.427, -0.0979, -0.001881], scale=[0.07771, 0.3075, 0.4271], rotation=[0.012117, -0.999873, 0.010385, -0.000457])
create_primitive(name='part_add1_12', primitive_type='cone', location=[-0.292, -0.15895, 0.3823], scale=[0.09967, 0.1523, 0.06515], rotation=[0.466115, 0.069121, -0.378059, 0.796888])
boolean_operation(name1='armrest_12', name2='part_add1_12', operation='UNION')
create_primitive(name='part_cut2_12', primitive_type='cube', location=[-0.2943, -0.04848, 0.08577], scale=[1.316, 0.1497, 1.2069], rotation=[0.681329, 0.001266, -0.731975, 0.00154])
boolean_operation(name1='armrest_12', name2='part_cut2_12', operation='INTERSECT')

# part_13: base
create_primitive(name='base_13', primitive_type='cube', location=[0.028, -0.13605, -0.0041], scale=[0.4014, 0.2923, 0.0633], rotation=[0.683513, 0.682513, -0.184803, 0.181203])

# part_14: bar
create_primitive(name='bar_14', primitive_type='cube', location=[0.4399, -0.19905, -0.09], scale=[0.2969, 0.0663, 0.002], rotation=[0.473003, -0.482403, -0.516703, -0.525903])

# part_15: tube
create_arc_by_3Dpoints(name='part_section_15', control_points=[[-0.05051, 0.01199, 0.0], [-0.003209, -0.006253, 0.0], [0.04101, 0.01855, 0.0]])
create_curve(name='tube_15', profile_name='part_section_15', control_points=[[0.2163, 0.13225, -0.2881], [0.1086, -0.0328, -0.2854], [0.08648, -0.08767, -0.2677], [0.06174, -0.10895, -0.2763], [0.0754, -0.17575, -0.2802], [0.07331, -0.19935, -0.3], [0.06458, -0.20325, -0.3769], [0.05851, -0.21485, -0.3938]], points_radius=[1.0, 0.901, 1.177, 1.113, 1.032, 1.171, 1.173, 1.199], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_16: tube
create_arc_by_3Dpoints(name='part_section_16', control_points=[[0.06544, -0.01131, 0.0], [0.00658, -0.0008841, 0.0], [-0.05273, -0.00828, 0.0]])
create_curve(name='tube_16', profile_name='part_section_16', control_points=[[-0.06803, -0.12715, -0.2864], [-0.1308, -0.07529, -0.2759], [-0.1926, -0.0557, -0.2838], [-0.2021, -0.03535, -0.2848], [-0.205, 0.05243, -0.2852], [-0.2839, 0.15055, -0.2854]], points_radius=[0.942, 0.979, 1.152, 1.212, 1.232, 1.0], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_17: plate
create_primitive(name='plate_17', primitive_type='cube', location=[0.4215, 0.10095, 0.1965], scale=[0.0609, 0.1093, 0.0005], rotation=[0.0093003, -0.0031001, -0.707123, -0.707023])

# part_18: tube
create_arc_by_3Dpoints(name='part_section_18', control_points=[[-0.004718, 2.001e-18, 0.0], [0.01162, -0.01634, 0.0], [0.02797, -4.003e-18, 0.0]])
create_curve(name='tube_18', profile_name='part_section_18', control_points=[[0.1649, 0.24025, -0.4286], [-0.06795, 0.16795, -0.4286], [-0.2221, 0.27075, -0.4286]], points_radius=[1.0, 0.866, 1.0], handle_type=[1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_19: plate
create_primitive(name='plate_19', primitive_type='cube', location=[-0.042, 0.36755, -0.3538], scale=[0.0585, 0.1443, 0.0016], rotation=[0.491125, 0.504426, 0.508826, -0.495425])
