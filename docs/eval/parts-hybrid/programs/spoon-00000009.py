import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: object
# part_1: rod
create_spoon(name='rod_1', z_depth=0.01065, thickness=0.006556, x_anchors=[0.0, 0.35, 0.7, 0.79, 0.91, 1.0], y_anchors=[0.02478, 0.02182, 0.02297, 0.0729, 0.09022, 0.07131], z_anchors=[0.02602, 0.003546, 0.0, 0.004793, 0.01324, 0.03075], location=[0.46146, -0.17242, -0.0127589], rotation=[0.624024, -0.042278, -0.694492, -0.355651], scale=[2.09516, 2.09516, 2.09516])
