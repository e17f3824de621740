"""What standing still on one foot takes from the motors, in the robot's current posture.

placo's static gravity compensation with that foot's sole fixed to the floor: the joint torques
that hold the robot motionless on it, over the URDF efforts. A ratio above 1 means the robot cannot
stand on that foot like this, whatever the controller does; e.g. the GR1T1 (URDF hip roll effort
48 N m, legs of 15.6 kg) needs about 58 N m at the standing hip's roll to hold the other leg and
the upper body with a level pelvis.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from harmon.execute.physics.control_model import FOOT_FRAMES, SOLE_FRAMES, ControlModel


@dataclass(frozen=True)
class Load:
    side: str  # the foot it stands on
    joint: str  # the joint closest to (or past) its limit
    torque: float  # [N m] that joint's static torque, magnitude
    ratio: float  # [-] over its URDF effort

    def as_dict(self) -> dict:
        return {
            "foot": self.side,
            "joint": self.joint,
            "torque_nm": round(self.torque, 2),
            "ratio": round(self.ratio, 3),
        }


def single_support_load(control: ControlModel, side: str) -> Load:
    """The most loaded joint holding the robot (placo's current state) still on foot ``side``."""
    tau = np.asarray(control.placo.static_gravity_compensation_torques(SOLE_FRAMES[side]))[-len(control.joints) :]
    ratio = np.abs(tau) / np.maximum(control.efforts, 1e-9)
    worst = int(np.argmax(ratio))
    return Load(side, control.joints[worst], float(abs(tau[worst])), float(ratio[worst]))


def one_foot_stance(control: ControlModel, side: str, lift: float = 0.03, iterations: int = 200) -> Load:
    """The load of standing still on foot ``side`` with the other lifted by ``lift`` [m]: from the
    posture placo holds now, the feet placed by placo's kinematics solver (hard), the centre of mass
    over the middle of the standing foot's ZMP region (hard), the trunk level (soft), the other joints kept (soft). placo's
    state is restored afterwards."""
    import placo

    robot = control.placo
    saved_q, saved_qd = robot.state.q.copy(), robot.state.qd.copy()
    try:
        robot.state.qd = np.zeros_like(saved_qd)
        robot.update_kinematics()
        other = "right" if side == "left" else "left"
        stand = np.asarray(robot.get_T_world_frame(SOLE_FRAMES[side]))
        lifted = np.asarray(robot.get_T_world_frame(SOLE_FRAMES[other])).copy()
        lifted[2, 3] += lift
        solver = placo.KinematicsSolver(robot)
        solver.enable_joint_limits(True)
        solver.mask_fbase(False)
        solver.add_frame_task(SOLE_FRAMES[side], stand).configure("stand", "hard", 1.0, 1.0)
        solver.add_frame_task(SOLE_FRAMES[other], lifted).configure("lifted", "soft", 1.0, 1.0)
        over = np.asarray(robot.get_T_world_frame(FOOT_FRAMES[side]))  # the middle of its ZMP region
        com = np.array([over[0, 3], over[1, 3], float(robot.com_world()[2])])
        solver.add_com_task(com).configure("com", "hard", 1.0)
        solver.add_orientation_task("trunk", np.eye(3)).configure("trunk", "soft", 1.0)
        posture = solver.add_joints_task()
        posture.set_joints({j: float(robot.get_joint(j)) for j in control.joints})
        posture.configure("posture", "soft", 1e-3)
        for _ in range(iterations):
            solver.solve(True)
            robot.update_kinematics()
        return single_support_load(control, side)
    finally:
        robot.state.q, robot.state.qd = saved_q, saved_qd
        robot.update_kinematics()
