import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: object
# part_1: box
create_primitive(name='box_1', primitive_type='cube', location=[0.0148364, -0.0369699, -0.0364086], scale=[0.630643, 0.315133, 0.311783], rotation=[0.67562, 0.240068, -0.250478, 0.650512])
