import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: object
# part_1: array
create_primitive(name='part_piece1_1', primitive_type='torus', location=[-0.421301, 0.0087163, 0.225724], scale=[0.118473, 0.103383, 0.135445], rotation=[0.41254, 0.53652, -0.714386, -0.17779], apply=True)
create_primitive(name='part_piece2_1', primitive_type='torus', location=[0.637978, -0.451383, 0.21205], scale=[0.118226, 0.103422, 0.133368], rotation=[0.278819, -0.791831, -0.199467, 0.505446], apply=True)
create_primitive(name='part_piece3_1', primitive_type='torus', location=[-0.212484, -0.312457, -0.10824], scale=[0.118849, 0.103123, 0.133627], rotation=[0.212662, 0.716502, 0.618589, -0.242379], apply=True)
create_primitive(name='part_piece4_1', primitive_type='torus', location=[0.662263, -0.1697, 0.632749], scale=[0.118758, 0.103694, 0.132459], rotation=[0.415747, -0.289619, -0.025276, -0.861763], apply=True)
create_primitive(name='part_piece5_1', primitive_type='torus', location=[0.254147, -0.514106, -0.113954], scale=[0.118615, 0.103603, 0.133498], rotation=[0.556303, 0.530953, 0.638195, -0.036374], apply=True)
join_obj(name='array_1', seq_name=['part_piece1_1', 'part_piece2_1', 'part_piece3_1', 'part_piece4_1', 'part_piece5_1'])
