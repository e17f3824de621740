"""Human motion -> robot motion: shape fitting, then per-frame IK with pink."""

from harmon.retarget.retarget import RetargetResult, resolve, retarget
from harmon.retarget.shape_fit import ShapeFit, fit_segments, fit_smpl_shape
from harmon.retarget.targets import IkTargets

__all__ = ["IkTargets", "RetargetResult", "ShapeFit", "fit_segments", "fit_smpl_shape", "resolve", "retarget"]
