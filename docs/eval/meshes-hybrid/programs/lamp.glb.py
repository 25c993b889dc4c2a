import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: object
# part_1: lamp base
create_primitive(name='lamp base_1', primitive_type='cylinder', location=[0.000121769, -0.606968, -0.138643], scale=[0.208632, 0.20903, 0.029961], rotation=[0.567098, 0.568398, 0.421999, -0.420999])

# part_2: tube
create_circle(name='part_section_2', radius=0.024367, center='MEDIAN')
create_curve(name='tube_2', profile_name='part_section_2', control_points=[[0.0371301, -0.622197, -0.0476452], [-0.00906661, -0.59791, -0.0959312], [-0.00667271, -0.521763, -0.135863], [0.000729948, -0.450693, -0.140666], [-7.83031e-05, 0.0128567, -0.136829], [0.0176903, 0.103636, -0.115371], [-0.00839373, 0.142655, -0.118327], [-0.0592528, 0.190532, -0.170893]], points_radius=[1.857, 1.837, 1.024, 0.936, 0.923, 1.516, 1.501, 2.262], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_3: lamp shade
create_arc_by_3Dpoints(name='part_section_3', control_points=[[-0.0601112, 0.0895148, 0.0], [-0.00953477, -0.00452202, 0.0], [0.0681041, -0.077819, 0.0]])
create_curve(name='lamp shade_3', profile_name='part_section_3', control_points=[[-0.266442, -0.0450347, -0.311242], [-0.221351, 0.172516, -0.320699], [-0.243548, 0.237315, -0.276802], [-0.272912, 0.258019, -0.20826], [-0.284458, 0.204468, -0.166285], [-0.304764, 0.0100696, -0.117461], [-0.312926, -0.0724277, -0.246642]], points_radius=[0.859, 0.962, 1.016, 0.894, 0.959, 1.042, 1.075], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_4: lamp shade
create_arc_by_3Dpoints(name='part_section_4', control_points=[[0.0728421, -0.0576028, 0.0], [0.00954273, 0.00492217, 0.0], [-0.0721752, 0.0401139, 0.0]])
create_curve(name='lamp shade_4', profile_name='part_section_4', control_points=[[-0.279879, 0.308187, -0.136611], [-0.243249, 0.252147, 0.00120819], [-0.255492, 0.0855196, 0.0186274], [-0.251013, 0.0338593, 0.0393313], [-0.300484, -0.0590895, -0.0207898]], points_radius=[0.442, 1.23, 1.002, 1.021, 0.79], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_5: lamp shade
create_arc_by_3Dpoints(name='part_section_5', control_points=[[-0.0934963, 0.0422142, 0.0], [-0.00873249, -0.0105112, 0.0], [0.0891664, 0.00899328, 0.0]])
create_curve(name='lamp shade_5', profile_name='part_section_5', control_points=[[-0.219061, 0.238709, -0.336127], [-0.0342986, 0.246075, -0.411975], [0.0110411, 0.223181, -0.419341], [0.0108819, 0.149224, -0.428399], [-0.163021, 0.0897002, -0.400628], [-0.181137, 0.0367459, -0.393162], [-0.155656, 0.00280334, -0.41088], [-0.0123086, -0.0126251, -0.460749]], points_radius=[0.845, 1.098, 0.993, 0.978, 0.773, 0.931, 0.983, 1.068], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_6: tube
create_arc_by_3Dpoints(name='part_section_6', control_points=[[0.104017, -0.0423336, 0.0], [-0.00237299, 0.0196489, 0.0], [-0.125319, 0.0268753, 0.0]])
create_curve(name='tube_6', profile_name='part_section_6', control_points=[[-0.0959227, 0.306893, 0.0944755], [-0.073875, 0.225172, 0.119061], [-0.142915, 0.121254, 0.114184], [-0.102512, -0.0164075, 0.150516], [-0.213487, -0.0579946, 0.109307]], points_radius=[1.192, 1.165, 1.048, 0.737, 0.629], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_7: lamp shade
create_arc_by_3Dpoints(name='part_section_7', control_points=[[-0.101728, -0.00350275, 0.0], [-0.00165333, -0.0092481, 0.0], [0.0934167, 0.022635, 0.0]])
create_curve(name='lamp shade_7', profile_name='part_section_7', control_points=[[0.224581, 0.281909, -0.306365], [0.137883, 0.254834, -0.37216], [0.148533, 0.13937, -0.390973], [0.10185, -0.00356711, -0.424119], [-0.0236679, -0.022778, -0.460749]], points_radius=[0.73, 0.982, 1.026, 1.16, 0.865], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_8: lamp shade
create_arc_by_3Dpoints(name='part_section_8', control_points=[[0.102823, -0.0449813, 0.0], [0.00239987, 0.0118749, 0.0], [-0.112379, 0.000165731, 0.0]])
create_curve(name='lamp shade_8', profile_name='part_section_8', control_points=[[0.254044, 0.0466997, 0.042417], [0.0974702, 0.0193267, 0.164351], [0.0333277, 0.0179332, 0.171817], [0.0293661, 0.0789501, 0.16684], [0.130816, 0.192026, 0.105126], [0.162469, 0.30739, 0.0774545]], points_radius=[1.404, 0.741, 0.714, 0.715, 1.197, 1.126], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_9: tube
create_arc_by_3Dpoints(name='part_section_9', control_points=[[0.0864788, -0.0728919, 0.0], [0.00645207, 0.0147317, 0.0], [-0.0971792, 0.0725534, 0.0]])
create_curve(name='tube_9', profile_name='part_section_9', control_points=[[0.257229, 0.236021, -0.122239], [0.262505, 0.247568, -0.197789], [0.257428, 0.195111, -0.243258], [0.241303, 0.0989573, -0.273816], [0.257329, 0.0185304, -0.275608], [0.283607, -0.00884264, -0.23838], [0.303017, 0.035651, -0.166235], [0.315658, 0.017535, -0.0798359]], points_radius=[1.018, 1.008, 0.911, 1.138, 1.02, 0.948, 0.862, 1.081], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_10: lamp shade
create_arc_by_3Dpoints(name='part_section_10', control_points=[[0.0389891, 0.0764952, 0.0], [-0.00675268, 0.00287865, 0.0], [-0.0265668, -0.081492, 0.0]])
create_curve(name='lamp shade_10', profile_name='part_section_10', control_points=[[0.239312, 0.292858, -0.0219842], [0.247076, 0.240401, -0.0159124], [0.288385, 0.152111, -0.0679311], [0.274051, -0.0160094, -0.0047641], [0.284602, -0.0656392, -0.020093]], points_radius=[1.073, 1.047, 0.819, 1.144, 1.248], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_11: tube
create_arc_by_3Dpoints(name='part_section_11', control_points=[[-0.00546963, -0.0328178, 0.0], [0.000304488, -0.00171504, 0.0], [-0.00279304, 0.0297719, 0.0]])
create_curve(name='tube_11', profile_name='part_section_11', control_points=[[0.31516, -0.0634394, -0.136686], [0.312971, -0.0449153, -0.119631], [0.310183, -0.0165071, -0.130926], [0.306799, 0.0280861, -0.0906855]], points_radius=[1.0, 0.981, 1.01, 0.977], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_12: shell
create_curve(name='part_loop1_12', control_points=[[0.0336861, 0.0989573, -0.121363], [0.0348805, 0.0944781, -0.113918], [0.0280622, 0.089103, -0.114923], [0.0210547, 0.0835289, -0.115938], [0.0167546, 0.0858182, -0.124071], [0.0184169, 0.0918901, -0.130234], [0.0248471, 0.0958716, -0.127826], [0.0317749, 0.103636, -0.129866]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop2_12', control_points=[[-0.00649653, 0.15649, -0.116914], [-0.0102531, 0.153803, -0.108284], [-0.013732, 0.14574, -0.105586], [-0.0149623, 0.138275, -0.10902], [-0.0147711, 0.131705, -0.115749], [-0.0109688, 0.134194, -0.124658], [-0.00669959, 0.142256, -0.129761], [-0.00515913, 0.151613, -0.125474]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop3_12', control_points=[[-0.0236778, 0.189438, -0.143391], [-0.0378919, 0.194215, -0.137707], [-0.0464323, 0.184859, -0.146815], [-0.0416047, 0.179086, -0.153026], [-0.0414653, 0.176597, -0.155505], [-0.038091, 0.164653, -0.167917], [-0.0227123, 0.168734, -0.164583], [-0.0178449, 0.179683, -0.153753]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
rebase_object('part_loop1_12', location=[-0.00505422, -0.139735, -0.136851], rotation=[1.0, 0.0, 0.0, 0.0], scale=0.995383)
rebase_object('part_loop2_12', location=[-0.00505422, -0.139735, -0.136851], rotation=[1.0, 0.0, 0.0, 0.0], scale=0.995383)
rebase_object('part_loop3_12', location=[-0.00505422, -0.139735, -0.136851], rotation=[1.0, 0.0, 0.0, 0.0], scale=0.995383)
transform_object(['part_loop1_12', 'part_loop2_12', 'part_loop3_12'], location=[0.00507767, 0.140384, 0.137486], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.00464)
bridge_edge_loops(name='shell_12', profile_name=['part_loop1_12', 'part_loop2_12', 'part_loop3_12'], number_cuts=8, smoothness=0.5, interpolation='PATH', fill_caps='both')
transform_object('shell_12', location=[-0.00505422, -0.139735, -0.136851], rotation=[1.0, 0.0, 0.0, 0.0], scale=0.995383)

# part_13: block
create_primitive(name='block_13', primitive_type='uv_sphere', location=[0.00043631, 0.269367, -0.136381], scale=[0.0962236, 0.0828756, 0.082557], rotation=[0.229679, -0.647666, -0.679794, 0.256235])
create_primitive(name='part_add1_13', primitive_type='cylinder', location=[0.0355275, 0.194414, -0.0740825], scale=[0.00602804, 0.141245, 0.032758], rotation=[0.507115, 0.678923, -0.500544, 0.177072])
boolean_operation(name1='block_13', name2='part_add1_13', operation='UNION')

# part_14: plate
create_primitive(name='plate_14', primitive_type='cube', location=[0.0476513, 0.257124, 0.142951], scale=[0.00496298, 0.038362, 0.0372273], rotation=[0.655605, -0.0607, 0.748988, -0.074265])
