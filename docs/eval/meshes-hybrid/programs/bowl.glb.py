import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: bowl
# part_1: bowl
create_curve(name='part_profile_1', control_points=[[0.0, 0.5606, 0.0], [0.1463, 0.5603, 0.0], [0.1568, 0.5209, 0.0], [0.3285, 0.409, 0.0], [0.4026, 0.3451, 0.0], [0.4538, 0.2748, 0.0], [0.4787, 0.2142, 0.0], [0.4895, 0.15, 0.0], [0.4999, 0.0003009, 0.0]], handle_type=[1, 1, 1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1])
bezier_rotation(name='bowl_1', profile_name='part_profile_1', location=[0.0001362, 0.2777, -1.789e-05], rotation=[0.704547, 0.709607, 0.005941, 0.005984], thickness=0.00864)
transform_object('bowl_1', location=[-0.00747326, -0.0140044, -0.0145872], rotation=[1.0, 0.0, 0.0, 0.0], scale=0.990602)
