import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: object
# part_1: rod
create_spoon(name='rod_1', z_depth=0.02758, thickness=0.007387, x_anchors=[0.0, 0.325, 0.65, 0.755, 0.895, 1.0], y_anchors=[0.02917, 0.02757, 0.01876, 0.06196, 0.09257, 0.06725], z_anchors=[0.005103, 0.0003449, 0.0, 0.001722, 0.004101, 0.009185], location=[-0.189235, 0.655791, -0.00498703], rotation=[0.611099, -0.549564, -0.307248, -0.479724], scale=[2.08826, 2.08826, 2.08826])
