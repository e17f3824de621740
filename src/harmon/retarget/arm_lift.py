"""Keeping "hand above the head" true on a robot with other proportions.

The GR1's head sits about 23 cm above its shoulder axis, a human's head joint about 10 cm: with bone
directions kept, a hand raised just above a human head ends level with the robot's. For every frame
where a hand is above its shoulder, its height above the shoulder is mapped piecewise linearly —
shoulder to head onto shoulder to head, head to full reach onto head to full reach — and the arm
(elbow and wrist together) is turned up in its vertical plane to reach that height, at most
``reach_share`` of the arm's length above the shoulder (``IkConfig.arm_reach_share``). The
breakpoints of the map (shoulder, head, full reach) are the human's and the robot's own.
"""

from __future__ import annotations

import numpy as np

from harmon.skeleton import INDEX


def _warp(h: np.ndarray, head_h: np.ndarray, reach_h: float, head_r: float, reach_r: float) -> np.ndarray:
    """Robot elevation [m] for human wrist elevations ``h`` above the shoulder (all (T,))."""
    low = h * head_r / np.maximum(head_h, 1e-3)
    high = head_r + (h - head_h) * (reach_r - head_r) / np.maximum(reach_h - head_h, 1e-3)
    return np.where(h <= head_h, low, high)


def _rotate(v: np.ndarray, axis: np.ndarray, angle: np.ndarray) -> np.ndarray:
    """Rodrigues rotation of vectors ``v`` (T, 3) about unit ``axis`` (T, 3) by ``angle`` (T,)."""
    c, s = np.cos(angle)[:, None], np.sin(angle)[:, None]
    return v * c + np.cross(axis, v) * s + axis * np.sum(axis * v, axis=-1, keepdims=True) * (1 - c)


def lift_arms(human: np.ndarray, fitted: np.ndarray, robot_kp: dict[str, np.ndarray], reach_share: float) -> np.ndarray:
    """Copy of ``fitted`` (T, 22, 3) with raised arms lifted to keep their relation to the head."""
    out = fitted.copy()
    head_r = float(robot_kp["head"][2] - robot_kp["l_shoulder"][2])
    for side in ("l", "r"):
        sh, el, wr = INDEX[f"{side}_shoulder"], INDEX[f"{side}_elbow"], INDEX[f"{side}_wrist"]
        reach_h = float(
            np.mean(
                np.linalg.norm(human[:, el] - human[:, sh], axis=-1)
                + np.linalg.norm(human[:, wr] - human[:, el], axis=-1)
            )
        )
        reach_r = float(
            np.linalg.norm(robot_kp[f"{side}_elbow"] - robot_kp[f"{side}_shoulder"])
            + np.linalg.norm(robot_kp[f"{side}_wrist"] - robot_kp[f"{side}_elbow"])
        )
        h = human[:, wr, 2] - human[:, sh, 2]
        head_h = human[:, INDEX["head"], 2] - human[:, sh, 2]
        v = fitted[:, wr] - fitted[:, sh]
        r = np.linalg.norm(v, axis=-1)
        want = np.minimum(_warp(h, head_h, reach_h, head_r, reach_r), reach_share * r)
        lift = (h > 0) & (want > v[:, 2])
        if not lift.any():
            continue
        horizontal = v[:, :2]
        hn = np.linalg.norm(horizontal, axis=-1)
        ok = lift & (hn > 1e-4)
        target = v.copy()
        scale = np.sqrt(np.maximum(r**2 - want**2, 0.0)) / np.maximum(hn, 1e-9)
        target[:, :2] = horizontal * scale[:, None]
        target[:, 2] = want
        axis = np.cross(v, target)
        axis /= np.maximum(np.linalg.norm(axis, axis=-1, keepdims=True), 1e-12)
        cos = np.clip(np.sum(v * target, axis=-1) / np.maximum(r**2, 1e-12), -1.0, 1.0)
        angle = np.where(ok, np.arccos(cos), 0.0)
        for j in (el, wr):
            out[:, j] = fitted[:, sh] + _rotate(fitted[:, j] - fitted[:, sh], axis, angle)
    return out
