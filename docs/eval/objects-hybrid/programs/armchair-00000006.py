import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: armchair
# part_1: base
create_primitive(name='base_1', primitive_type='cube', location=[0.00159915, -0.3633, 0.0119], scale=[0.3918, 0.4312, 0.0026], rotation=[0.508005, 0.505005, 0.492305, -0.494505])

# part_2: base
create_primitive(name='base_2', primitive_type='cone', location=[-0.233601, -0.2101, 0.3065], scale=[0.2204, 0.2525, 0.1115], rotation=[0.0, 0.0, 1.0, 0.0])

# part_3: base
create_curve(name='part_section_3', control_points=[[0.07501, -0.1651, 0.0], [0.08941, -0.07655, 0.0], [-0.08763, 0.1804, 0.0], [-0.08729, 0.1427, 0.0]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=True, center='POINT')
create_curve(name='base_3', profile_name='part_section_3', control_points=[[0.357999, -0.2923, 0.4272], [0.402299, -0.2029, 0.33], [0.453799, -0.2337, -0.005508], [0.453999, -0.1474, -0.1224], [0.450599, -0.2416, -0.2742], [0.450299, -0.2559, -0.4025]], points_radius=[0.905, 1.139, 0.713, 0.702, 0.61, 0.432], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_4: tube
create_curve(name='part_section_4', control_points=[[-0.06734, -0.02229, 0.0], [0.03746, 0.003614, 0.0], [0.04827, 0.01257, 0.0], [-0.05111, -0.007665, 0.0]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=True, center='POINT')
create_curve(name='tube_4', profile_name='part_section_4', control_points=[[0.415099, -0.4748, -0.4029], [0.431899, -0.391, -0.3585], [0.415799, -0.3691, -0.3053], [0.173799, -0.361, -0.2944]], points_radius=[1.0, 0.935, 0.964, 1.717], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_5: armrest
create_curve(name='part_section_5', control_points=[[0.0722, 0.06427, 0.0], [-0.02121, 0.1253, 0.0], [-0.07879, -0.0852, 0.0], [0.07341, -0.1067, 0.0]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=True, center='POINT')
create_curve(name='armrest_5', profile_name='part_section_5', control_points=[[-0.212201, 0.5349, -0.3281], [-0.386201, 0.3441, -0.3115], [-0.353901, 0.1024, -0.3081], [-0.310501, 0.1307, -0.2047], [-0.302301, 0.05301, -0.1689], [-0.457501, -0.156, -0.1646], [-0.438301, -0.3722, -0.1126]], points_radius=[0.475, 1.131, 0.953, 0.866, 0.866, 0.892, 1.029], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_6: tube
create_arc_by_3Dpoints(name='part_section_6', control_points=[[-0.002538, -0.04833, 0.0], [0.001688, 0.001529, 0.0], [-0.004347, 0.0512, 0.0]])
create_curve(name='tube_6', profile_name='part_section_6', control_points=[[-0.448201, -0.09693, -0.202], [-0.455001, -0.3006, -0.1269], [-0.454001, -0.3561, -0.1374]], points_radius=[1.0, 1.006, 1.0], handle_type=[1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_7: armrest
create_curve(name='part_loop1_7', control_points=[[-0.278301, 0.1706, 0.21], [-0.267301, 0.1728, 0.1595], [-0.307501, 0.1648, 0.1347], [-0.345601, 0.1572, 0.09623], [-0.386901, 0.149, 0.1325], [-0.397801, 0.1468, 0.183], [-0.370001, 0.1524, 0.2257], [-0.320801, 0.1621, 0.2393]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop2_7', control_points=[[-0.282101, 0.02407, 0.3171], [-0.281701, -0.004544, 0.2728], [-0.322801, -0.006002, 0.2352], [-0.372701, 0.01838, 0.2304], [-0.409701, 0.0562, 0.2577], [-0.393901, 0.08076, 0.3095], [-0.352801, 0.08221, 0.3471], [-0.302201, 0.05824, 0.3532]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop3_7', control_points=[[-0.324001, -0.1017, 0.327], [-0.303901, -0.08733, 0.2612], [-0.333801, -0.056, 0.2057], [-0.396201, -0.02607, 0.1932], [-0.458701, -0.01233, 0.2279], [-0.458201, -0.03504, 0.2933], [-0.447001, -0.06089, 0.3551], [-0.382401, -0.09072, 0.3647]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop4_7', control_points=[[-0.366501, -0.2112, 0.2389], [-0.333001, -0.1558, 0.2127], [-0.351801, -0.09979, 0.1756], [-0.410501, -0.06524, 0.1432], [-0.483001, -0.09308, 0.1451], [-0.454001, -0.1543, 0.1873], [-0.456201, -0.1811, 0.2029], [-0.432801, -0.2342, 0.2392]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop5_7', control_points=[[-0.290001, -0.09408, 0.2693], [-0.400301, -0.09408, 0.2774], [-0.376101, -0.09408, 0.1524], [-0.456801, -0.09408, 0.09941], [-0.416701, -0.09408, -0.009521], [-0.321001, -0.09408, 0.0659], [-0.235601, -0.09408, 0.08849], [-0.230501, -0.09408, 0.1843]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
rebase_object('part_loop1_7', location=[-8.49366e-07, 0.0, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop2_7', location=[-8.49366e-07, 0.0, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop3_7', location=[-8.49366e-07, 0.0, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop4_7', location=[-8.49366e-07, 0.0, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop5_7', location=[-8.49366e-07, 0.0, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
transform_object(['part_loop1_7', 'part_loop2_7', 'part_loop3_7', 'part_loop4_7', 'part_loop5_7'], location=[8.49366e-07, 0.0, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
bridge_edge_loops(name='armrest_7', profile_name=['part_loop1_7', 'part_loop2_7', 'part_loop3_7', 'part_loop4_7', 'part_loop5_7'], number_cuts=8, smoothness=0.5, interpolation='PATH', fill_caps='both')
transform_object('armrest_7', location=[-8.49366e-07, 0.0, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)

# part_8: armrest
create_primitive(name='armrest_8', primitive_type='cube', location=[-0.00250085, 0.0148, -0.4186], scale=[0.4545, 0.374, 0.0125], rotation=[0.999595, -0.0142999, 0.00489998, -0.0240999])

# part_9: panel
create_curve(name='panel_9', control_points=[[0.344299, -0.2946, 0.418], [0.314599, -0.2292, 0.418], [0.134299, -0.1611, 0.418], [-0.00127185, -0.1846, 0.418], [-0.0355708, -0.1999, 0.418], [-0.0612208, -0.2384, 0.418], [0.0168292, -0.3227, 0.418], [0.272799, -0.3256, 0.418]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=True)
fill_grid(name='panel_9')

# part_10: seat cushion
create_primitive(name='seat cushion_10', primitive_type='cylinder', location=[0.00232815, -0.02964, -0.0887], scale=[0.5653, 0.3685, 0.06425], rotation=[0.302727, 0.302811, 0.6392, -0.638815])

# part_11: panel
create_curve(name='panel_11', control_points=[[0.0498292, -0.094, -0.3561], [-0.0261308, -0.094, -0.2772], [-0.218001, -0.094, -0.2942], [-0.234501, -0.094, -0.303], [-0.193301, -0.094, -0.3637], [0.0448392, -0.094, -0.3668]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=True)
fill_grid(name='panel_11')

# part_12: armrest
create_primitive(name='armrest_12', primitive_type='cube', location=[0.364499, 0.08426, 0.003058], scale=[0.4139, 0.1782, 0.09175], rotation=[0.707817, -0.009613, -0.706267, -0.009471])
create_primitive(name='part_add1_12', primitive_type='cylinder', location=[0.481299, 0.1504, -0.2517], scale=[0.009099, 0.1451, 0.03655], rotation=[0.022655, 0.029744, 0.673801, 0.737967])
boolean_operation(name1='armrest_12', name2='part_add1_12', operation='UNION')

# part_13: armrest
create_curve(name='part_loop1_13', control_points=[[-0.398101, -0.009146, -0.2986], [-0.455101, -0.01061, -0.3111], [-0.476201, -0.05272, -0.2775], [-0.515601, -0.03576, -0.3027], [-0.522401, -0.0002245, -0.3371], [-0.492801, 0.03269, -0.3602], [-0.441901, 0.05047, -0.3642], [-0.404901, 0.02639, -0.333]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop2_13', control_points=[[-0.343501, 0.06071, -0.1801], [-0.421001, 0.04201, -0.1403], [-0.493101, 0.02292, -0.1024], [-0.498901, 0.1048, -0.1377], [-0.529301, 0.1562, -0.149], [-0.503701, 0.2298, -0.1932], [-0.400701, 0.2487, -0.2434], [-0.440701, 0.1216, -0.1689]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop3_13', control_points=[[-0.319001, 0.05509, 0.03051], [-0.385601, 0.04454, 0.03919], [-0.494201, -0.0145, 0.0667], [-0.480801, 0.1004, 0.029], [-0.485601, 0.1755, 0.005441], [-0.420001, 0.258, -0.0261], [-0.302201, 0.2316, -0.02711], [-0.261001, 0.1278, 0.002685]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop4_13', control_points=[[-0.332301, 0.06301, 0.2226], [-0.415201, -0.0005725, 0.2372], [-0.480701, 0.08073, 0.2239], [-0.497301, 0.1313, 0.2149], [-0.504901, 0.191, 0.2039], [-0.453701, 0.2631, 0.1887], [-0.344201, 0.2592, 0.1859], [-0.375601, 0.1478, 0.208]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop5_13', control_points=[[-0.307401, 0.06631, 0.418], [-0.369401, -0.0003979, 0.418], [-0.466401, 0.02821, 0.418], [-0.484001, 0.1228, 0.418], [-0.471301, 0.2145, 0.418], [-0.382801, 0.2661, 0.418], [-0.298601, 0.2138, 0.418], [-0.273301, 0.1334, 0.418]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
rebase_object('part_loop1_13', location=[-8.49366e-07, 0.0, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop2_13', location=[-8.49366e-07, 0.0, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop3_13', location=[-8.49366e-07, 0.0, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop4_13', location=[-8.49366e-07, 0.0, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop5_13', location=[-8.49366e-07, 0.0, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
transform_object(['part_loop1_13', 'part_loop2_13', 'part_loop3_13', 'part_loop4_13', 'part_loop5_13'], location=[8.49366e-07, 0.0, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
bridge_edge_loops(name='armrest_13', profile_name=['part_loop1_13', 'part_loop2_13', 'part_loop3_13', 'part_loop4_13', 'part_loop5_13'], number_cuts=8, smoothness=0.5, interpolation='PATH', fill_caps='both')
transform_object('armrest_13', location=[-8.49366e-07, 0.0, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)

# part_14: tube
create_arc_by_3Dpoints(name='part_section_14', control_points=[[0.0186, -0.008099, 0.0], [-0.01588, 0.005539, 0.0], [0.005318, -0.02488, 0.0]])
create_curve(name='tube_14', profile_name='part_section_14', control_points=[[0.252999, -0.02146, -0.2294], [-0.113601, -0.02879, -0.2297], [-0.173501, -0.02882, -0.2631], [-0.269501, -0.03387, -0.2532], [-0.320301, -0.03695, -0.1975], [-0.274901, -0.02897, -0.06241], [-0.272001, -0.02899, 0.09664]], points_radius=[1.0, 0.896, 1.629, 1.46, 3.02, 0.646, 1.253], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_15: rod
create_primitive(name='rod_15', primitive_type='cylinder', location=[0.369299, 0.107, 0.0103], scale=[0.0604, 0.0604, 0.3647], rotation=[0.999944, -0.00720031, -0.00780034, -0.000100004])

# part_16: tube
create_arc_by_3Dpoints(name='part_section_16', control_points=[[0.05166, -0.02853, 0.0], [-0.01468, 0.02461, 0.0], [-0.03176, -0.05866, 0.0]])
create_curve(name='tube_16', profile_name='part_section_16', control_points=[[-0.454701, 0.1328, -0.1445], [-0.400101, 0.1077, 0.03647], [-0.449401, 0.1241, 0.1729], [-0.421701, 0.1483, 0.3192], [-0.361101, 0.1662, 0.3857]], points_radius=[0.576, 1.627, 0.82, 0.619, 0.398], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_17: armrest
create_arc_by_3Dpoints(name='part_section_17', control_points=[[0.1055, -0.01952, 0.0], [-0.007435, 0.002347, 0.0], [-0.1224, -0.003083, 0.0]])
create_curve(name='armrest_17', profile_name='part_section_17', control_points=[[0.357299, 0.2212, -0.2387], [0.225299, 0.275, -0.227], [0.118499, 0.146, -0.2285], [-0.0741808, 0.16, -0.2276], [-0.183501, 0.3688, -0.2339], [-0.407101, 0.3957, -0.2304]], points_radius=[1.406, 1.122, 1.11, 0.982, 1.377, 0.298], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_18: tube
create_curve(name='part_section_18', control_points=[[-0.1673, -0.05453, 0.0], [-0.1345, -0.04642, 0.0], [0.06781, -0.0586, 0.0], [0.06896, 0.08216, 0.0]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=True, center='POINT')
create_arc_by_3Dpoints(name='tube_18', profile_name='part_section_18', control_points=[[0.264899, 0.1571, -0.305], [0.350699, 0.2094, -0.3545], [0.428799, 0.2897, -0.353]], points_radius=[0.696, 0.499], thickness=0.0, fill_caps='both')

# part_19: back cushion
create_arc_by_3Dpoints(name='part_section_19', control_points=[[-0.0939, -0.06429, 0.0], [0.09336, 0.002628, 0.0], [-0.09492, 0.06661, 0.0]])
create_curve(name='back cushion_19', profile_name='part_section_19', control_points=[[0.462299, 0.3725, -0.3332], [0.258899, 0.439, -0.3294], [0.00900615, 0.3715, -0.3155], [-0.117301, 0.4937, -0.3436]], points_radius=[1.115, 1.0, 1.025, 0.833], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='none')
