"""MeshCoder-compatible geometry API on Blender (``shape_api.bpy_lib``) and the executor that runs it in isolation.

Importing this package never imports Blender: only ``shape_api.bpy_lib`` does, and only worker
processes import that.
"""
