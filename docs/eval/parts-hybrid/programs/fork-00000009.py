import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: object
# part_1: rod
create_fork(name='rod_1', x_tip=0.88, thickness=0.006939, n_cuts=4, x_anchors=[0.0, 0.36, 0.72, 0.804, 0.916, 1.0], y_anchors=[0.02638, 0.02228, 0.02147, 0.06411, 0.07431, 0.06105], z_anchors=[0.02021, 0.001073, 0.0, 0.002618, 0.01343, 0.03115], location=[-0.0589728, 0.369745, -0.19384], rotation=[0.957518, -0.002935, 0.283824, -0.050933], scale=[2.06865, 2.06865, 2.06865])
