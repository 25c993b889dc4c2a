import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: object
# part_1: rod
create_spoon(name='rod_1', z_depth=0.007805, thickness=0.006945, x_anchors=[0.0, 0.345, 0.69, 0.783, 0.907, 1.0], y_anchors=[0.02435, 0.02112, 0.02188, 0.06825, 0.0902, 0.07084], z_anchors=[0.02612, 0.00458, 0.0, 0.005136, 0.01213, 0.0314], location=[0.460509, -0.173982, -0.0137876], rotation=[0.624473, -0.042767, -0.694906, -0.353991], scale=[2.0938, 2.0938, 2.0938])
