"""Baselines for gaitgym/CompassGait-v0: the source's Hipswing/Hipfree hip state machine.

Hipswing applies ``T = -P (q3 - q3ref) - D q3'`` (q3 = theta1 - theta2, the swing leg's angle
ahead of the stance leg) until the swing leg reaches q3ref; Hipfree then applies zero torque until
the next heel strike, which the controller sees as ``time_in_step`` starting again.  The torque is
sampled at the env's control tick (zero-order hold), so the closed loop approximates the
continuous-time law of ``envs/biped/limit_cycle.py``.
"""

from __future__ import annotations

import numpy as np

from gaitgym.envs.biped.limit_cycle import FLAT_HIPSWING
from gaitgym.policies.base import Controller, Tunable

__all__ = ["HipSwingPolicy"]


class HipSwingPolicy(Controller):
    name = "hipswing"
    tunable = {"P": Tunable(0.02, 2.0, log=True), "D": Tunable(0.01, 1.0, log=True), "q3ref": Tunable(0.2, 0.8)}

    def __init__(self, env, P: float = FLAT_HIPSWING.P, D: float = FLAT_HIPSWING.D, q3ref: float = FLAT_HIPSWING.q3ref):
        super().__init__(env)
        self.P, self.D, self.q3ref = float(P), float(D), float(q3ref)
        self.reset()

    def reset(self, seed: int | None = None) -> None:
        self._free: np.ndarray | None = None
        self._last_time: np.ndarray | None = None

    def command(self, o):
        theta, rate, t = o["theta"], o["theta_rate"], o["time_in_step"][:, 0]
        n = len(t)
        if self._free is None or len(self._free) != n:
            self._free, self._last_time = np.zeros(n, bool), np.full(n, np.inf)
        self._free &= ~(t < self._last_time)  # a heel strike restarts Hipswing
        self._last_time = t
        q3, q3_rate = theta[:, 0] - theta[:, 1], rate[:, 0] - rate[:, 1]
        self._free |= q3 >= self.q3ref
        torque = -self.P * (q3 - self.q3ref) - self.D * q3_rate
        return np.where(self._free, 0.0, torque)[:, None]
