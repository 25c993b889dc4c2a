import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: chair
# part_1: leg
create_curve(name='part_section_1', control_points=[[-0.0139, 0.02939, 0.0], [-0.01907, 0.002292, 0.0], [-0.009132, -0.02777, 0.0], [0.03559, -0.001119, 0.0]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=True, center='POINT')
create_curve(name='leg_1', profile_name='part_section_1', control_points=[[-0.2247, -0.02256, -0.1527], [-0.2259, -0.3109, -0.153], [-0.2049, -0.3255, -0.1495], [-0.1724, -0.3437, -0.09402], [-0.1768, -0.3778, -0.05757], [-0.2304, -0.4258, -0.1527], [-0.2268, -0.5015, -0.1613]], points_radius=[1.013, 1.101, 1.377, 2.346, 2.55, 1.118, 0.806], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_2: leg
create_curve(name='part_section_2', control_points=[[0.02134, 0.02129, 0.0], [-0.01694, 0.01949, 0.0], [-0.01421, -0.01145, 0.0], [0.01578, -0.03016, 0.0]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=True, center='POINT')
create_curve(name='leg_2', profile_name='part_section_2', control_points=[[-0.2247, -0.0249, 0.2091], [-0.2199, -0.3251, 0.2111], [-0.1856, -0.3627, 0.1277], [-0.2243, -0.4196, 0.2099], [-0.2278, -0.4965, 0.2226]], points_radius=[1.026, 1.09, 1.943, 0.952, 0.663], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_3: leg
create_curve(name='part_section_3', control_points=[[0.01981, -0.01351, 0.0], [0.01924, 0.01339, 0.0], [-0.003029, 0.02512, 0.0], [-0.02505, 0.01203, 0.0], [-0.02305, -0.01439, 0.0], [-0.002792, -0.02612, 0.0]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=True, center='POINT')
create_curve(name='leg_3', profile_name='part_section_3', control_points=[[0.2259, -0.5003, -0.1522], [0.2316, -0.3567, -0.156], [0.2253, -0.02469, -0.1485]], points_radius=[0.897, 0.782, 1.111], handle_type=[1, 1, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_4: leg
create_curve(name='part_section_4', control_points=[[-0.01225, -0.03241, 0.0], [0.01644, -0.00421, 0.0], [0.01103, 0.02608, 0.0], [-0.01215, 0.02417, 0.0]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=True, center='POINT')
create_curve(name='leg_4', profile_name='part_section_4', control_points=[[0.2266, 0.006481, 0.199], [0.2255, -0.2892, 0.2122], [0.2484, -0.3395, 0.1656], [0.2221, -0.3978, 0.131], [0.178, -0.4119, 0.1495], [0.114, -0.365, 0.2056], [-0.1429, -0.3619, 0.2026]], points_radius=[1.37, 1.093, 1.916, 2.822, 3.531, 0.876, 0.543], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_5: leg
create_circle(name='part_section_5', radius=0.01314, center='MEDIAN')
create_curve(name='leg_5', profile_name='part_section_5', control_points=[[0.2177, -0.3625, 0.03201], [0.2176, -0.3611, -0.08565], [0.2326, -0.3432, -0.147], [0.203, -0.3468, -0.1558], [0.1521, -0.3618, -0.146], [-0.105, -0.3627, -0.1455]], points_radius=[0.994, 1.031, 2.07, 1.907, 1.043, 0.972], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_6: seat
create_primitive(name='seat_6', primitive_type='cube', location=[0.0, -0.0096, 0.0286], scale=[0.224, 0.268, 0.0163], rotation=[0.4998, 0.5002, 0.5, -0.5])

# part_7: backrest
create_primitive(name='backrest_7', primitive_type='cube', location=[0.0, 0.253, -0.2388], scale=[0.247, 0.268, 0.014], rotation=[0.707107, -0.000100001, -0.000400004, -0.707107])
