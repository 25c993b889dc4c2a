import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: object
# part_1: lamp base
create_primitive(name='lamp base_1', primitive_type='cylinder', location=[0.000121769, -0.606968, -0.138643], scale=[0.208632, 0.20903, 0.029961], rotation=[0.567098, 0.568398, 0.421999, -0.420999])

# part_2: tube
create_curve(name='part_section_2', control_points=[[-0.021998, 0.0115365, 0.0], [0.000437869, -0.0236602, 0.0], [0.0350574, 0.0244466, 0.0], [-0.0233218, 0.0141942, 0.0]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=True, center='POINT')
create_curve(name='tube_2', profile_name='part_section_2', control_points=[[-0.0176956, -0.619808, -0.0380099], [-0.000819863, -0.597611, -0.0820755], [-0.00383886, -0.561678, -0.123205], [-0.000432659, -0.512108, -0.145901], [-0.00187198, 0.0505817, -0.132677], [-0.00520154, 0.0765612, -0.133838], [-0.03183, 0.113191, -0.15659], [-0.0295605, 0.159676, -0.148647]], points_radius=[1.354, 1.826, 1.485, 0.878, 1.305, 1.571, 1.471, 2.346], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_3: lamp shade
create_arc_by_3Dpoints(name='part_section_3', control_points=[[-0.0440556, -0.0940039, 0.0], [0.00714486, 0.00381232, 0.0], [0.00998369, 0.11417, 0.0]])
create_curve(name='lamp shade_3', profile_name='part_section_3', control_points=[[-0.219659, 0.314159, -0.305569], [-0.288041, 0.188044, -0.170018], [-0.306058, 0.107916, -0.0884559], [-0.315614, 0.0418223, -0.0969564], [-0.313722, 0.0169378, -0.151941], [-0.268134, 0.0540655, -0.300691], [-0.18711, 0.149025, -0.388982]], points_radius=[0.777, 1.007, 0.867, 0.848, 0.995, 1.263, 1.301], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_4: lamp shade
create_arc_by_3Dpoints(name='part_section_4', control_points=[[0.0713689, -0.0632267, 0.0], [0.0145027, 0.00273432, 0.0], [-0.0627987, 0.0428413, 0.0]])
create_curve(name='lamp shade_4', profile_name='part_section_4', control_points=[[-0.26684, 0.308187, -0.100311], [-0.229812, 0.241197, 0.0184283], [-0.261564, 0.128222, 0.00170588], [-0.252705, 0.0203221, 0.0406253], [-0.296005, -0.0599754, -0.0122295]], points_radius=[0.698, 1.128, 1.11, 0.995, 0.708], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_5: lamp shade
create_arc_by_3Dpoints(name='part_section_5', control_points=[[-0.0939641, 0.0297221, 0.0], [-0.00783366, -0.00559405, 0.0], [0.0852545, -0.00521182, 0.0]])
create_curve(name='lamp shade_5', profile_name='part_section_5', control_points=[[-0.126093, 0.33984, -0.380222], [-0.0187805, 0.262996, -0.396547], [0.0195815, 0.172118, -0.424019], [-0.0558585, 0.0407274, -0.449202], [-0.134155, 0.0418223, -0.418744], [-0.182531, 0.0904965, -0.389778], [-0.15894, 0.16515, -0.392864], [-0.141919, 0.310078, -0.346578]], points_radius=[0.84, 1.055, 1.034, 1.037, 1.407, 1.168, 0.973, 0.82], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_6: plate
create_primitive(name='plate_6', primitive_type='cube', location=[-0.11375, 0.125335, 0.134092], scale=[0.178671, 0.113772, 0.0135372], rotation=[0.711116, -0.180204, -0.0971022, 0.672615])

# part_7: lamp shade
create_arc_by_3Dpoints(name='part_section_7', control_points=[[-0.0880018, 0.0526557, 0.0], [-0.00781574, -0.00916648, 0.0], [0.09269, -0.0214107, 0.0]])
create_curve(name='lamp shade_7', profile_name='part_section_7', control_points=[[0.150325, 0.302613, -0.345981], [0.150723, 0.199391, -0.373653], [0.161573, 0.203373, -0.371662], [0.0950813, -0.00486111, -0.422526], [0.0848885, -0.0142177, -0.425313], [0.0458994, 0.00997009, -0.443827], [-0.0179345, -0.0402171, -0.459057]], points_radius=[1.559, 1.102, 1.073, 1.169, 1.144, 0.938, 0.23], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_8: lamp shade
create_arc_by_3Dpoints(name='part_section_8', control_points=[[0.0789139, -0.0657351, 0.0], [0.00574236, 0.0138458, 0.0], [-0.0930882, 0.0576426, 0.0]])
create_curve(name='lamp shade_8', profile_name='part_section_8', control_points=[[0.264495, 0.0842256, 0.0264909], [0.14704, 0.252445, 0.10224], [0.0662152, 0.250355, 0.137476], [0.0663545, 0.0363477, 0.153402], [0.233041, -0.0623644, 0.0842231]], points_radius=[0.784, 0.874, 0.743, 1.392, 0.583], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0082348, fill_caps='none')

# part_9: plate
create_primitive(name='plate_9', primitive_type='cube', location=[0.273553, 0.118367, -0.226436], scale=[0.132585, 0.17668, 0.0160257], rotation=[0.808186, 0.0438993, -0.58669, 0.0264996])

# part_10: lamp shade
create_arc_by_3Dpoints(name='part_section_10', control_points=[[0.0321409, 0.068771, 0.0], [-0.0076525, 0.00345995, 0.0], [-0.0247651, -0.0710703, 0.0]])
create_curve(name='lamp shade_10', profile_name='part_section_10', control_points=[[0.239312, 0.292858, -0.0219842], [0.246778, 0.237714, -0.018799], [0.277336, 0.173113, -0.0557974], [0.281815, 0.146835, -0.0585247], [0.282711, 0.0567531, -0.0350237], [0.268278, 0.0107664, 0.000909578], [0.284602, -0.0656392, -0.020093]], points_radius=[1.198, 1.204, 0.948, 0.909, 0.928, 1.053, 1.167], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='none')

# part_11: block
create_primitive(name='block_11', primitive_type='uv_sphere', location=[0.000103852, 0.270163, -0.136195], scale=[0.0829353, 0.0949296, 0.082786], rotation=[0.989186, -0.014565, 0.145479, 0.011582])
create_primitive(name='part_add1_11', primitive_type='cylinder', location=[0.0355275, 0.194414, -0.0740825], scale=[0.00602804, 0.141245, 0.032758], rotation=[0.507115, 0.678923, -0.500544, 0.177072])
boolean_operation(name1='block_11', name2='part_add1_11', operation='UNION')
