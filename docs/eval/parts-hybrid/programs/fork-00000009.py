import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: object
# part_1: rod
create_fork(name='rod_1', x_tip=0.88, thickness=0.006677, n_cuts=3, x_anchors=[0.0, 0.36, 0.72, 0.804, 0.916, 1.0], y_anchors=[0.02654, 0.02249, 0.02204, 0.06431, 0.07457, 0.06222], z_anchors=[0.0192, -0.001335, 0.0, 0.003372, 0.01128, 0.03047], location=[-0.0589553, 0.370043, -0.193682], rotation=[0.957456, -0.002316, 0.28396, -0.051375], scale=[2.06882, 2.06882, 2.06882])
