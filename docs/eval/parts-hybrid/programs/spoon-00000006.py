import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: object
# part_1: rod
create_spoon(name='rod_1', z_depth=0.0234, thickness=0.005159, x_anchors=[0.0, 0.29, 0.58, 0.706, 0.874, 1.0], y_anchors=[0.01993, 0.02034, 0.01233, 0.0264, 0.07774, 0.05281], z_anchors=[0.01158, 0.004996, 0.0, 0.00321, 0.005666, 0.01418], location=[0.0353437, -0.546402, -0.31546], rotation=[0.794064, -0.5495, 0.253003, -0.059182], scale=[2.04608, 2.04608, 2.04608])
