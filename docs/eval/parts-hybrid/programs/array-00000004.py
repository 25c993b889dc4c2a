import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: object
# part_1: array
create_primitive(name='part_piece1_1', primitive_type='torus', location=[-0.486949, 0.530321, 0.483365], scale=[0.0620977, 0.0287724, 0.0514935], rotation=[0.10284, 0.445472, 0.63823, 0.619387], apply=True)
create_primitive(name='part_piece2_1', primitive_type='torus', location=[0.1253, -0.416926, 0.488253], scale=[0.062054, 0.0288596, 0.0500971], rotation=[0.227641, -0.255994, -0.674268, -0.654224], apply=True)
create_primitive(name='part_piece3_1', primitive_type='torus', location=[-0.655684, 0.642763, 0.394095], scale=[0.0620686, 0.0288596, 0.0501407], rotation=[0.100336, 0.386935, 0.693579, 0.599302], apply=True)
create_primitive(name='part_piece4_1', primitive_type='torus', location=[-0.822966, 0.75986, 0.307822], scale=[0.0627086, 0.0286705, 0.0499516], rotation=[0.11016, 0.431545, 0.64972, 0.616033], apply=True)
create_primitive(name='part_piece5_1', primitive_type='torus', location=[0.344511, -0.437582, 0.51205], scale=[0.0627086, 0.0287287, 0.05433], rotation=[0.129874, -0.301718, -0.638171, -0.696302], apply=True)
create_primitive(name='part_piece6_1', primitive_type='torus', location=[-0.273178, -0.269719, 0.482638], scale=[0.0618067, 0.0286996, 0.0577484], rotation=[0.550378, -0.035148, -0.691635, 0.466358], apply=True)
create_primitive(name='part_piece7_1', primitive_type='torus', location=[-0.303667, 0.155524, 0.54827], scale=[0.0632323, 0.028656, 0.0523372], rotation=[0.237333, 0.621041, -0.233242, -0.709633], apply=True)
create_primitive(name='part_piece8_1', primitive_type='torus', location=[0.524011, -0.546387, 0.565536], scale=[0.062214, 0.028816, 0.056221], rotation=[0.12261, 0.406176, 0.514661, 0.745059], apply=True)
create_primitive(name='part_piece9_1', primitive_type='torus', location=[-0.094449, -0.391762, 0.482201], scale=[0.0620395, 0.0285687, 0.0537772], rotation=[0.180498, -0.369195, -0.617162, -0.670989], apply=True)
create_primitive(name='part_piece10_1', primitive_type='torus', location=[-0.327086, -0.0624359, 0.510741], scale=[0.0627813, 0.0287142, 0.0525408], rotation=[0.199248, 0.637434, -0.200975, -0.71665], apply=True)
create_primitive(name='part_piece11_1', primitive_type='torus', location=[-0.351233, 0.367986, 0.542583], scale=[0.0618795, 0.0288451, 0.0537627], rotation=[0.571539, -0.155439, -0.643908, 0.484318], apply=True)
join_obj(name='array_1', seq_name=['part_piece1_1', 'part_piece2_1', 'part_piece3_1', 'part_piece4_1', 'part_piece5_1', 'part_piece6_1', 'part_piece7_1', 'part_piece8_1', 'part_piece9_1', 'part_piece10_1', 'part_piece11_1'])
