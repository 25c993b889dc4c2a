import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: bowl
# part_1: bowl
create_curve(name='part_profile_1', control_points=[[0.0, 0.0043, 0.0], [0.1378, 0.006812, 0.0], [0.1424, 0.01056, 0.0], [0.1574, 0.04959, 0.0], [0.337, 0.1666, 0.0], [0.3999, 0.2232, 0.0], [0.4435, 0.2825, 0.0], [0.4713, 0.3497, 0.0], [0.4916, 0.5605, 0.0]], handle_type=[1, 1, 1, 1, 0, 0, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1])
bezier_rotation(name='bowl_1', profile_name='part_profile_1', location=[0.005907, -0.281, -0.004982], rotation=[0.71045, -0.703723, -0.00413, 0.004091], thickness=0.008602)
transform_object('bowl_1', location=[-0.00747326, -0.0140044, -0.0145872], rotation=[1.0, 0.0, 0.0, 0.0], scale=0.990602)
