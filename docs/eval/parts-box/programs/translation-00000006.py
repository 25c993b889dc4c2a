import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

create_primitive(name='part', primitive_type='cube', location=[0.45514, -0.452826, 0.52139], scale=[0.526036, 0.526, 0.0747364], rotation=[0.352503, 0.445373, 0.782885, 0.253918])
