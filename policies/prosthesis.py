"""Baselines for gaitgym/ProsthesisRig-v0 (Richter et al. 2015, Sec. 5).

Every controller works per axis on the paper's independent-joint model
``J theta'' + b theta' = k u + tau_d`` -- axis 1 the hip slide (J = M11 = m1 + m2 + m3 + m0,
b = slide viscous friction, k = k1), axis 2 the rotary stage (J = M22 with the knee straight,
b = b_r, k = k2), all read from the env's analytic model -- and returns amplifier voltages.

* :class:`SlidingMode` -- the paper's SMC: ``s = e' + lambda e``,
  ``u = (J/k)[(theta_d'' + lambda theta_d') + (b/J - lambda) theta' + eta sign(s)]``;
  ``boundary`` replaces sign(s) by sat(s / boundary) (the boundary-layer option).
* :class:`IndependentPD` -- PD on each axis, no model terms.
* :class:`ServoPlayback` -- the reference replayed through stiff position servos with the
  viscous-friction feedforward ``b theta_d' / k``.
"""

from __future__ import annotations

import numpy as np

from gaitgym.policies.base import Controller, Tunable

__all__ = ["IndependentPD", "ServoPlayback", "SlidingMode"]


class _RigController(Controller):
    def __init__(self, env):
        super().__init__(env)
        task = env.unwrapped.task
        self.task = task
        p = task.rig.p
        m = task.rig.inertia(np.array([0.0, -np.pi / 2, 0.0]))
        self.inertia = np.array([m[0, 0], m[1, 1]])  # J per axis
        self.viscous = np.array([p.b_slide, p.b_rotary])  # b per axis
        self.gain = np.array([p.k1, p.k2])  # k per axis (N/V, N m/V)

    def phase(self, o):
        return np.mod(np.arctan2(o["phase"][:, 0], o["phase"][:, 1]) / (2 * np.pi), 1.0)

    def reference_acceleration(self, o):
        return self.task.joint_reference(self.phase(o), 2) * self.task.stride_frequency**2

    def errors(self, o):
        q, qd = o["q"][:, :2], o["q_rate"][:, :2]
        return o["reference"] - q, o["reference_rate"] - qd, qd


class SlidingMode(_RigController):
    """The paper's independent-joint SMC, with an optional boundary layer."""

    name = "smc"
    tunable = {"lam.0": Tunable(3.0, 100.0, log=True), "lam.1": Tunable(3.0, 100.0, log=True), "eta.0": Tunable(1.0, 200.0, log=True),
               "eta.1": Tunable(5.0, 600.0, log=True), "boundary.0": Tunable(0.005, 0.5, log=True),
               "boundary.1": Tunable(0.05, 5.0, log=True)}  # fmt: skip

    def __init__(self, env, lam=(20.0, 20.0), eta=(15.0, 60.0), boundary=(0.05, 0.5)):
        """``lam`` (1/s), ``eta`` (m/s^2, rad/s^2) and ``boundary`` (m/s, rad/s; None: sign) per axis."""
        super().__init__(env)
        self.lam, self.eta = np.asarray(lam, float), np.asarray(eta, float)
        self.boundary = None if boundary is None else np.asarray(boundary, float)

    def command(self, o):
        e, de, qd = self.errors(o)
        s = de + self.lam * e
        switch = np.sign(s) if self.boundary is None else np.clip(s / self.boundary, -1.0, 1.0)
        j, b, k = self.inertia, self.viscous, self.gain
        return (j / k) * (self.reference_acceleration(o) + self.lam * o["reference_rate"] + (b / j - self.lam) * qd + self.eta * switch)


class IndependentPD(_RigController):
    """PD per axis: ``u = (J/k)(wn^2 e + 2 zeta wn e')``."""

    name = "pd"
    tunable = {"wn.0": Tunable(5.0, 150.0, log=True), "wn.1": Tunable(5.0, 150.0, log=True), "zeta": Tunable(0.5, 2.0)}

    def __init__(self, env, wn=(30.0, 30.0), zeta=1.0):
        super().__init__(env)
        self.wn, self.zeta = np.asarray(wn, float), float(zeta)

    def command(self, o):
        e, de, _ = self.errors(o)
        return (self.inertia / self.gain) * (self.wn**2 * e + 2 * self.zeta * self.wn * de)


class ServoPlayback(_RigController):
    """Reference replayed through stiff position servos (with viscous feedforward)."""

    name = "ik_playback"
    tunable = {"wn.0": Tunable(10.0, 300.0, log=True), "wn.1": Tunable(10.0, 300.0, log=True), "zeta": Tunable(0.5, 2.0)}

    def __init__(self, env, wn=(60.0, 60.0), zeta=1.0):
        super().__init__(env)
        self.wn, self.zeta = np.asarray(wn, float), float(zeta)

    def command(self, o):
        e, de, _ = self.errors(o)
        servo = (self.inertia / self.gain) * (self.wn**2 * e + 2 * self.zeta * self.wn * de)
        return servo + self.viscous * o["reference_rate"] / self.gain
