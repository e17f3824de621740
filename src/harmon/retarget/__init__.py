"""Human motion -> robot motion: shape fitting, then per-frame IK."""

from harmon.retarget.config import IkConfig
from harmon.retarget.editing import adjust_wrists, with_upper_body
from harmon.retarget.retarget import RetargetResult, retarget
from harmon.retarget.shape_fit import ShapeFit, fit_segments, fit_smpl_shape
from harmon.retarget.targets import IkTargets

__all__ = [
    "IkConfig",
    "IkTargets",
    "RetargetResult",
    "ShapeFit",
    "adjust_wrists",
    "fit_segments",
    "fit_smpl_shape",
    "retarget",
    "with_upper_body",
]
