import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: object
# part_1: box
create_primitive(name='box_1', primitive_type='cube', location=[-1.62533e-07, 5.00329e-05, -8.35964e-08], scale=[0.497592, 0.497592, 0.35265], rotation=[0.639217, -0.639217, -0.302327, -0.302327])
