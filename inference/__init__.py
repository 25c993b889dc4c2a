"""Point cloud to code without Blender or Qt: point I/O, metrics, program synthesis, part order and assembly."""
