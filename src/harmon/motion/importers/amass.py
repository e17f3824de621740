"""AMASS-style SMPL parameters ``.npz`` -> canonical :class:`HumanMotion` (needs an SMPL model file).

Keys: ``poses`` (T, 156 | 72 | 66 | 3 K) [rad] axis-angle, root first; ``trans`` (T, 3) [m];
``betas`` (B,); ``mocap_framerate`` (or ``mocap_frame_rate``) [Hz]. AMASS's world frame is Z up
(the root orientation carries the body's Y-up rest frame into it); a file whose body stands along
another axis is detected and turned Z up. The parameters are kept, unchanged and in the file's
frame, in ``HumanMotion.smpl``.
"""

from __future__ import annotations

import logging
import zipfile
from pathlib import Path

import numpy as np

from harmon.errors import MissingDependencyError, MotionFormatError
from harmon.motion.canonical import detect_up_axis, up_axis_rotation
from harmon.motion.importers.common import ImportOptions, check_finite, check_fps, existing_file, finish, require_kind
from harmon.motion.smpl import SmplModel
from harmon.skeleton import NUM_JOINTS
from harmon.types import HumanMotion, SmplParams

log = logging.getLogger(__name__)

_FPS_KEYS = ("mocap_framerate", "mocap_frame_rate", "fps")


def read_params(path: Path | str) -> tuple[SmplParams, float | None]:
    """The SMPL parameters of an AMASS file and its frame rate (None when the file has none)."""
    source = str(path)
    require_kind(existing_file(path), "npz", "an AMASS .npz archive of SMPL parameters")
    try:
        npz = np.load(path, allow_pickle=False)
    except (OSError, ValueError, EOFError, zipfile.BadZipFile) as exc:
        raise MotionFormatError(source, f"cannot be read as an AMASS .npz ({exc})") from None
    if not isinstance(npz, np.lib.npyio.NpzFile):
        raise MotionFormatError(source, "is not an .npz archive of SMPL parameters")
    with npz:
        missing = [k for k in ("poses", "trans") if k not in npz.files]
        if missing:
            raise MotionFormatError(source, f"lacks keys {missing} (has {sorted(npz.files)})")
        try:
            poses = np.asarray(npz["poses"], dtype=np.float64)
            trans = np.asarray(npz["trans"], dtype=np.float64)
            betas = np.asarray(npz["betas"], dtype=np.float64).reshape(-1) if "betas" in npz.files else np.zeros(0)
            fps_key = next((k for k in _FPS_KEYS if k in npz.files), None)
            fps = float(npz[fps_key]) if fps_key else None
        except (OSError, ValueError, TypeError, EOFError, zipfile.BadZipFile) as exc:
            raise MotionFormatError(source, f"cannot be read as an AMASS .npz ({exc})") from None
    if poses.ndim != 2 or poses.shape[1] % 3 or poses.shape[1] < 3 * NUM_JOINTS or poses.shape[0] < 1:
        raise MotionFormatError(
            source, f"poses must be (T, 3 K) with K >= {NUM_JOINTS} (156, 72 or 66), got {poses.shape}"
        )
    if trans.shape != (poses.shape[0], 3):
        raise MotionFormatError(source, f"trans must be ({poses.shape[0]}, 3) to match poses, got {trans.shape}")
    for name, array in (("poses", poses), ("trans", trans), ("betas", betas)):
        check_finite(array, source, name)
    return SmplParams(poses=poses, trans=trans, betas=betas), fps


def load_amass(
    path: Path | str,
    smpl_model: SmplModel | Path | str | None = None,
    fps: float | None = None,
) -> HumanMotion:
    """An AMASS sequence posed through ``smpl_model`` (a model file or a loaded :class:`SmplModel`)."""
    source = str(path)
    params, file_fps = read_params(path)
    if smpl_model is None:
        raise MissingDependencyError(
            f"importing SMPL parameters ({source})", "an SMPL model file: pass --smpl-model PATH (.npz)"
        )
    model = smpl_model if isinstance(smpl_model, SmplModel) else SmplModel.load(smpl_model)
    if file_fps is None and fps is None:
        raise MotionFormatError(source, "has no mocap_framerate; pass the frame rate (fps)")
    joints = model.joints(params.poses[:, : 3 * NUM_JOINTS], params.trans, params.betas)[:, :NUM_JOINTS]
    up = detect_up_axis(joints) or "z"
    if up != "z":
        log.info("%s: body stands along %s, not z; turning it z up", source, up)
    return finish(joints @ up_axis_rotation(up).T, check_fps(fps, file_fps, source), source, smpl=params)


def read(path: Path, options: ImportOptions) -> HumanMotion:
    """The AMASS entry of :data:`harmon.motion.importers.IMPORTERS`."""
    return load_amass(path, smpl_model=options.smpl_model, fps=options.fps)
