"""Baselines for gaitgym/Biped-v0.

* :class:`IKPlayback` -- the walking pattern's joint angles (IK of the ZMP-planned feet and
  pelvis) replayed through the servos, open loop.
* :class:`BalancePD` -- the same targets plus torso-balance feedback at the stance ankles (the
  ankle strategy): the measured torso pitch and roll (from the gravity direction in the torso
  frame) and their rates shift the ankle pitch and roll targets of the feet in contact,
  ``k_p tilt + k_d rate``.  Adding the correction at the hips as well, or on the swing foot,
  destabilizes the gait (tried).
"""

from __future__ import annotations

import numpy as np

from gaitgym.policies.base import Controller, Tunable

__all__ = ["BalancePD", "IKPlayback"]

# joint indices (gaitgym.envs.biped.kinematics.JOINTS): 1-5 left, 6-10 right leg
ANKLE_PITCH, ANKLE_ROLL = [4, 9], [5, 10]
ROLL_SIGN = np.array([-1.0, 1.0])  # the ankle roll axes are -x (left) and +x (right)


class IKPlayback(Controller):
    name = "ik_playback"

    def __init__(self, env):
        super().__init__(env)
        if env.unwrapped.config.action_mode != "position":
            raise ValueError("this baseline drives servo positions: use action_mode='position'")

    def command(self, o):
        return np.concatenate([np.zeros((len(o["reference"]), 1)), o["reference"]], -1)  # waist held at 0


class BalancePD(IKPlayback):
    name = "pd"
    tunable = {"kp": Tunable(0.0, 1.0), "kd": Tunable(0.0, 0.2)}

    def __init__(self, env, kp: float = 0.3, kd: float = 0.03):
        """``kp`` (rad/rad) and ``kd`` (rad s/rad): ankle correction per torso tilt and tilt rate."""
        super().__init__(env)
        self.kp, self.kd = float(kp), float(kd)

    def command(self, o):
        q = super().command(o)
        g, w, contact = o["gravity"], o["angular_velocity"], o["foot_contact"]
        pitch = np.arctan2(g[:, 0], -g[:, 2])  # torso leaning forward
        roll = np.arctan2(-g[:, 1], -g[:, 2])
        q[:, ANKLE_PITCH] += contact * (self.kp * pitch + self.kd * w[:, 1])[:, None]
        q[:, ANKLE_ROLL] -= contact * ROLL_SIGN * (self.kp * roll - self.kd * w[:, 0])[:, None]
        return q
