import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

create_primitive(name='part', primitive_type='cube', location=[-0.179893, 0.0333041, -0.112378], scale=[1.20734, 0.366746, 0.223295], rotation=[0.832362, 0.250383, 0.408701, 0.27829])
