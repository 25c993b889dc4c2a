import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: object
# part_1: panel
create_curve(name='panel_1', control_points=[[0.286984, 0.410366, 0.580081], [-0.0341989, 0.766661, 0.0446195], [-0.173416, 0.744979, -0.121506], [-0.460394, 0.515701, -0.394633], [-0.743877, 0.00844991, -0.559189], [-0.874292, -0.337336, -0.592845], [-0.51379, -0.722594, 0.00275398], [-0.209531, -0.789581, 0.408568]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=True)
fill_grid(name='panel_1')
