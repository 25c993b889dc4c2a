import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

create_primitive(name='part', primitive_type='cube', location=[0.0443398, 0.0334508, 0.0172879], scale=[0.964961, 0.639653, 0.610761], rotation=[0.32551, -0.593543, 0.131734, 0.724152])
