import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: window
# part_1: tube
create_arc_by_3Dpoints(name='part_section_1', control_points=[[-0.02121, -0.02635, 0.0], [0.01913, 0.002562, 0.0], [-0.01389, 0.03962, 0.0]])
create_curve(name='tube_1', profile_name='part_section_1', control_points=[[-0.4718, 0.226425, -0.0262358], [-0.4696, -0.298475, -0.0159358], [-0.4806, -0.373075, -0.0378758]], points_radius=[0.816, 0.96, 0.445], handle_type=[1, 1, 1, 1, 1, 1], closed=False, thickness=0.007623, fill_caps='none')

# part_2: window sill
create_curve(name='part_section_2', control_points=[[-0.02947, -0.04751, 0.0], [-0.04164, -0.03989, 0.0], [0.03338, -0.01397, 0.0], [-0.05827, 0.03993, 0.0]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=True, center='POINT')
create_curve(name='window sill_2', profile_name='part_section_2', control_points=[[0.5006, -0.362675, 0.00338125], [0.3622, -0.316475, -0.000887852], [0.1646, -0.295875, -0.000318152], [0.1155, -0.298475, -0.000468352], [-0.007887, -0.352775, -3.05318e-05], [-0.1658, -0.312775, -0.000624252], [-0.5026, -0.350975, 0.00210325]], points_radius=[0.766, 1.003, 1.214, 1.153, 0.906, 0.99, 0.567], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_3: glass
create_primitive(name='glass_3', primitive_type='cube', location=[-0.1884, -0.048175, -0.0150058], scale=[0.2716, 0.2707, 0.002], rotation=[1.0, 0.0001, 0.0001, 0.0])

# part_4: bar
create_primitive(name='bar_4', primitive_type='cube', location=[0.2216, -0.373775, -0.0136058], scale=[0.0268, 0.1258, 0.0007], rotation=[0.494684, 0.507384, 0.505184, -0.492584])

# part_5: rod
create_spoon(name='rod_5', z_depth=0.02946, thickness=0.04384, x_anchors=[0.0, 0.355, 0.71, 0.797, 0.913, 1.0], y_anchors=[0.01529, 0.03514, 0.1315, 0.04805, 0.1195, 0.001], z_anchors=[0.006165, -0.02104, 0.0, 0.01664, -0.02503, 0.03283], location=[0.4455, -0.156275, -0.0115858], rotation=[0.688021, 0.005079, 0.001825, -0.725671], scale=[0.4313, 0.4313, 0.4313])

# part_6: glass
create_circle(name='part_section_6', radius=0.01174, center='MEDIAN')
create_curve(name='glass_6', profile_name='part_section_6', control_points=[[-0.2219, -0.334975, -0.0184458], [-0.2231, -0.050375, -0.0157958], [-0.215, 0.074855, -0.0151058], [-0.226, 0.222325, -0.0153758], [-0.226, 0.339425, -0.0101458], [-0.2486, 0.376425, -0.0245458]], points_radius=[1.85, 0.939, 0.932, 0.849, 1.435, 2.218], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_7: glass
create_primitive(name='glass_7', primitive_type='cube', location=[0.2636, -0.000674998, -0.0153058], scale=[0.3327, 0.0186, 0.0016], rotation=[0.707107, 0.0, 0.0, -0.707107])

# part_8: glass
create_curve(name='glass_8', control_points=[[0.01312, 0.041905, -0.00247575], [0.415, -0.061585, -0.00278775], [0.3735, -0.250475, -0.00254275], [0.1172, -0.220675, -0.00230575]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=True)
fill_grid(name='glass_8', thickness=0.02565)

# part_9: glass
create_primitive(name='glass_9', primitive_type='cube', location=[0.2775, 0.097825, -0.0153058], scale=[0.1984, 0.1484, 0.0016], rotation=[0.999808, 0.0, 0.0, -0.0196002])

# part_10: plate
create_primitive(name='plate_10', primitive_type='cube', location=[0.1038, 0.061125, -0.0153058], scale=[0.0424, 0.0228, 0.0016], rotation=[0.994053, 0.0, 0.0, -0.108895])

# part_11: glass
create_curve(name='part_section_11', control_points=[[0.07533, 0.009607, 0.0], [-0.07401, 0.00535, 0.0], [0.09307, -0.01438, 0.0]], handle_type=[1, 1, 1, 1, 1, 1], closed=True, center='POINT')
create_curve(name='glass_11', profile_name='part_section_11', control_points=[[0.4741, 0.249425, -0.0132058], [0.4071, 0.290025, -0.0152258], [-0.4803, 0.276125, -0.0144658]], points_radius=[0.398, 1.033, 1.064], handle_type=[1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='both')
