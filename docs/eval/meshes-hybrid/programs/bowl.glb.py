import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: bowl
# part_1: bowl
create_curve(name='part_profile_1', control_points=[[0.0, 0.5609, 0.0], [0.1536, 0.5607, 0.0], [0.1533, 0.5194, 0.0], [0.3411, 0.3991, 0.0], [0.4045, 0.3431, 0.0], [0.4498, 0.2817, 0.0], [0.4813, 0.2075, 0.0], [0.4852, 0.1893, 0.0], [0.4978, 0.0009232, 0.0]], handle_type=[1, 1, 1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1])
bezier_rotation(name='bowl_1', profile_name='part_profile_1', location=[0.0001362, 0.2777, -1.789e-05], rotation=[0.704547, 0.709607, 0.005941, 0.005984], thickness=0.008926)
transform_object('bowl_1', location=[-0.00747326, -0.0140044, -0.0145872], rotation=[1.0, 0.0, 0.0, 0.0], scale=0.990602)
