import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: bed
# part_1: headboard
create_fork(name='headboard_1', x_tip=0.727, thickness=0.04528, n_cuts=2, x_anchors=[0.0, 0.305, 0.61, 0.727, 0.883, 1.0], y_anchors=[0.03142, 0.0221, 0.04042, 0.1154, 0.04237, 0.1272], z_anchors=[-0.03017, 0.03693, 0.0, 0.001978, 0.00118, -0.02855], location=[-0.301441, -0.00425225, -0.477482], rotation=[0.02659, 0.730509, 0.682382, -0.001971], scale=[0.48809, 0.48809, 0.48809])

# part_2: bed frame
create_curve(name='bed frame_2', control_points=[[-0.330264, -0.0123537, -0.4998], [0.339972, -0.012684, -0.474679], [0.340072, -0.0180983, 0.48789], [0.336069, -0.0181684, 0.5007], [-0.317053, -0.0179782, 0.5009], [-0.328463, -0.0179682, 0.5006], [-0.339972, -0.0179482, 0.496397], [-0.340772, -0.0124538, -0.481685]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=True)
fill_grid(name='bed frame_2', thickness=0.114191)

# part_3: tube
create_curve(name='part_section_3', control_points=[[-0.0357686, -0.0088811, 0.0], [-0.0142714, -0.0263711, 0.0], [0.0285428, 0.0115993, 0.0], [0.0284628, -0.00854583, 0.0], [0.00188951, 0.0255304, 0.0]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=True, center='POINT')
create_curve(name='tube_3', profile_name='part_section_3', control_points=[[0.285628, -0.000406474, -0.416633], [0.318254, -0.0168073, -0.473579], [0.323859, -0.0383845, -0.489091], [0.317053, -0.0733525, -0.485788], [0.324159, -0.102786, -0.469675], [0.319856, -0.129407, -0.460268], [0.322057, -0.17024, -0.472478], [0.324059, -0.248603, -0.467374]], points_radius=[1.0, 0.905, 0.845, 0.843, 0.942, 1.053, 1.088, 0.957], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_4: mattress
create_arc_by_3Dpoints(name='part_section_4', control_points=[[-0.0310148, 0.0577161, 0.0], [-0.00366693, -0.0560548, 0.0], [0.0366293, 0.053803, 0.0]])
create_curve(name='mattress_4', profile_name='part_section_4', control_points=[[-0.330264, 0.0330626, 0.228182], [-0.223479, 0.0291695, 0.163531], [-0.290032, 0.0281487, 0.031215], [-0.290032, 0.0293696, -0.0542534], [-0.236889, 0.0286791, -0.173639], [-0.292434, 0.0361851, -0.233587], [-0.328563, 0.0766875, -0.314852]], points_radius=[1.101, 1.072, 0.959, 1.001, 1.117, 0.955, 0.504], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_5: mattress
create_primitive(name='mattress_5', primitive_type='cylinder', location=[-0.00090072, 0.0310209, 0.277021], scale=[0.330965, 0.221877, 0.0566453], rotation=[0.692815, 0.721115, 0.0, 0.0])

# part_6: tube
create_curve(name='part_section_6', control_points=[[0.0379804, -0.022568, 0.0], [-0.0220576, 0.0285628, 0.0], [-0.0512209, 0.0376501, 0.0], [0.0108587, -0.0274419, 0.0]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=True, center='POINT')
create_curve(name='tube_6', profile_name='part_section_6', control_points=[[0.333467, 0.0162792, 0.369696], [0.311249, 0.0439313, 0.433547], [0.282126, 0.06731, 0.465172], [0.257005, 0.00329278, 0.477081], [0.240292, 0.00589987, 0.486089], [0.223679, 0.0415293, 0.487089], [0.198158, 0.0470938, 0.486989], [0.136909, -0.016457, 0.486789]], points_radius=[1.223, 1.148, 0.964, 1.023, 0.988, 0.746, 0.774, 1.0], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_7: headboard
create_curve(name='part_section_7', control_points=[[-0.0513811, -0.0509207, 0.0], [-0.146917, 0.0734487, 0.0], [0.173038, -0.0643014, 0.0]], handle_type=[1, 1, 1, 1, 1, 1], closed=True, center='POINT')
create_curve(name='headboard_7', profile_name='part_section_7', control_points=[[0.352282, 0.173235, -0.495196], [0.224379, 0.0929805, -0.432246], [-0.131105, 0.0873159, -0.456765], [-0.355184, 0.0245358, -0.394515]], points_radius=[0.399, 1.138, 0.978, 0.656], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_8: tube
create_curve(name='part_section_8', control_points=[[-0.0197058, 0.00771216, 0.0], [-0.0334167, -0.0167534, 0.0], [0.0235788, 0.00549139, 0.0], [0.023769, 0.00517514, 0.0]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=True, center='POINT')
create_curve(name='tube_8', profile_name='part_section_8', control_points=[[-0.20076, 0.0544096, 0.496497], [-0.257306, 0.0123861, 0.478883], [-0.280524, 0.0140774, 0.474179], [-0.29964, 0.0564313, 0.453863], [-0.31295, 0.0642175, 0.426041], [-0.319656, 0.0513672, 0.414031], [-0.329964, -0.00015208, 0.409427], [-0.335868, -0.00971061, 0.369095]], points_radius=[1.0, 1.11, 1.147, 0.966, 0.883, 0.872, 1.042, 1.08], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_9: mattress
create_rectangle(name='part_section_9', width=0.192354, length=0.122398, rotation_rad=0.3889)
create_curve(name='mattress_9', profile_name='part_section_9', control_points=[[0.298539, 0.0053114, -0.427041], [0.234888, 0.0304705, -0.303843], [0.252602, 0.0278384, 0.183847], [0.322858, 0.0226843, 0.278723]], points_radius=[0.745, 1.028, 0.896, 0.699], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_10: mattress
create_curve(name='mattress_10', control_points=[[-0.220776, 0.107782, 0.0822357], [-0.277122, 0.139207, -0.423939], [0.278322, 0.14191, -0.422438], [0.123599, 0.110585, 0.0648518]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=True)
fill_grid(name='mattress_10', thickness=0.0606285)

# part_11: tube
create_rectangle(name='part_section_11', width=1.20396e-16, length=0.122298, rotation_rad=0.0)
create_curve(name='tube_11', profile_name='part_section_11', control_points=[[0.121597, 0.0829024, 0.0109287], [0.105484, 0.0829024, -0.028713], [0.0930744, 0.0829024, -0.0339371], [0.00218675, 0.0829024, -0.0253703], [-0.0309848, 0.0829024, -0.0347478], [-0.0630904, 0.0829024, -0.0206265], [-0.153523, 0.0829024, -0.0169335], [-0.206065, 0.0829024, 0.020046]], points_radius=[0.354, 0.704, 0.782, 0.845, 0.95, 1.094, 1.077, 0.972], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='both')
