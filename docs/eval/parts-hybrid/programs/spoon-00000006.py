import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: object
# part_1: rod
create_spoon(name='rod_1', z_depth=0.03085, thickness=0.004508, x_anchors=[0.0, 0.34, 0.68, 0.776, 0.904, 1.0], y_anchors=[0.02252, 0.01808, 0.01465, 0.05418, 0.07443, 0.05125], z_anchors=[0.009952, 0.001315, 0.0, 0.002842, 0.005647, 0.01314], location=[0.0355584, -0.545523, -0.317625], rotation=[0.793678, -0.549947, 0.253258, -0.059111], scale=[2.04734, 2.04734, 2.04734])
