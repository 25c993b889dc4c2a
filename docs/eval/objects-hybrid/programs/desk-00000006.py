import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: desk
# part_1: drawer cabinet
create_curve(name='part_section_1', control_points=[[-0.09784, 0.01949, 0.0], [0.02873, -0.05725, 0.0], [0.09004, -0.02311, 0.0], [-0.07981, 0.05238, 0.0]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=True, center='POINT')
create_curve(name='drawer cabinet_1', profile_name='part_section_1', control_points=[[-0.1804, 0.24435, -0.220655], [-0.1772, 0.02966, -0.220255], [-0.2156, -0.06324, -0.224055], [-0.3063, -0.11765, -0.237755], [-0.3112, -0.22855, -0.216355], [-0.3976, -0.23845, -0.174255], [-0.4762, -0.27625, -0.059325]], points_radius=[0.285, 0.386, 0.613, 1.032, 1.262, 1.301, 1.141], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_2: drawer cabinet
create_primitive(name='drawer cabinet_2', primitive_type='cube', location=[-0.4993, -0.03735, -0.054055], scale=[0.2398, 0.1799, 0.0007], rotation=[0.524423, 0.474321, 0.524423, 0.474321])

# part_3: drawer cabinet
create_curve(name='part_section_3', control_points=[[-0.01216, 0.04181, 0.0], [-0.07513, 0.03929, 0.0], [-0.03915, -0.07788, 0.0], [0.05527, 0.06649, 0.0]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=True, center='POINT')
create_curve(name='drawer cabinet_3', profile_name='part_section_3', control_points=[[-0.2304, -0.27795, 0.150045], [-0.3122, -0.24535, 0.120245], [-0.3222, -0.22085, 0.195545], [-0.3508, -0.21275, 0.145445], [-0.3762, -0.19925, 0.176145], [-0.4093, -0.19845, 0.127745], [-0.4758, -0.20135, 0.130245], [-0.4687, -0.10445, 0.216445]], points_radius=[0.468, 0.809, 0.858, 0.964, 1.133, 1.247, 1.329, 0.612], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_4: drawer cabinet
create_curve(name='part_section_4', control_points=[[-0.03581, 0.1075, 0.0], [-0.03902, -0.07763, 0.0], [0.03459, -0.1225, 0.0], [-0.024, 0.1002, 0.0]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=True, center='POINT')
create_curve(name='drawer cabinet_4', profile_name='part_section_4', control_points=[[-0.272, 0.29025, -0.167355], [-0.1784, 0.19075, -0.163455], [-0.1878, 0.01094, -0.047825], [-0.2051, -0.25635, -0.099855], [-0.2569, -0.21295, 0.059605], [-0.2324, -0.26755, 0.183645]], points_radius=[0.357, 0.802, 1.106, 0.984, 1.197, 0.848], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_5: drawer cabinet
create_primitive(name='drawer cabinet_5', primitive_type='cube', location=[-0.3285, -0.03555, 0.227045], scale=[0.2052, 0.1201, 0.0087], rotation=[0.967597, 0.0, 0.0, -0.252499])

# part_6: drawer cabinet
create_primitive(name='drawer cabinet_6', primitive_type='cube', location=[0.344, -0.01287, -0.007638], scale=[0.2295, 0.2653, 0.156], rotation=[0.707454, 0.000731, -0.706759, -0.00092])

# part_7: disc
create_primitive(name='disc_7', primitive_type='cylinder', location=[-0.188, -0.03835, 0.130245], scale=[0.1263, 0.0628, 0.0], rotation=[0.377127, -0.598143, -0.377127, 0.598143])

# part_8: cone
create_primitive(name='cone_8', primitive_type='cone', location=[-0.5, -0.02105, 0.143445], scale=[0.134, 0.0, 0.0572], rotation=[0.0166003, 0.706912, -0.706912, 0.0166003])

# part_9: plate
create_primitive(name='plate_9', primitive_type='cube', location=[-0.0008, 0.10355, -0.228355], scale=[0.1409, 0.4628, 0.0094], rotation=[0.707107, -0.000100001, -0.000100001, -0.707107])

# part_10: tube
create_arc_by_3Dpoints(name='part_section_10', control_points=[[-0.04895, -0.1013, 0.0], [0.05542, -0.003412, 0.0], [-0.06474, 0.07426, 0.0]])
create_curve(name='tube_10', profile_name='part_section_10', control_points=[[-0.167, 0.11585, 0.058265], [-0.2133, 0.17955, 0.184845], [-0.2808, 0.15435, 0.218245], [-0.3332, 0.20145, 0.165045], [-0.4466, 0.21965, 0.201145], [-0.5217, 0.17835, 0.048835]], points_radius=[0.807, 1.075, 1.093, 1.032, 0.979, 1.009], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.02814, fill_caps='none')

# part_11: desk top
create_primitive(name='desk top_11', primitive_type='cube', location=[0.0, 0.26355, -0.009055], scale=[0.24, 0.5, 0.0134], rotation=[0.5, 0.5, 0.5, -0.5])

# part_12: plate
create_primitive(name='plate_12', primitive_type='cube', location=[0.004954, 0.19105, 0.038975], scale=[0.007732, 0.1945, 0.144], rotation=[0.000211, 0.707017, -0.707197, -0.000288])
