import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: bottle
# part_1: bottle body
create_curve(name='part_profile_1', control_points=[[0.04343, -0.001132, 0.0], [0.03533, 0.02644, 0.0], [0.05243, 0.09515, 0.0], [0.1428, 0.2333, 0.0], [0.1685, 0.355, 0.0], [0.1757, 0.4936, 0.0], [0.1387, 0.9383, 0.0], [0.1369, 0.9463, 0.0], [0.02602, 0.9473, 0.0]], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1])
bezier_rotation(name='bottle body_1', profile_name='part_profile_1', location=[-0.000934, 0.4553, 0.0003754], rotation=[0.706776, 0.707437, 0.000533, 0.000534], thickness=0.007769)
transform_object('bottle body_1', location=[0.000158049, -0.00343598, 1.54153e-05], rotation=[1.0, 0.0, 0.0, 0.0], scale=0.992998)
