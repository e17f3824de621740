"""What the IK returns, and what it fills while it sweeps a motion."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from harmon.errors import HarmonError
from harmon.retarget.config import IkConfig
from harmon.retarget.frames import FrameKinematics
from harmon.retarget.qp import QpError, QpProblem


class IkFailure(HarmonError):
    """A QP step had no solution: the frame, the mode and chain, the solver's reason, the QP itself
    (``problem``: objective, bounds and rows, each block of rows named by its limit) and the limits
    whose rows alone, with the bounds, admit no step (``infeasible``; empty when none does alone)."""

    def __init__(
        self,
        frame: int,
        mode: str,
        error: QpError,
        problem: QpProblem | None = None,
        infeasible: tuple[str, ...] = (),
    ) -> None:
        self.frame = frame
        self.mode = mode
        self.error = error
        self.problem = problem
        self.infeasible = infeasible
        where = f"; infeasible with the {' and the '.join(infeasible)} limit{'s' if len(infeasible) > 1 else ''}"
        qp = f" [{problem.summary()}]" if problem is not None else ""
        super().__init__(f"IK failed at frame {frame} ({mode}): {error}{where if infeasible else ''}{qp}")


@dataclass(frozen=True)
class IkSolution:
    q: np.ndarray  # (T, nq) reduced-model configurations (free flyer xyz + quaternion xyzw, body joints)
    joint_names: tuple[str, ...]  # body joints of the reduced model, in q order
    frames: tuple[str, ...]  # the IK's frames, the order of ``positions`` and ``rotations``
    positions: np.ndarray  # (T, F, 3) [m] world positions of those frames at the solution
    rotations: np.ndarray  # (T, F, 3, 3) their world rotations
    steps: int = 0  # QP steps taken
    ideal: np.ndarray | None = None  # (T, nq) the ideal chain (no velocity limit), ``q`` where within it


@dataclass
class Output:
    """The arrays a sweep fills, frame by frame (a reference's copy for a partial re-solve)."""

    q: np.ndarray  # (T, nq)
    ideal: np.ndarray  # (T, nq)
    positions: np.ndarray  # (T, F, 3)
    rotations: np.ndarray  # (T, F, 3, 3)

    def __init__(self, n: int, nq: int, frames: int) -> None:
        self.q = np.empty((n, nq))
        self.ideal = np.empty((n, nq))
        self.positions = np.empty((n, frames, 3))
        self.rotations = np.empty((n, frames, 3, 3))

    @classmethod
    def of(cls, reference: IkSolution) -> Output:
        out = cls.__new__(cls)
        out.q = reference.q.copy()
        out.ideal = (reference.q if reference.ideal is None else reference.ideal).copy()
        out.positions = reference.positions.copy()
        out.rotations = reference.rotations.copy()
        return out

    def rejoins(self, t: int, q: np.ndarray, ideal: np.ndarray, config: IkConfig) -> bool:
        """Whether a re-solve at frame ``t`` is back on the reference it started from."""
        tol = config.rejoin_tolerance
        return bool(np.max(np.abs(q - self.q[t])) < tol and np.max(np.abs(ideal - self.ideal[t])) < tol)

    def set(self, t: int, kin: FrameKinematics, ideal: np.ndarray) -> None:
        self.q[t], self.ideal[t], self.positions[t], self.rotations[t] = kin.q, ideal, kin.pos, kin.rot

    def solution(self, joint_names: tuple[str, ...], frames: tuple[str, ...], steps: int) -> IkSolution:
        return IkSolution(self.q, joint_names, frames, self.positions, self.rotations, steps, self.ideal)


__all__ = ["IkFailure", "IkSolution", "Output"]
