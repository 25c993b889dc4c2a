"""The bundled demo: a dining chair written with shape_api and a point cloud sampled from it."""

from pathlib import Path

DEMO_DIR = Path(__file__).resolve().parent
DEMO_SCRIPT = DEMO_DIR / "chair.py"
DEMO_POINTS = DEMO_DIR / "chair_points.npz"
