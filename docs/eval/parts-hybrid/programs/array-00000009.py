import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: object
# part_1: array
create_primitive(name='part_piece1_1', primitive_type='torus', location=[-0.42182, 0.00923574, 0.225906], scale=[0.11807, 0.103448, 0.138692], rotation=[0.417942, 0.528819, -0.718782, -0.170374], apply=True)
create_primitive(name='part_piece2_1', primitive_type='torus', location=[0.637329, -0.450863, 0.212946], scale=[0.117538, 0.103461, 0.134017], rotation=[0.249194, -0.803062, -0.155378, 0.518508], apply=True)
create_primitive(name='part_piece3_1', primitive_type='torus', location=[0.25403, -0.514106, -0.113695], scale=[0.1182, 0.102811, 0.134147], rotation=[0.559652, 0.538936, 0.628725, -0.032289], apply=True)
create_primitive(name='part_piece4_1', primitive_type='torus', location=[0.662652, -0.169415, 0.632749], scale=[0.118914, 0.104253, 0.13155], rotation=[0.015893, 0.836742, 0.464522, -0.289533], apply=True)
create_primitive(name='part_piece5_1', primitive_type='torus', location=[-0.211445, -0.312743, -0.10837], scale=[0.117473, 0.103889, 0.137393], rotation=[0.684568, -0.258229, -0.186507, -0.655667], apply=True)
join_obj(name='array_1', seq_name=['part_piece1_1', 'part_piece2_1', 'part_piece3_1', 'part_piece4_1', 'part_piece5_1'])
