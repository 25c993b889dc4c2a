import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: object
# part_1: box
create_primitive(name='box_1', primitive_type='cube', location=[1.67366e-07, -0.000149986, 1.01274e-05], scale=[0.499615, 0.310311, 0.22315], rotation=[0.706886, 0.706886, -0.0176605, 0.0176605])
