import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: object
# part_1: block
create_primitive(name='block_1', primitive_type='cube', location=[0.124595, 0.104151, 0.0640455], scale=[1.08939, 0.800522, 0.0739482], rotation=[0.014761, 0.859906, -0.352376, -0.369018])
create_primitive(name='part_cut1_1', primitive_type='cylinder', location=[0.101753, 0.0238251, -0.00441677], scale=[0.501152, 1.00114, 1.00094], rotation=[0.371675, 0.054344, 0.922991, 0.083616])
boolean_operation(name1='block_1', name2='part_cut1_1', operation='INTERSECT')
