import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: object
# part_1: tube
create_circle(name='part_section_1', radius=0.242224, center='MEDIAN')
create_curve(name='tube_1', profile_name='part_section_1', control_points=[[0.667896, -0.595489, -0.911445], [0.523435, -0.499644, -0.62575], [0.108868, -0.448883, -0.37897], [-0.158246, -0.370559, -0.0549671], [-0.339155, -0.261331, 0.395349], [-0.398952, -0.142744, 0.911878]], points_radius=[1.13, 1.13, 1.078, 0.996, 0.927, 0.874], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='both')
