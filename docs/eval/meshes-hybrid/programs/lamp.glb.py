import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: object
# part_1: lamp base
create_primitive(name='lamp base_1', primitive_type='cylinder', location=[0.000121769, -0.606968, -0.138046], scale=[0.20903, 0.208732, 0.029961], rotation=[0.700408, -0.698808, 0.102601, 0.102801])

# part_2: body
create_curve(name='part_profile_2', control_points=[[0.0, 0.0, 0.0], [0.02004, 0.003666, 0.0], [0.02001, 0.5961, 0.0], [0.01395, 0.6204, 0.0], [0.01577, 0.6391, 0.0], [0.02823, 0.6522, 0.0], [0.03077, 0.6893, 0.0], [0.0226, 0.693, 0.0], [0.0, 0.6932, 0.0]], handle_type=[1, 1, 1, 1, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 0, 0, 1, 1])
bezier_rotation(name='body_2', profile_name='part_profile_2', location=[0.004894, -0.4091, -0.001135], rotation=[0.707667, -0.706546, 0.000199, -0.000199], thickness=0.0)
transform_object('body_2', location=[-0.00505422, -0.139735, -0.136851], rotation=[1.0, 0.0, 0.0, 0.0], scale=0.995383)

# part_3: lamp shade
create_arc_by_3Dpoints(name='part_section_3', control_points=[[-0.0584489, 0.0789936, 0.0], [-0.0114469, -0.0123228, 0.0], [0.0808251, -0.0574037, 0.0]])
create_curve(name='lamp shade_3', profile_name='part_section_3', control_points=[[-0.328155, -0.0421183, -0.122548], [-0.292023, -0.0141182, -0.235106], [-0.287942, 0.0438131, -0.222773], [-0.303171, 0.073376, -0.133146], [-0.300782, 0.0977628, -0.121632], [-0.271817, 0.170326, -0.224345], [-0.267437, 0.223281, -0.224654], [-0.228219, 0.319435, -0.264758]], points_radius=[0.393, 1.049, 1.053, 1.083, 1.167, 1.199, 1.214, 0.437], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.00884198, fill_caps='none')

# part_4: lamp shade
create_arc_by_3Dpoints(name='part_section_4', control_points=[[0.0212713, 0.0881809, 0.0], [-0.00668101, 0.00822684, 0.0], [-0.00666309, -0.0764653, 0.0]])
create_curve(name='lamp shade_4', profile_name='part_section_4', control_points=[[-0.293118, 0.21263, -0.126549], [-0.274604, 0.263793, -0.0961004], [-0.268333, 0.26867, -0.0593409], [-0.245638, 0.239505, 0.00956941], [-0.2323, 0.156391, 0.0391323], [-0.254198, 0.0486905, 0.0325627], [-0.272812, -0.000780038, 0.0126551], [-0.330146, -0.0396, -0.110364]], points_radius=[1.008, 1.036, 0.981, 1.073, 1.182, 1.142, 1.069, 0.2], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_5: lamp shade
create_arc_by_3Dpoints(name='part_section_5', control_points=[[-0.0408306, 0.0322106, 0.0], [-0.00292443, -0.00601311, 0.0], [0.050874, -0.0080188, 0.0]])
create_curve(name='lamp shade_5', profile_name='part_section_5', control_points=[[-0.22792, 0.252943, -0.310048], [-0.146399, 0.295545, -0.359618], [-0.10718, 0.272452, -0.375146], [-0.12012, 0.248464, -0.381915], [-0.207316, 0.173113, -0.349764], [-0.208013, 0.0986587, -0.354442], [-0.125296, -0.0451044, -0.44333], [-0.262659, -0.00177542, -0.323087]], points_radius=[0.699, 1.146, 1.262, 1.316, 1.251, 1.498, 0.557, 1.498], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_6: tube
create_arc_by_3Dpoints(name='part_section_6', control_points=[[0.104217, -0.0253723, 0.0], [0.00385213, 0.015727, 0.0], [-0.10123, -0.0110388, 0.0]])
create_curve(name='tube_6', profile_name='part_section_6', control_points=[[0.064523, -0.034623, 0.184956], [-0.129477, 0.012359, 0.138073], [-0.132264, 0.0856192, 0.12145], [-0.0538081, 0.170326, 0.147828], [-0.0526634, 0.269168, 0.133793], [-0.177454, 0.257721, 0.0811374], [-0.2324, 0.292559, 0.035947]], points_radius=[0.641, 1.319, 1.365, 1.115, 0.949, 0.756, 0.424], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.00945813, fill_caps='none')

# part_7: lamp shade
create_arc_by_3Dpoints(name='part_section_7', control_points=[[-0.0961639, -0.0369984, 0.0], [0.00464246, -0.0121536, 0.0], [0.0915055, 0.0447325, 0.0]])
create_curve(name='lamp shade_7', profile_name='part_section_7', control_points=[[0.141765, -0.0568101, -0.417251], [0.120762, 0.227063, -0.392267], [0.0460388, 0.254536, -0.408989], [-0.0425901, 0.197799, -0.415459], [-0.0667978, 0.123543, -0.412075], [-0.0194674, -0.00834495, -0.441339], [0.0633584, 0.00359965, -0.450695], [0.225875, 0.0601374, -0.370766]], points_radius=[0.934, 0.989, 1.045, 1.251, 1.33, 1.004, 0.719, 1.204], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.00919236, fill_caps='none')

# part_8: tube
create_arc_by_3Dpoints(name='part_section_8', control_points=[[0.118351, -0.0577023, 0.0], [0.00153588, 0.0046992, 0.0], [-0.126812, 0.0372771, 0.0]])
create_curve(name='tube_8', profile_name='part_section_8', control_points=[[0.0762387, -0.0461894, 0.177291], [0.171626, 0.0124586, 0.118962], [0.209749, 0.0663087, 0.0824314], [0.255139, 0.0778552, 0.02669], [0.286095, 0.0873113, -0.0385474], [0.297841, 0.0820358, -0.138119], [0.281915, 0.161865, -0.237783]], points_radius=[0.237, 0.821, 1.097, 1.259, 1.278, 1.074, 0.489], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_9: lamp shade
create_arc_by_3Dpoints(name='part_section_9', control_points=[[-0.0570354, -0.0663721, 0.0], [0.0135173, -0.00542284, 0.0], [0.0583792, 0.0762961, 0.0]])
create_curve(name='lamp shade_9', profile_name='part_section_9', control_points=[[0.296149, -0.0654301, -0.233722], [0.25494, 0.00419688, -0.294022], [0.209152, 0.299228, -0.300791]], points_radius=[1.158, 1.079, 0.873], handle_type=[1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_10: lamp shade
create_arc_by_3Dpoints(name='part_section_10', control_points=[[0.057344, -0.0289955, 0.0], [0.004095, 0.00708812, 0.0], [-0.0600415, 0.0119745, 0.0]])
create_curve(name='lamp shade_10', profile_name='part_section_10', control_points=[[0.0579535, 0.0417228, 0.167537], [0.0603524, 0.100351, 0.154895], [0.0964748, 0.119064, 0.143349], [0.0889298, 0.191528, 0.138969], [0.133105, 0.220593, 0.113089], [0.0648515, 0.278027, 0.130409], [0.0939963, 0.291962, 0.119858], [0.183073, 0.273448, 0.0832277]], points_radius=[0.719, 1.334, 1.615, 1.294, 0.974, 0.985, 0.735, 0.87], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0061873, fill_caps='none')

# part_11: block
create_primitive(name='block_11', primitive_type='cylinder', location=[-0.0158442, 0.233931, -0.136792], scale=[0.0774308, 0.0797799, 0.115863], rotation=[0.70173, 0.60976, -0.34698, 0.123985])
create_primitive(name='part_add1_11', primitive_type='cube', location=[-0.0763734, 0.22985, -0.118208], scale=[0.106605, 0.00650084, 0.112279], rotation=[0.27646, 0.716269, -0.546373, 0.334671])
boolean_operation(name1='block_11', name2='part_add1_11', operation='UNION')
create_primitive(name='part_cut2_11', primitive_type='cone', location=[-0.00289026, 0.2406, -0.138313], scale=[0.151199, 0.144729, 0.165532], rotation=[0.605602, 0.584079, 0.389464, -0.374722])
boolean_operation(name1='block_11', name2='part_cut2_11', operation='INTERSECT')

# part_12: lamp shade
create_curve(name='part_section_12', control_points=[[-0.0221771, 0.0344701, 0.0], [-0.0399148, 0.0168021, 0.0], [0.0240086, -0.027154, 0.0], [0.00569956, 0.0168817, 0.0]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=True, center='POINT')
create_curve(name='lamp shade_12', profile_name='part_section_12', control_points=[[0.218509, 0.206956, 0.0602344], [0.202583, 0.274344, 0.045005], [0.243095, 0.245378, 0.00777772], [0.274151, 0.267177, -0.0680505], [0.277236, 0.252147, -0.161826], [0.23125, 0.236221, -0.204926], [0.1558, 0.209345, -0.136355], [0.10822, 0.174208, -0.13706]], points_radius=[0.734, 0.717, 0.874, 0.856, 1.39, 2.142, 0.494, 0.6], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='both')
