import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: bottle
# part_1: bottle body
create_curve(name='part_profile_1', control_points=[[0.0, 0.003906, 0.0], [0.1349, 0.004835, 0.0], [0.1381, 0.01079, 0.0], [0.1743, 0.4121, 0.0], [0.1743, 0.5366, 0.0], [0.1576, 0.66, 0.0], [0.1306, 0.7521, 0.0], [0.0492, 0.8641, 0.0], [0.04383, 0.9481, 0.0]], handle_type=[1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1])
bezier_rotation(name='bottle body_1', profile_name='part_profile_1', location=[-8.802e-05, -0.4958, -0.0003891], rotation=[0.707439, -0.706774, 8.7e-05, -8.7e-05], thickness=0.007812)
transform_object('bottle body_1', location=[0.000158049, -0.00343598, 1.54153e-05], rotation=[1.0, 0.0, 0.0, 0.0], scale=0.992998)
