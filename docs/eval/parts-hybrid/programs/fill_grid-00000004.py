import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: object
# part_1: ring
create_primitive(name='ring_1', primitive_type='torus', location=[-0.256196, -0.0142109, 0.0595541], scale=[0.557095, 0.00032361, 3.06216], rotation=[0.51619, -0.109598, 0.589488, 0.611588])
