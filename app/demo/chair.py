from bpy_lib import *

delete_all()

# object name: dining chair
# part_1: seat
create_primitive(name='seat_1', primitive_type='cube', location=[0.0, -0.05, 0.0], scale=[0.25, 0.025, 0.24])

# part_2: leg
create_circle(name='circle_2', radius=0.018, center='MEDIAN')
create_curve(name='leg_2', profile_name='circle_2', control_points=[[-0.22, -0.5, 0.21], [-0.215, -0.075, 0.205]], handle_type=[1, 1, 1, 1], thickness=0.0, fill_caps='both')

# part_3: leg
create_circle(name='circle_3', radius=0.018, center='MEDIAN')
create_curve(name='leg_3', profile_name='circle_3', control_points=[[0.22, -0.5, 0.21], [0.215, -0.075, 0.205]], handle_type=[1, 1, 1, 1], thickness=0.0, fill_caps='both')

# part_4: back leg
create_circle(name='circle_4', radius=0.018, center='MEDIAN')
create_curve(name='back leg_4', profile_name='circle_4', control_points=[[-0.22, -0.5, -0.23], [-0.215, -0.075, -0.21]], handle_type=[1, 1, 1, 1], thickness=0.0, fill_caps='both')

# part_5: back leg
create_circle(name='circle_5', radius=0.018, center='MEDIAN')
create_curve(name='back leg_5', profile_name='circle_5', control_points=[[0.22, -0.5, -0.23], [0.215, -0.075, -0.21]], handle_type=[1, 1, 1, 1], thickness=0.0, fill_caps='both')

# part_6: back post
create_circle(name='circle_6', radius=0.016, center='MEDIAN')
create_curve(name='back post_6', profile_name='circle_6', control_points=[[-0.215, -0.03, -0.215], [-0.215, 0.2, -0.24], [-0.21, 0.41, -0.28]], handle_type=[0, 0, 0, 0, 0, 0], thickness=0.0, fill_caps='both')

# part_7: back post
create_circle(name='circle_7', radius=0.016, center='MEDIAN')
create_curve(name='back post_7', profile_name='circle_7', control_points=[[0.215, -0.03, -0.215], [0.215, 0.2, -0.24], [0.21, 0.41, -0.28]], handle_type=[0, 0, 0, 0, 0, 0], thickness=0.0, fill_caps='both')

# part_8: backrest
create_primitive(name='backrest_8', primitive_type='cube', location=[0.0, 0.3, -0.262], scale=[0.2, 0.08, 0.012], rotation=[0.9976, -0.0698, 0.0, 0.0])

# part_9: cushion
create_circle(name='loop_9a', radius=1.0, location=[0.0, -0.025, 0.0], rotation=[0.7071, 0.7071, 0.0, 0.0], scale=[0.235, 0.225, 1.0])
create_circle(name='loop_9b', radius=1.0, location=[0.0, 0.0, 0.0], rotation=[0.7071, 0.7071, 0.0, 0.0], scale=[0.23, 0.22, 1.0])
create_circle(name='loop_9c', radius=1.0, location=[0.0, 0.02, 0.0], rotation=[0.7071, 0.7071, 0.0, 0.0], scale=[0.18, 0.17, 1.0])
bridge_edge_loops(name='cushion_9', profile_name=['loop_9a', 'loop_9b', 'loop_9c'], number_cuts=4, smoothness=1.0, fill_caps='both')

# part_10: side stretcher
create_primitive(name='side stretcher_10', primitive_type='cylinder', location=[-0.218, -0.34, -0.01], scale=[0.011, 0.011, 0.21])

# part_11: side stretcher
create_primitive(name='side stretcher_11', primitive_type='cylinder', location=[0.218, -0.34, -0.01], scale=[0.011, 0.011, 0.21])

# part_12: front stretcher
create_primitive(name='front stretcher_12', primitive_type='cylinder', location=[0.0, -0.3, 0.208], scale=[0.011, 0.011, 0.21], rotation=[0.7071, 0.0, 0.7071, 0.0])

# part_13: finial
create_curve(name='curve_13', control_points=[[0.022, 0.0, 0.0], [0.03, 0.018, 0.0], [0.018, 0.04, 0.0], [0.0, 0.05, 0.0]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0])
bezier_rotation(name='finial_13', profile_name='curve_13', location=[-0.21, 0.405, -0.28], rotation=[0.7071, -0.7071, 0.0, 0.0], thickness=0.0)

# part_14: finial
create_curve(name='curve_14', control_points=[[0.022, 0.0, 0.0], [0.03, 0.018, 0.0], [0.018, 0.04, 0.0], [0.0, 0.05, 0.0]], handle_type=[0, 0, 0, 0, 0, 0, 0, 0])
bezier_rotation(name='finial_14', profile_name='curve_14', location=[0.21, 0.405, -0.28], rotation=[0.7071, -0.7071, 0.0, 0.0], thickness=0.0)
