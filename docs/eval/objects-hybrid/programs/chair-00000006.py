import bpy
from math import radians, pi
from bpy_lib import *

delete_all()

# object name: chair
# part_1: leg
create_curve(name='part_section_1', control_points=[[-0.0195946, 0.0200747, 0.0], [-0.021145, -0.0194646, 0.0], [0.0199247, -0.0207549, 0.0], [0.0209849, 0.0253159, 0.0], [0.016974, 0.0219451, 0.0]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=True, center='POINT')
create_curve(name='leg_1', profile_name='part_section_1', control_points=[[-0.188836, -0.5003, -0.163028], [-0.189036, -0.0761506, -0.161928], [-0.231546, 0.028574, -0.205138], [-0.226045, 0.500335, -0.210239]], points_radius=[0.877, 1.253, 0.839, 0.815], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_2: leg
create_curve(name='part_section_2', control_points=[[0.0205148, -0.0238556, 0.0], [0.0202047, 0.0205948, 0.0], [-0.0241157, 0.0208449, 0.0], [-0.0241757, -0.0241357, 0.0]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=True, center='POINT')
create_curve(name='leg_2', profile_name='part_section_2', control_points=[[-0.189537, -0.0447032, 0.17105], [-0.189637, -0.5012, 0.167849]], points_radius=[1.159, 0.66], handle_type=[1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_3: leg
create_curve(name='part_section_3', control_points=[[0.0231554, 0.0282166, 0.0], [0.0227053, 0.0250159, 0.0], [-0.0184243, 0.0285467, 0.0], [-0.0235055, -0.0185343, 0.0], [0.017144, -0.0271364, 0.0]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=True, center='POINT')
create_curve(name='leg_3', profile_name='part_section_3', control_points=[[0.188552, -0.5003, 0.167649], [0.187752, -0.418381, 0.16925], [0.188152, -0.362268, 0.124139], [0.188052, -0.310456, 0.167949], [0.189752, -0.043993, 0.165849]], points_radius=[0.834, 1.005, 1.053, 1.014, 1.186], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_4: leg
create_circle(name='part_section_4', radius=0.0175541, center='MEDIAN')
create_curve(name='leg_4', profile_name='part_section_4', control_points=[[0.013341, -0.365769, 0.00544837], [0.208157, -0.365769, 0.00816401], [0.195754, -0.367269, -0.0880506], [0.194854, -0.333761, -0.111316], [0.189752, -0.322658, -0.148625], [0.187852, -0.351765, -0.17073], [0.188852, -0.454689, -0.163328], [0.191053, -0.473094, -0.174631]], points_radius=[0.627, 0.958, 0.894, 1.108, 1.568, 1.319, 1.197, 1.343], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_5: stretcher
create_curve(name='part_section_5', control_points=[[0.008509, -0.0076548, 0.0], [0.000326777, 0.0177842, 0.0], [-0.00419598, 0.000143034, 0.0], [-0.00363385, -0.00289268, 0.0]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=True, center='POINT')
create_curve(name='stretcher_5', profile_name='part_section_5', control_points=[[0.00384277, -0.365568, -0.0037978], [-0.0244379, -0.365969, 0.00394302], [-0.125522, -0.365869, 0.00479722], [-0.153728, -0.365869, 0.059174], [-0.179934, -0.365869, 0.0647353], [-0.197939, -0.365668, -0.0788784], [-0.197438, -0.366769, -0.108115], [-0.195538, -0.380172, -0.141523]], points_radius=[1.293, 0.916, 1.24, 1.0, 4.033, 0.912, 0.917, 1.0], handle_type=[1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_6: tube
create_curve(name='part_section_6', control_points=[[0.00941221, 0.0275565, 0.0], [0.00887708, 0.0260861, 0.0], [-0.0328577, 0.00796787, 0.0], [-0.0198146, -0.0173541, 0.0], [0.0392592, -0.0089331, 0.0]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=True, center='POINT')
create_curve(name='tube_6', profile_name='part_section_6', control_points=[[0.217359, 0.500635, -0.21214], [0.218059, 0.0322849, -0.204638], [0.186252, -0.0955951, -0.158427], [0.189452, -0.305054, -0.166029]], points_radius=[0.883, 0.945, 1.271, 1.005], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=False, thickness=0.0, fill_caps='both')

# part_7: seat
create_curve(name='seat_7', control_points=[[0.235263, -0.0465336, 0.215461], [0.249066, -0.0463936, 0.179952], [0.235863, -0.0453833, -0.208439], [-0.186336, -0.0465836, -0.222942], [-0.241749, -0.0468137, -0.200337], [-0.248951, -0.0478639, 0.181653], [-0.233747, -0.0479139, 0.216661], [0.17905, -0.0467337, 0.229064]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], closed=True)
fill_grid(name='seat_7', thickness=0.0456407)

# part_8: panel
create_curve(name='panel_8', control_points=[[-0.175933, -0.00223722, -0.187934], [-0.233747, 0.500135, -0.192635], [0.189852, 0.499935, -0.191435], [0.114635, 0.00256191, -0.187134]], handle_type=[1, 1, 1, 1, 1, 1, 1, 1], closed=True)
fill_grid(name='panel_8', thickness=0.0386291)
