"""``execute/upper_body.npz`` and ``execute/upper_body.csv``: joint position targets at the control rate.

``upper_body.npz``: ``rate`` (float) [Hz], ``time`` (N,) [s], ``joint_names`` (J,) str,
``targets`` (N, J) [rad]. The joints are the waist, head, arms and hands (hand mimic joints
included, consistent with their URDF rule), in the robot model's joint order.

``upper_body.csv``: a header ``time,<joint>,...`` then one row per control tick, time in seconds
and targets in radians.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from harmon.errors import MotionFormatError
from harmon.execute.upper_body import JointTargets


def write_upper_body(targets: JointTargets, npz_path: Path, csv_path: Path) -> tuple[Path, Path]:
    times = targets.times
    np.savez(
        npz_path,
        rate=np.float64(targets.rate),
        time=times,
        joint_names=np.array(targets.joint_names, dtype=str),
        targets=targets.targets.astype(np.float64),
    )
    header = ",".join(["time", *targets.joint_names])
    np.savetxt(
        csv_path, np.column_stack([times, targets.targets]), delimiter=",", header=header, comments="", fmt="%.8f"
    )
    return npz_path, csv_path


def read_upper_body(path: Path) -> JointTargets:
    try:
        with np.load(path, allow_pickle=False) as data:
            return JointTargets(float(data["rate"]), tuple(str(n) for n in data["joint_names"]), data["targets"])
    except (OSError, ValueError, KeyError) as exc:
        raise MotionFormatError(str(path), f"cannot read upper-body targets ({exc})") from None
