"""The IK's tasks: each adds its objective at a frame (``Task``: error, Jacobian, cost) to a QP step."""

from harmon.retarget.tasks.base import Task
from harmon.retarget.tasks.damping import DampingTask
from harmon.retarget.tasks.frame_tasks import FrameTasks
from harmon.retarget.tasks.posture import PostureTask
from harmon.retarget.tasks.separation import SeparationTask

__all__ = ["DampingTask", "FrameTasks", "PostureTask", "SeparationTask", "Task"]
