import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: window
# part_1: tube
create_curve(name='part_section_1', control_points=[[-0.04765, 0.07911, 0.0], [-0.02933, -0.07593, 0.0], [0.02005, -0.02638, 0.0], [0.005671, -0.007169, 0.0], [0.0192, -0.00983, 0.0]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=True, center='POINT')
create_curve(name='tube_1', profile_name='part_section_1', control_points=[[0.4971, -0.34545, 0.0022462], [0.2306, -0.38045, -0.0010668], [-0.04251, -0.34855, -0.0003613], [-0.1366, -0.38865, 0.0002084], [-0.4953, -0.35825, 0.0041752]], points_radius=[1.603, 0.925, 1.022, 0.934, 1.508], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_2: panel
create_curve(name='panel_2', control_points=[[0.155, -0.41505, -0.0348508], [0.0579, -0.41765, 0.0586292], [0.03236, -0.41785, 0.0704392], [-0.0182, -0.41785, 0.0743692], [-0.06146, -0.41665, 0.0415892], [-0.08788, -0.41315, -0.0697408], [-0.07016, -0.41315, -0.0739908], [0.1126, -0.41375, -0.0740708]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=True)
fill_grid(name='panel_2', thickness=0.01312)

# part_3: bar
create_primitive(name='bar_3', primitive_type='cube', location=[-0.3308, -0.39535, -0.0010808], scale=[0.146, 0.0184, 0.0003], rotation=[0.0602998, -0.0598998, -0.704598, -0.704498])

# part_4: tube
create_arc_by_3Dpoints(name='part_section_4', control_points=[[-0.05854, -0.05339, 0.0], [0.01088, -0.001211, 0.0], [0.02649, 0.08422, 0.0]])
create_curve(name='tube_4', profile_name='part_section_4', control_points=[[0.3117, -0.33935, -0.0573108], [0.1706, -0.34825, -0.0407908]], points_radius=[0.459, 0.562], handle_type=[1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_5: tube
create_curve(name='part_section_5', control_points=[[0.002162, -0.04691, 0.0], [0.03749, -0.05258, 0.0], [0.03703, 0.0447, 0.0], [0.007059, 0.05402, 0.0], [-0.02057, 0.006571, 0.0]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=True, center='POINT')
create_curve(name='tube_5', profile_name='part_section_5', control_points=[[-0.4359, 0.39085, -0.0421508], [-0.4352, 0.32975, -0.0273108], [-0.4292, -0.17505, -0.0227408], [-0.4491, -0.36755, -0.0413908]], points_radius=[0.545, 0.959, 0.96, 0.944], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_6: glass
create_primitive(name='glass_6', primitive_type='cube', location=[0.0009, 0.02915, -0.0277808], scale=[0.3585, 0.4051, 0.0029], rotation=[0.707107, 0.0, 0.0, -0.707107])

# part_7: cone
create_primitive(name='cone_7', primitive_type='cone', location=[-0.13498, -0.33988, -0.0398808], scale=[0.05445, 0.01264, 0.03883], rotation=[0.0155765, 0.111005, 0.206609, 0.971981])

# part_8: bar
create_primitive(name='bar_8', primitive_type='cube', location=[0.4488, 0.01775, -0.0277808], scale=[0.0465, 0.3654, 0.0202], rotation=[0.707107, 0.0, 0.707107, 0.0])

# part_9: block
create_primitive(name='block_9', primitive_type='cube', location=[7.084e-05, -0.27865, -0.0277408], scale=[0.02481, 0.02266, 0.03345], rotation=[0.00432, -0.005005, 0.710859, 0.703303])

# part_10: tube
create_curve(name='part_section_10', control_points=[[0.01336, 0.0202, 0.0], [-0.00743, 0.02978, 0.0], [-0.01397, 0.001924, 0.0], [0.01399, -0.03377, 0.0]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=True, center='POINT')
create_curve(name='tube_10', profile_name='part_section_10', control_points=[[0.4176, -0.31095, -0.0258308], [0.4168, -0.27525, -0.0281608], [0.4145, -0.24195, -0.0536508]], points_radius=[1.092, 1.056, 0.773], handle_type=[1, 1, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_11: tube
create_arc_by_3Dpoints(name='part_section_11', control_points=[[0.01115, 0.02808, -0.005], [-0.01108, 0.00706, 0.00263], [0.00994, -0.02312, -0.00044]])
create_curve(name='tube_11', profile_name='part_section_11', control_points=[[0.42177, 0.08753, -0.0361308], [0.42194, -0.09197, -0.0296408]], points_radius=[0.97585, 1.07703], handle_type=[1, 1, 1, 1], closed=False, thickness=-0.00031, fill_caps='none')

# part_12: tube
create_circle(name='part_section_12', radius=0.02214, center='MEDIAN')
create_curve(name='tube_12', profile_name='part_section_12', control_points=[[0.4251, 0.32715, -0.0058908], [0.44061, 0.28014, -0.0206308], [0.43806, 0.26023, -0.0171308], [0.42658, 0.23794, -0.0482008], [0.41335, 0.13798, -0.0200008], [0.42574, 0.10057, -0.0084508]], points_radius=[0.49401, 1.64191, 1.60614, 0.84585, 0.96418, 0.96384], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.00022, fill_caps='both')

# part_13: tube
create_curve(name='part_section_13', control_points=[[0.003229, -0.0009578, 0.0], [-0.000802, 0.02066, 0.0], [-0.01126, 0.002814, 0.0], [0.008065, -0.01624, 0.0]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=True, center='POINT')
create_curve(name='tube_13', profile_name='part_section_13', control_points=[[-0.4214, 0.35585, -0.0052148], [-0.4252, 0.33665, -0.0221108], [-0.4251, 0.30575, -0.0522008], [-0.4262, 0.26625, -0.0553408]], points_radius=[1.493, 1.588, 1.249, 1.0], handle_type=[1, 1, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_14: tube
create_arc_by_3Dpoints(name='part_section_14', control_points=[[-0.02404, 0.02578, 4e-05], [-0.01042, -0.00805, -0.00265], [0.02171, 0.01316, 0.00103]])
create_curve(name='tube_14', profile_name='part_section_14', control_points=[[-0.44027, 0.4124, -0.0840008], [-0.44583, 0.42283, -0.0455308], [-0.4587, 0.41048, -0.0154408], [-0.45461, 0.4127, 0.0024492], [-0.45125, 0.39985, 0.0146892], [-0.43541, 0.37538, 0.0221292]], points_radius=[1.09744, 1.14961, 1.04787, 0.94196, 0.98262, 1.48425], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=-0.00055, fill_caps='none')

# part_15: tube
create_curve(name='part_section_15', control_points=[[-0.01494, -0.06078, 0.0], [0.03116, -0.06, 0.0], [0.03184, 0.05183, 0.0], [-0.009223, 0.05704, 0.0], [-0.01745, 0.04166, 0.0], [-0.01689, -0.04126, 0.0]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=True, center='POINT')
create_curve(name='tube_15', profile_name='part_section_15', control_points=[[0.4371, 0.40245, -0.0201608], [-0.3803, 0.39875, -0.0309008], [-0.4176, 0.39705, -0.0474208]], points_radius=[0.798, 0.859, 0.672], handle_type=[1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='both')
