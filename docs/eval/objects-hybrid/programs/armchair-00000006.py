import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: armchair
# part_1: base
create_primitive(name='base_1', primitive_type='cube', location=[0.00159915, -0.3633, 0.0119], scale=[0.3918, 0.4312, 0.0026], rotation=[0.508005, 0.505005, 0.492305, -0.494505])

# part_2: base
create_curve(name='part_loop1_2', control_points=[[-0.0909408, 0.04388, 0.3196], [-0.0727208, 0.03595, 0.3867], [-0.128301, 0.02823, 0.4225], [-0.182501, 0.02126, 0.4531], [-0.239901, 0.02309, 0.416], [-0.247001, 0.03147, 0.35], [-0.215001, 0.04098, 0.2912], [-0.146901, 0.04592, 0.2816]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop2_2', control_points=[[-0.478401, -0.122, 0.3745], [-0.430701, -0.1034, 0.4393], [-0.357401, -0.1162, 0.4269], [-0.263601, -0.1257, 0.4293], [-0.301101, -0.1521, 0.3465], [-0.329101, -0.1671, 0.2974], [-0.387101, -0.1635, 0.2897], [-0.459701, -0.1515, 0.3003]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop3_2', control_points=[[-0.260101, -0.3676, 0.2883], [-0.120301, -0.3699, 0.2519], [-0.0924208, -0.3611, 0.3894], [-0.232301, -0.3595, 0.414], [-0.284301, -0.3607, 0.3958], [-0.413301, -0.358, 0.4367], [-0.433601, -0.366, 0.3127], [-0.355801, -0.372, 0.2192]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
rebase_object('part_loop1_2', location=[-8.49366e-07, 0.0, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop2_2', location=[-8.49366e-07, 0.0, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop3_2', location=[-8.49366e-07, 0.0, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
transform_object(['part_loop1_2', 'part_loop2_2', 'part_loop3_2'], location=[8.49366e-07, 0.0, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
bridge_edge_loops(name='base_2', profile_name=['part_loop1_2', 'part_loop2_2', 'part_loop3_2'], number_cuts=8, smoothness=0.5, interpolation='PATH', fill_caps='both')
transform_object('base_2', location=[-8.49366e-07, 0.0, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)

# part_3: base
create_arc_by_3Dpoints(name='part_section_3', control_points=[[0.05378, -0.1689, 0.0], [0.0282, 0.01729, 0.0], [-0.1275, 0.1226, 0.0]])
create_curve(name='base_3', profile_name='part_section_3', control_points=[[0.357999, -0.2923, 0.4272], [0.402299, -0.2029, 0.33], [0.453799, -0.2337, -0.005508], [0.453999, -0.1474, -0.1224], [0.450599, -0.2416, -0.2742], [0.450299, -0.2559, -0.4025]], points_radius=[1.183, 1.204, 0.66, 0.681, 0.663, 0.64], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_4: armrest
create_primitive(name='armrest_4', primitive_type='cube', location=[-0.00250085, 0.0148, -0.4186], scale=[0.4545, 0.374, 0.0125], rotation=[0.999595, -0.0142999, 0.00489998, -0.0240999])

# part_5: armrest
create_circle(name='part_section_5', radius=0.1029, center='MEDIAN')
create_curve(name='armrest_5', profile_name='part_section_5', control_points=[[-0.431601, -0.385, -0.02457], [-0.459501, -0.1407, -0.2238], [-0.326801, 0.009868, -0.197], [-0.299701, 0.1214, -0.2152], [-0.383401, 0.2084, -0.315], [-0.381201, 0.3048, -0.3363], [-0.345901, 0.4358, -0.3305], [-0.167601, 0.5349, -0.3259]], points_radius=[0.736, 0.873, 0.857, 0.96, 1.046, 1.119, 1.076, 0.961], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_6: plate
create_primitive(name='plate_6', primitive_type='cube', location=[-0.453701, -0.242, -0.146], scale=[0.1459, 0.0444, 0.0013], rotation=[0.619298, 0.346999, -0.616098, -0.341299])

# part_7: armrest
create_curve(name='part_loop1_7', control_points=[[-0.294101, 0.05417, 0.009575], [-0.292001, 0.02693, 0.03522], [-0.286501, -0.009818, 0.0684], [-0.332401, 0.007563, 0.07516], [-0.439901, -0.009604, 0.1479], [-0.366701, 0.04883, 0.05253], [-0.376601, 0.08846, 0.01878], [-0.327401, 0.09203, -0.01027]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop2_7', control_points=[[-0.281501, 0.06908, 0.3219], [-0.275901, 0.02987, 0.2836], [-0.292701, 0.007201, 0.2414], [-0.334201, 0.01199, 0.2051], [-0.385401, 0.04913, 0.195], [-0.392101, 0.09484, 0.2395], [-0.370501, 0.1184, 0.2876], [-0.322801, 0.1293, 0.3476]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop3_7', control_points=[[-0.375301, -0.2501, 0.2841], [-0.313201, -0.1907, 0.2502], [-0.340901, -0.1179, 0.2142], [-0.399701, -0.08604, 0.2009], [-0.475901, -0.05758, 0.1903], [-0.463301, -0.1394, 0.2317], [-0.460001, -0.1651, 0.2448], [-0.480201, -0.2832, 0.3067]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop4_7', control_points=[[-0.222001, -0.1077, 0.1496], [-0.250801, -0.108, 0.1899], [-0.306301, -0.09, 0.2089], [-0.331601, -0.06356, 0.1595], [-0.324901, -0.05092, 0.1102], [-0.288401, -0.05737, 0.08069], [-0.242101, -0.07277, 0.06605], [-0.208701, -0.0982, 0.1011]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop5_7', control_points=[[-0.362501, -0.1055, 0.1664], [-0.352301, -0.1071, 0.1019], [-0.392301, -0.1008, 0.05266], [-0.463101, -0.08967, -0.001419], [-0.506101, -0.0829, 0.07678], [-0.516401, -0.08128, 0.1413], [-0.465301, -0.08931, 0.1725], [-0.414601, -0.0973, 0.2057]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
rebase_object('part_loop1_7', location=[-8.49366e-07, 0.0, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop2_7', location=[-8.49366e-07, 0.0, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop3_7', location=[-8.49366e-07, 0.0, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop4_7', location=[-8.49366e-07, 0.0, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop5_7', location=[-8.49366e-07, 0.0, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
transform_object(['part_loop1_7', 'part_loop2_7', 'part_loop3_7', 'part_loop4_7', 'part_loop5_7'], location=[8.49366e-07, 0.0, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
bridge_edge_loops(name='armrest_7', profile_name=['part_loop1_7', 'part_loop2_7', 'part_loop3_7', 'part_loop4_7', 'part_loop5_7'], number_cuts=8, smoothness=0.5, interpolation='PATH', fill_caps='both')
transform_object('armrest_7', location=[-8.49366e-07, 0.0, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)

# part_8: panel
create_curve(name='panel_8', control_points=[[0.344299, -0.2946, 0.418], [0.314599, -0.2292, 0.418], [0.134299, -0.1611, 0.418], [-0.00127185, -0.1846, 0.418], [-0.0355708, -0.1999, 0.418], [-0.0612208, -0.2384, 0.418], [0.0168292, -0.3227, 0.418], [0.272799, -0.3256, 0.418]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=True)
fill_grid(name='panel_8')

# part_9: seat cushion
create_circle(name='part_section_9', radius=0.1112, center='MEDIAN')
create_curve(name='seat cushion_9', profile_name='part_section_9', control_points=[[0.416099, -0.04908, 0.21], [0.161299, -0.01087, -0.305], [-0.0833408, -0.005017, -0.1138], [0.145299, -0.0555, 0.05784], [0.115599, -0.07093, 0.2232], [-0.0547508, -0.05658, 0.2299], [-0.264001, -0.01127, -0.09785], [-0.368501, -0.07399, -0.4399]], points_radius=[1.348, 1.019, 0.989, 1.127, 1.227, 1.211, 0.961, 0.786], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_10: tube
create_arc_by_3Dpoints(name='part_section_10', control_points=[[0.064, 0.01005, 0.0], [-0.04124, 0.03056, 0.0], [0.0002591, -0.0683, 0.0]])
create_curve(name='tube_10', profile_name='part_section_10', control_points=[[0.280699, -0.01927, 0.3167], [0.259399, -0.061, 0.3841], [-0.0283608, -0.03282, 0.3963]], points_radius=[0.997, 0.899, 1.268], handle_type=[1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_11: plate
create_primitive(name='plate_11', primitive_type='cube', location=[-0.406901, -0.0947, -0.0507], scale=[0.0389, 0.1118, 0.003], rotation=[0.156499, -0.125299, -0.695894, -0.689594])

# part_12: tube
create_circle(name='part_section_12', radius=0.04349, center='MEDIAN')
create_curve(name='tube_12', profile_name='part_section_12', control_points=[[-0.107501, 0.04372, 0.1081], [-0.196901, 0.03074, 0.02111], [-0.246901, -0.001789, -0.02772], [-0.253601, -0.008521, -0.08255], [-0.269401, -0.04993, -0.1791], [-0.297301, -0.05139, -0.24], [-0.321801, -0.08434, -0.3177], [-0.351501, -0.09433, -0.3982]], points_radius=[0.773, 0.662, 1.182, 1.149, 0.895, 1.132, 0.958, 0.66], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_13: tube
create_rectangle(name='part_section_13', width=0.0002967, length=0.125, rotation_rad=0.0)
create_curve(name='tube_13', profile_name='part_section_13', control_points=[[-0.0245708, -0.09387, -0.07595], [0.128599, -0.0939, 0.05595], [0.131099, -0.0939, 0.1743], [0.0810292, -0.0939, 0.228], [-0.0818108, -0.09389, 0.2164], [-0.118201, -0.0939, 0.1082], [-0.186801, -0.09387, 0.04568], [-0.213501, -0.09382, -0.03514]], points_radius=[1.0, 1.139, 1.037, 1.44, 0.936, 1.04, 0.875, 0.536], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_14: tube
create_circle(name='part_section_14', radius=0.02395, center='MEDIAN')
create_curve(name='tube_14', profile_name='part_section_14', control_points=[[-0.118701, 0.07039, -0.2196], [-0.136901, -0.01979, -0.2268], [-0.148501, -0.07059, -0.2043], [-0.151701, -0.09608, -0.2217], [-0.148901, -0.09993, -0.2379], [-0.136801, -0.09719, -0.2526], [-0.116701, -0.08941, -0.2605], [-0.0140808, -0.09057, -0.3093]], points_radius=[1.0, 0.982, 1.167, 1.301, 1.196, 1.233, 1.195, 1.0], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_15: tube
create_circle(name='part_section_15', radius=0.0443, center='MEDIAN')
create_curve(name='tube_15', profile_name='part_section_15', control_points=[[0.398999, -0.09221, 0.1775], [0.332899, -0.09541, 0.02249], [0.285499, -0.006559, -0.06114], [0.239799, -0.08537, -0.1617], [0.193899, -0.05635, -0.2523], [-0.0735508, 0.04075, -0.1882]], points_radius=[1.269, 1.299, 1.279, 0.851, 0.801, 1.266], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_16: armrest
create_primitive(name='armrest_16', primitive_type='torus', location=[0.376999, 0.105, -0.01413], scale=[0.1501, 0.09368, 1.6058], rotation=[0.770578, -0.043267, 0.037812, 0.63475])
create_primitive(name='part_add1_16', primitive_type='cube', location=[0.377499, 0.1058, 0.002504], scale=[0.0545, 0.4155, 0.05422], rotation=[0.495714, 0.492373, 0.504957, 0.506808])
boolean_operation(name1='armrest_16', name2='part_add1_16', operation='UNION')

# part_17: armrest
create_primitive(name='armrest_17', primitive_type='cylinder', location=[-0.380401, 0.1585, 0.05959], scale=[0.1082, 0.1097, 0.3578], rotation=[0.994845, 0.000729, -0.000103, 0.1014])

# part_18: shell
create_curve(name='part_loop1_18', control_points=[[-0.299401, -0.03349, -0.216], [-0.314701, -0.03481, -0.1844], [-0.345601, -0.02427, -0.1713], [-0.373901, -0.008055, -0.1844], [-0.370601, -0.001324, -0.216], [-0.368801, 0.006444, -0.2489], [-0.336901, -0.004873, -0.2607], [-0.309201, -0.02095, -0.247]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop2_18', control_points=[[-0.259401, 0.164, -0.2224], [-0.262201, 0.1592, -0.1951], [-0.286101, 0.1406, -0.1745], [-0.312701, 0.1244, -0.1964], [-0.322601, 0.1211, -0.231], [-0.309801, 0.1332, -0.2624], [-0.281601, 0.1541, -0.2757], [-0.273901, 0.1553, -0.2358]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop3_18', control_points=[[-0.348301, 0.1598, -0.1837], [-0.401901, 0.1598, -0.2112], [-0.395501, 0.1598, -0.2677], [-0.395401, 0.1598, -0.3359], [-0.326801, 0.1598, -0.3391], [-0.283601, 0.1598, -0.3008], [-0.267601, 0.1598, -0.2501], [-0.282301, 0.1598, -0.1865]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
rebase_object('part_loop1_18', location=[-8.49366e-07, 0.0, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop2_18', location=[-8.49366e-07, 0.0, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop3_18', location=[-8.49366e-07, 0.0, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
transform_object(['part_loop1_18', 'part_loop2_18', 'part_loop3_18'], location=[8.49366e-07, 0.0, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
bridge_edge_loops(name='shell_18', profile_name=['part_loop1_18', 'part_loop2_18', 'part_loop3_18'], number_cuts=8, smoothness=0.5, interpolation='PATH', fill_caps='both')
transform_object('shell_18', location=[-8.49366e-07, 0.0, 0.0], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)

# part_19: armrest
create_arc_by_3Dpoints(name='part_section_19', control_points=[[0.1239, -0.0249, 0.0], [0.004965, 0.001676, 0.0], [-0.1168, -0.002527, 0.0]])
create_curve(name='armrest_19', profile_name='part_section_19', control_points=[[0.357299, 0.2212, -0.2387], [0.225299, 0.275, -0.227], [0.118499, 0.146, -0.2285], [-0.0741808, 0.16, -0.2276], [-0.183501, 0.3688, -0.2339], [-0.407101, 0.3957, -0.2304]], points_radius=[0.771, 0.946, 0.897, 0.95, 1.357, 0.595], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_20: panel
create_curve(name='panel_20', control_points=[[-0.374301, 0.1598, 0.1893], [-0.448501, 0.1598, 0.1566], [-0.452501, 0.1598, -0.08652], [-0.430201, 0.1598, -0.1239], [-0.346501, 0.1598, -0.154], [-0.310101, 0.1598, -0.07896], [-0.308801, 0.1598, 0.008479], [-0.331101, 0.1598, 0.08265]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=True)
fill_grid(name='panel_20')

# part_21: panel
create_curve(name='panel_21', control_points=[[-0.334601, 0.1598, 0.3744], [-0.310201, 0.1598, 0.335], [-0.310601, 0.1598, 0.3049], [-0.325601, 0.1598, 0.2798], [-0.413901, 0.1598, 0.2087], [-0.449601, 0.1598, 0.2038], [-0.435601, 0.1598, 0.3371], [-0.414301, 0.1598, 0.3663]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=True)
fill_grid(name='panel_21')

# part_22: back cushion
create_arc_by_3Dpoints(name='part_section_22', control_points=[[-0.09503, -0.06488, 0.0], [0.09307, 0.003529, 0.0], [-0.0965, 0.06776, 0.0]])
create_curve(name='back cushion_22', profile_name='part_section_22', control_points=[[0.462299, 0.3725, -0.3332], [0.258899, 0.439, -0.3294], [0.00900615, 0.3715, -0.3155], [-0.117301, 0.4937, -0.3436]], points_radius=[0.968, 1.01, 1.022, 0.965], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='none')
