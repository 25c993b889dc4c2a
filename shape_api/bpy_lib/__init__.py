"""The MeshCoder geometry library (``from bpy_lib import *``), implemented on Blender's bpy.

Imports Blender: only worker processes (or Blender itself) import this module.
"""

import bpy  # isort: skip  (bpy must come first: it makes bmesh and mathutils importable)

import copy
import math
from math import pi, radians

import bmesh
import mathutils
import numpy as np
from mathutils import Quaternion, Vector

USE_MINIMUM_FACE = True
AVERAGE_EDGE_LENGTH = None

# The families register here as they are written; every public name is star-exported.
from .placement import *
from .scene_ops import *
from .modifiers import *
from .bridge import *
from .booleans import *
from .deforms import *
from .arrays import *
from .utensils import *
from .geometry_math import *
from .primitives import *
from .curves import *
from .arcs import *
from .sections import *
from .revolve import *
