import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: object
# part_1: tube
create_curve(name='part_section_1', control_points=[[-0.0588095, -0.216027, 0.0], [0.114753, -0.211471, 0.0], [0.260827, -0.0443065, 0.0], [0.226468, 0.128174, 0.0], [0.0850251, 0.210142, 0.0], [-0.208434, 0.171664, 0.0], [-0.283417, 0.022381, 0.0], [-0.199702, -0.14, 0.0]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=True, center='POINT')
create_arc_by_3Dpoints(name='tube_1', profile_name='part_section_1', control_points=[[-0.370287, -0.138377, 0.933898], [-0.123128, -0.377906, -0.0915474], [0.732249, -0.543856, -0.732624]], points_radius=[1.173, 0.805], thickness=0.0, fill_caps='start')
