import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: mug
# part_1: mug body
create_primitive(name='mug body_1', primitive_type='cube', location=[-0.070202, -0.29948, -0.0149887], scale=[0.322073, 0.327669, 0.0228839], rotation=[0.687913, -0.677213, -0.177003, -0.191904])

# part_2: mug body
create_arc_by_3Dpoints(name='part_section_2', control_points=[[0.214649, 0.106525, 0.0], [-0.0260517, 0.0422403, 0.0], [-0.0800936, -0.200959, 0.0]])
create_curve(name='mug body_2', profile_name='part_section_2', control_points=[[-0.425452, -0.245418, -0.0634545], [-0.394274, -0.168772, 0.02955], [-0.273459, -0.18576, 0.193165], [-0.310133, -0.0259929, 0.174178], [-0.281054, 0.101637, 0.253722], [-0.393574, 0.184879, 0.151294], [-0.39977, 0.275615, 0.168882], [-0.147947, 0.293802, 0.44109]], points_radius=[0.912, 0.848, 1.088, 1.189, 1.122, 0.883, 0.868, 0.488], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_3: mug body
create_arc_by_3Dpoints(name='part_section_3', control_points=[[0.194463, -0.0906462, 0.0], [0.0111222, 0.0364543, 0.0], [-0.211651, 0.0243229, 0.0]])
create_curve(name='mug body_3', profile_name='part_section_3', control_points=[[0.0858682, -0.326861, 0.286], [0.0163071, -0.085541, 0.295493], [0.0568086, 0.0946422, 0.333866], [0.00711059, 0.224951, 0.363145], [0.193213, 0.331176, 0.347256]], points_radius=[0.892, 1.112, 1.071, 0.944, 0.683], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_4: mug body
create_arc_by_3Dpoints(name='part_section_4', control_points=[[-0.0988105, -0.0261316, 0.0], [0.0188367, -0.00968319, 0.0], [0.0254421, 0.108923, 0.0]])
create_curve(name='mug body_4', profile_name='part_section_4', control_points=[[0.151942, -0.310073, -0.232136], [0.25407, -0.116609, -0.178374], [0.0999982, -0.113212, -0.322472], [0.0346442, -0.0503957, -0.36774], [0.224391, 0.145107, -0.265213], [0.215397, 0.261625, -0.293293], [0.0141686, 0.241339, -0.389925], [-0.0701021, -0.040133, -0.384928]], points_radius=[0.98, 0.964, 0.939, 0.719, 1.181, 1.101, 1.261, 0.56], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_5: mug body
create_primitive(name='mug body_5', primitive_type='torus', location=[0.294441, -0.0214861, 0.0687124], scale=[0.197261, 0.0847803, 1.22504], rotation=[0.484146, -0.564515, 0.46714, 0.478232])
create_primitive(name='part_add1_5', primitive_type='cone', location=[0.28275, 0.0091024, 0.142001], scale=[0.0574096, 0.347955, 0.171279], rotation=[0.012394, 0.031421, 0.036462, 0.998764])
boolean_operation(name1='mug body_5', name2='part_add1_5', operation='UNION')
create_primitive(name='part_add2_5', primitive_type='cube', location=[0.31043, 0.0465261, 0.253722], scale=[0.216448, 0.251823, 0.0521833], rotation=[0.458077, -0.607275, -0.474352, 0.44314])
boolean_operation(name1='mug body_5', name2='part_add2_5', operation='UNION')
create_primitive(name='part_add3_5', primitive_type='cube', location=[0.244576, 0.0604663, -0.191464], scale=[0.0578993, 0.0418805, 0.00475865], rotation=[0.508109, 0.330763, -0.338523, -0.7196])
boolean_operation(name1='mug body_5', name2='part_add3_5', operation='UNION')
create_primitive(name='part_cut4_5', primitive_type='cylinder', location=[0.14045, 0.371048, 0.0414017], scale=[0.242929, 0.329568, 1.39102], rotation=[0.126384, -0.0174, 0.695397, 0.707211])
boolean_operation(name1='mug body_5', name2='part_cut4_5', operation='INTERSECT')

# part_6: mug body
create_primitive(name='mug body_6', primitive_type='torus', location=[-0.14365, 0.0658025, -0.365042], scale=[0.117018, 0.0229039, 1.01299], rotation=[0.649892, -0.750655, 0.062308, 0.10137])

# part_7: mug body
create_rectangle(name='part_section_7', width=0.208353, length=0.0602976, rotation_rad=0.3611)
create_curve(name='mug body_7', profile_name='part_section_7', control_points=[[-0.406465, -0.0364655, -0.125611], [-0.359498, -0.190657, -0.164284], [-0.294444, -0.152584, -0.250423], [-0.322624, 0.214758, -0.300188], [-0.352803, 0.267021, -0.285598], [-0.425752, 0.223951, -0.179673], [-0.459328, 0.208762, -0.0338854]], points_radius=[0.842, 0.754, 0.932, 1.098, 1.032, 1.127, 0.949], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True, thickness=0.0, fill_caps='none')

# part_8: plate
create_primitive(name='plate_8', primitive_type='cube', location=[0.285248, -0.0360658, 0.0486666], scale=[0.173978, 0.0487657, 0.00219845], rotation=[0.511315, -0.552816, -0.520515, 0.402512])

# part_9: block
create_primitive(name='block_9', primitive_type='cube', location=[0.368889, -0.155282, 0.00138782], scale=[0.0466572, 0.0387827, 0.0408213], rotation=[0.807747, -0.235233, -0.527421, 0.118478])

# part_10: mug body
create_primitive(name='mug body_10', primitive_type='cylinder', location=[0.465121, 0.028179, 3.06762e-05], scale=[0.0357448, 0.0486857, 0.216148], rotation=[0.70731, -0.706903, -0.000866, 0.000704])

# part_11: tube
create_arc_by_3Dpoints(name='part_section_11', control_points=[[-0.0500048, 0.0136104, 0.0], [0.00188767, 0.000646345, 0.0], [0.055361, -0.000747974, 0.0]])
create_curve(name='tube_11', profile_name='part_section_11', control_points=[[0.261165, -0.0846416, 0.21375], [0.216097, -0.0672039, 0.266114], [0.191914, -0.0904575, 0.284601], [0.151942, -0.105817, 0.312981], [0.118165, -0.0937352, 0.334865], [0.0137789, -0.0910071, 0.373138], [-0.0381346, -0.069872, 0.387328]], points_radius=[0.904, 0.645, 0.929, 1.224, 1.211, 1.121, 1.007], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_12: tube
create_arc_by_3Dpoints(name='part_section_12', control_points=[[0.0449084, -0.0253522, 0.0], [-0.000210352, 0.000193164, 0.0], [-0.0488456, 0.0181572, 0.0]])
create_curve(name='tube_12', profile_name='part_section_12', control_points=[[-0.369491, 0.0615455, 0.267213], [-0.387579, 0.0476453, 0.230039], [-0.425752, 0.0550501, 0.169382], [-0.455331, 0.033825, 0.0643655], [-0.448136, -0.032998, 0.0235442]], points_radius=[0.981, 0.968, 1.107, 1.453, 0.907], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_13: tube
create_arc_by_3Dpoints(name='part_section_13', control_points=[[0.0591784, 0.0116418, 0.0], [0.00605974, 0.0019826, 0.0], [-0.0462574, -0.011352, 0.0]])
create_curve(name='tube_13', profile_name='part_section_13', control_points=[[-0.128961, 0.0762452, 0.360847], [-0.182923, 0.0843095, 0.345258], [-0.235486, 0.107833, 0.326471], [-0.277656, 0.119824, 0.303887]], points_radius=[1.142, 0.971, 1.168, 0.915], handle_type=[1, 1, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_14: cone
create_primitive(name='cone_14', primitive_type='cone', location=[-0.432247, 0.239041, 0.101329], scale=[0.0651542, 0.0612569, 0.00359747], rotation=[0.189407, -0.784129, 0.125905, -0.577421])

# part_15: tube
create_arc_by_3Dpoints(name='part_section_15', control_points=[[0.0253522, 0.00658537, 0.0], [-0.0082432, 0.00775654, 0.0], [-0.0017038, -0.0252123, 0.0]])
create_curve(name='tube_15', profile_name='part_section_15', control_points=[[0.3534, 0.314587, 0.128211], [0.364092, 0.317885, 0.0444995], [0.3534, 0.307892, -0.105825], [0.336512, 0.299798, -0.145797], [0.307632, 0.313888, -0.192863]], points_radius=[1.0, 0.84, 0.987, 1.086, 1.016], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='none')
