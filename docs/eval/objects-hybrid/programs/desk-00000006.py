import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: desk
# part_1: drawer cabinet
create_arc_by_3Dpoints(name='part_section_1', control_points=[[-0.004766, 0.1075, 0.0], [-0.01938, -0.005317, 0.0], [0.0667, -0.07973, 0.0]])
create_curve(name='drawer cabinet_1', profile_name='part_section_1', control_points=[[-0.1879, -0.23265, 0.189345], [-0.2198, -0.22755, 0.121045], [-0.2702, -0.27695, 0.088585], [-0.3243, -0.27915, 0.035535], [-0.3675, -0.27815, -0.049765], [-0.3855, -0.27735, -0.167055], [-0.42, -0.24775, -0.199855], [-0.4446, -0.15055, -0.251555]], points_radius=[0.94, 0.922, 0.99, 0.767, 0.849, 1.209, 1.118, 1.135], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_2: drawer cabinet
create_arc_by_3Dpoints(name='part_section_2', control_points=[[-0.1136, -0.1814, 0.0], [-0.001705, -0.004037, 0.0], [0.09049, 0.1843, 0.0]])
create_curve(name='drawer cabinet_2', profile_name='part_section_2', control_points=[[-0.4768, 0.04291, -0.247255], [-0.483, 0.0309, -0.223955], [-0.5031, 0.02537, -0.142555], [-0.5008, -0.02704, 0.083835], [-0.4998, -0.23255, -0.065885], [-0.4955, -0.27835, -0.060475]], points_radius=[1.042, 1.069, 1.15, 0.923, 0.849, 0.77], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_3: drawer cabinet
create_arc_by_3Dpoints(name='part_section_3', control_points=[[0.04751, 0.02141, 0.0], [-0.0234, -0.01664, 0.0], [0.03057, -0.07633, 0.0]])
create_curve(name='drawer cabinet_3', profile_name='part_section_3', control_points=[[-0.418, -0.28245, 0.022395], [-0.4822, -0.25285, 0.082535], [-0.4591, -0.25065, 0.146345], [-0.3937, -0.28555, 0.151145], [-0.3894, -0.27075, 0.208245], [-0.4471, -0.23495, 0.222245], [-0.4326, -0.19575, 0.221445], [-0.4847, -0.11185, 0.218845]], points_radius=[0.902, 1.051, 1.005, 0.946, 0.946, 1.215, 1.196, 0.644], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_4: drawer cabinet
create_primitive(name='drawer cabinet_4', primitive_type='cube', location=[-0.1891, -0.11295, -0.034355], scale=[0.1784, 0.2198, 0.0011], rotation=[0.690353, 0.153012, 0.690353, 0.153012])

# part_5: drawer cabinet
create_arc_by_3Dpoints(name='part_section_5', control_points=[[0.1635, -0.02356, 0.0], [0.005971, 0.03422, 0.0], [-0.1588, 0.002679, 0.0]])
create_curve(name='drawer cabinet_5', profile_name='part_section_5', control_points=[[-0.227, -0.27825, 0.197545], [-0.3399, -0.03577, 0.207845], [-0.342, 0.07889, 0.164845], [-0.3526, 0.22035, 0.209445], [-0.3602, 0.28545, 0.166645]], points_radius=[0.687, 1.058, 1.202, 1.079, 0.963], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_6: drawer cabinet
create_curve(name='part_loop1_6', control_points=[[0.188, -0.29865, -0.100355], [0.188, -0.26915, 0.055745], [0.188, -0.15705, 0.143145], [0.188, 0.00298001, 0.191645], [0.188, 0.12705, 0.060095], [0.188, 0.07522, -0.100055], [0.188, -0.03435, -0.182455], [0.188, -0.20315, -0.263855]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
create_curve(name='part_loop2_6', control_points=[[0.5, -0.30155, 0.142745], [0.5, -0.23165, 0.225045], [0.5, -0.16415, 0.136445], [0.5, -0.10105, 0.086415], [0.5, -0.14375, 0.017485], [0.5, -0.19635, -0.081925], [0.5, -0.30825, -0.045015], [0.5, -0.27755, 0.066125]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True)
rebase_object('part_loop1_6', location=[0.0, -0.000549987, 0.000245005], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
rebase_object('part_loop2_6', location=[0.0, -0.000549987, 0.000245005], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
transform_object(['part_loop1_6', 'part_loop2_6'], location=[0.0, 0.000549987, -0.000245005], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)
bridge_edge_loops(name='drawer cabinet_6', profile_name=['part_loop1_6', 'part_loop2_6'], number_cuts=8, smoothness=0.5, interpolation='PATH', fill_caps='both')
transform_object('drawer cabinet_6', location=[0.0, -0.000549987, 0.000245005], rotation=[1.0, 0.0, 0.0, 0.0], scale=1.0)

# part_7: tube
create_arc_by_3Dpoints(name='part_section_7', control_points=[[-0.01054, -0.05387, 0.0], [-0.001194, -0.006897, 0.0], [-0.008064, 0.0405, 0.0]])
create_curve(name='tube_7', profile_name='part_section_7', control_points=[[0.2833, -0.28825, 0.142845], [0.2597, -0.27605, 0.147745], [0.2025, -0.27435, 0.135745], [0.188, -0.25535, 0.139745], [0.188, 0.08834, 0.171045]], points_radius=[1.34, 1.561, 1.014, 1.105, 1.0], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_8: drawer cabinet
create_primitive(name='drawer cabinet_8', primitive_type='cube', location=[0.3433, -0.01485, 0.226845], scale=[0.2537, 0.1499, 0.0093], rotation=[0.707107, 0.000100001, 0.000100001, -0.707107])

# part_9: drawer cabinet
create_arc_by_3Dpoints(name='part_section_9', control_points=[[0.0326, 0.1226, 0.0], [-0.02776, -0.0126, 0.0], [0.05399, -0.136, 0.0]])
create_curve(name='drawer cabinet_9', profile_name='part_section_9', control_points=[[0.492, 0.24165, 0.100745], [0.5033, -0.11035, -0.105755], [0.5006, -0.12655, -0.162255], [0.336, -0.30395, -0.184255]], points_radius=[1.063, 0.909, 1.047, 1.05], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_10: tube
create_circle(name='part_section_10', radius=0.03229, center='MEDIAN')
create_curve(name='tube_10', profile_name='part_section_10', control_points=[[0.4744, -0.14715, -0.247655], [0.4389, -0.28115, -0.244355], [0.4765, -0.25845, -0.192755], [0.474, -0.27155, -0.080935]], points_radius=[1.01, 0.845, 1.058, 0.977], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_11: panel
create_curve(name='panel_11', control_points=[[0.5, -0.22105, 0.184245], [0.5, -0.14965, 0.122445], [0.5, -0.00433799, 0.085065], [0.5, 0.02108, 0.115245], [0.5, -0.04475, 0.180145], [0.5, -0.07871, 0.190945]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=True)
fill_grid(name='panel_11')

# part_12: plate
create_primitive(name='plate_12', primitive_type='cube', location=[0.0012, 0.08045, -0.228955], scale=[0.4957, 0.1963, 0.0103], rotation=[1.0, -0.0002, 0.0007, 0.0])

# part_13: tube
create_arc_by_3Dpoints(name='part_section_13', control_points=[[-0.07976, 0.06008, 0.0], [0.009998, -0.02991, 0.0], [0.1066, 0.05273, 0.0]])
create_curve(name='tube_13', profile_name='part_section_13', control_points=[[0.1554, 0.17345, 0.193345], [0.1483, 0.15995, 0.023655], [0.1294, 0.18355, -0.009743], [-0.1005, 0.18675, 0.087225], [-0.189, 0.15205, 0.086525], [-0.1164, 0.17175, -0.078755], [-0.1455, 0.15715, -0.232555], [-0.2968, 0.19885, -0.247155]], points_radius=[0.839, 1.079, 1.136, 1.094, 0.919, 1.185, 0.834, 0.366], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_14: panel
create_curve(name='panel_14', control_points=[[-0.5, 0.21685, 0.203345], [-0.5, 0.19795, 0.203145], [-0.5, 0.14795, 0.136245], [-0.5, 0.09939, 0.037325], [-0.5, 0.11315, 0.018025], [-0.5, 0.15125, 0.010205], [-0.5, 0.21065, 0.027245], [-0.5, 0.22245, 0.046055]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=True)
fill_grid(name='panel_14')

# part_15: desk top
create_primitive(name='desk top_15', primitive_type='cube', location=[0.0, 0.26395, -0.009055], scale=[0.5, 0.24, 0.0131], rotation=[0.707107, 0.707107, 0.0, 0.0])

# part_16: tube
create_curve(name='part_section_16', control_points=[[-0.01354, -0.003628, 0.0], [-0.01235, -0.01235, 0.0], [-0.005175, -0.01931, 0.0], [0.004597, -0.01716, 0.0], [0.01089, -0.01089, 0.0], [0.01688, -0.004523, 0.0], [0.0182, 0.004876, 0.0], [0.01429, 0.01429, 0.0], [0.005087, 0.01898, 0.0], [-0.006171, 0.02303, 0.0], [-0.01235, 0.01235, 0.0], [-0.01554, 0.004165, 0.0]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], closed=True, center='MEDIAN')
create_curve(name='tube_16', profile_name='part_section_16', control_points=[[0.5014, 0.14795, -0.102155], [0.5014, 0.18045, -0.129155], [0.501, 0.19365, -0.183755], [0.4895, 0.19505, -0.212555], [0.4674, 0.20065, -0.226855], [0.3977, 0.20785, -0.231255], [0.3515, 0.21785, -0.238255]], points_radius=[1.0, 1.442, 1.295, 1.522, 1.284, 0.868, 1.0], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='both')
