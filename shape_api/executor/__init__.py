"""Runs MeshCoder scripts in isolated, resource-limited Blender worker processes (never importing bpy here)."""

from shape_api.executor.executor import Executor
from shape_api.executor.pool import ExecutorPool
from shape_api.executor.result import Part, Result, ScriptError

__all__ = ["Executor", "ExecutorPool", "Part", "Result", "ScriptError"]
