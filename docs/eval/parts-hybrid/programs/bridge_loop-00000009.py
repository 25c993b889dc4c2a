import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: object
# part_1: block
create_primitive(name='block_1', primitive_type='cube', location=[-0.146759, -0.124727, 0.106546], scale=[0.432689, 0.440068, 0.719997], rotation=[0.791282, 0.48993, -0.203297, 0.304157])
create_primitive(name='part_add1_1', primitive_type='cube', location=[-0.0615812, -0.153445, 0.0500733], scale=[0.778086, 0.381193, 0.407883], rotation=[0.41124, 0.57359, -0.694588, -0.139369])
boolean_operation(name1='block_1', name2='part_add1_1', operation='UNION')
create_primitive(name='part_cut2_1', primitive_type='cube', location=[-2.0011, -1.41209, -0.0493069], scale=[1.40514, 2.60116, 2.40632], rotation=[0.420271, 0.073185, -0.86841, 0.252746])
boolean_operation(name1='block_1', name2='part_cut2_1', operation='INTERSECT')
create_primitive(name='part_cut3_1', primitive_type='cube', location=[0.057157, 0.329342, 0.114223], scale=[0.397521, 1.96955, 1.14609], rotation=[0.142738, -0.344592, -0.717603, -0.588156])
boolean_operation(name1='block_1', name2='part_cut3_1', operation='INTERSECT')
