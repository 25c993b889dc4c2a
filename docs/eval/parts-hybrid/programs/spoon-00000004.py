import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: object
# part_1: rod
create_spoon(name='rod_1', z_depth=0.03707, thickness=0.006853, x_anchors=[0.0, 0.325, 0.65, 0.755, 0.895, 1.0], y_anchors=[0.03019, 0.02847, 0.01921, 0.06214, 0.0932, 0.0701], z_anchors=[0.004612, 0.0004137, 0.0, 0.001372, 0.00347, 0.008613], location=[-0.188441, 0.655869, -0.00523877], rotation=[0.611023, -0.549296, -0.307435, -0.480008], scale=[2.08826, 2.08826, 2.08826])
