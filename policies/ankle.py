"""Classical baselines for gaitgym/BionicAnkle-v0 (dissertation's control chapter).

All read the measured joint state, the reference (now and its rate) and the measured foot load
from the observation; the reference acceleration comes from the env's published reference at the
observed phase.  Gains are natural frequencies ``wn`` (rad/s) and damping ratios ``zeta`` on the
mechanism's inertia at the neutral pose, so they stay meaningful when the design changes.

* :class:`IKPlayback` -- reference -> IK -> stiff PD servo per actuator (arc angle, slider position).
* :class:`TaskSpacePD` -- PD on the ankle angles mapped to actuator forces through ``J^T``.
* :class:`SlidingMode` -- model-based sliding-mode control on the full Lagrangian model:
  ``s = e' + lambda e``, ``tau = M (theta_ref'' + lambda e') + C theta' + G + D theta' - tau_load
  + K sat(s / phi)`` (boundary layer ``phi``), ``tau_q = J^T tau``.
* :class:`ComputedTorque` -- feedback linearisation on the source's simplified model with PD outer
  loop, ``tau_q = ID_simplified(theta, theta', theta_ref'' + Kd e' + Kp e, load)``.
"""

from __future__ import annotations

import numpy as np

from gaitgym.policies.base import Controller, Tunable

__all__ = ["ComputedTorque", "IKPlayback", "SlidingMode", "TaskSpacePD"]


class _AnkleController(Controller):
    tunable = {"wn": Tunable(20.0, 500.0, log=True), "zeta": Tunable(0.3, 2.0)}

    def __init__(self, env, wn: float = 100.0, zeta: float = 0.8):
        super().__init__(env)
        u = env.unwrapped
        self.geometry = u.geometry
        self.dynamics = u.dynamics
        self.reference = u.reference
        self.stride_frequency = u.stride_frequency
        self.foot_load = u.foot_load
        self.wn, self.zeta = float(wn), float(zeta)
        zero = np.zeros(2)
        m, _, _, _, jac = self.dynamics.terms(zero, zero)
        self.task_inertia = np.diag(m)  # rad-space inertia at the neutral pose
        self.actuator_inertia = np.diag(jac.T @ m @ jac)

    def reference_acceleration(self, o):
        phase = np.mod(np.arctan2(o["phase"][:, 0], o["phase"][:, 1]) / (2 * np.pi), 1.0)
        return self.reference.evaluate(phase, 2) * self.stride_frequency**2

    def load(self, o):
        """Measured foot load as (plate-frame point, world force) batches."""
        force, cop_x = o["foot_load"][:, 0], o["foot_load"][:, 1]
        n = len(force)
        point = np.column_stack([cop_x, np.full(n, self.foot_load.lateral), np.full(n, self.foot_load.sole_z)])
        return point, np.column_stack([np.zeros(n), np.zeros(n), force])

    def errors(self, o):
        return o["reference"] - o["theta"], o["reference_rate"] - o["theta_rate"]


class IKPlayback(_AnkleController):
    """Reference angles -> inverse kinematics -> stiff PD servo on each actuator."""

    name = "ik_playback"

    def command(self, o):
        q_ref = self.geometry.inverse(o["reference"])
        qd_ref = np.einsum("...ij,...j->...i", self.geometry.inverse_jacobian(o["reference"]), o["reference_rate"])
        kp = self.actuator_inertia * self.wn**2
        kd = self.actuator_inertia * 2 * self.zeta * self.wn
        return kp * (q_ref - o["actuator_position"]) + kd * (qd_ref - o["actuator_velocity"])


class TaskSpacePD(_AnkleController):
    """PD on (theta_x, theta_y), mapped to actuator forces through J^T."""

    name = "pd"

    def command(self, o):
        e, de = self.errors(o)
        tau = self.task_inertia * (self.wn**2 * e + 2 * self.zeta * self.wn * de)
        return np.einsum("...ji,...j->...i", self.geometry.jacobian(o["theta"]), tau)


class SlidingMode(_AnkleController):
    """Model-based sliding-mode control with a boundary layer on the full Lagrangian model."""

    name = "smc"
    tunable = {"lam": Tunable(10.0, 500.0, log=True), "eta": Tunable(1.0, 300.0, log=True), "boundary": Tunable(0.02, 2.0, log=True)}

    def __init__(self, env, lam: float = 50.0, eta: float = 20.0, boundary: float = 0.2):
        """``lam`` (1/s) slope of the surface, ``eta`` (rad/s^2) switching gain, ``boundary`` (rad/s) layer width."""
        super().__init__(env)
        self.lam, self.eta, self.boundary = float(lam), float(eta), float(boundary)

    def command(self, o):
        e, de = self.errors(o)
        s = de + self.lam * e
        m, coriolis, grav, damping, jac = self.dynamics.terms(o["theta"], o["theta_rate"])
        v = self.reference_acceleration(o) + self.lam * de
        robust = self.task_inertia * self.eta * np.clip(s / self.boundary, -1.0, 1.0)
        tau = np.einsum("...ij,...j->...i", m, v) + coriolis + grav + damping + robust
        tau = tau - self.dynamics.load_forces(o["theta"], *self.load(o))
        return np.einsum("...ji,...j->...i", jac, tau)


class ComputedTorque(_AnkleController):
    """Computed torque on the simplified model (closed form), PD outer loop."""

    name = "computed_torque"

    def command(self, o):
        e, de = self.errors(o)
        v = self.reference_acceleration(o) + 2 * self.zeta * self.wn * de + self.wn**2 * e
        return self.dynamics.simplified_inverse_dynamics(o["theta"], o["theta_rate"], v, load=self.load(o))
