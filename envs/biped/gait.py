"""Walking pattern of the servo biped: footsteps -> ZMP reference -> COM by preview control -> IK.

The source generates foot and pelvis trajectories from user-set walking parameters "under a
criterion of stability of walking"; gaitgym's criterion is the zero-moment point (ZMP) of the
cart-table (linear inverted pendulum) model, kept inside the support polygon: the COM trajectory
comes from Kajita et al.'s preview control of the ZMP (2003) -- an LQR on the cart-table with
jerk input and a preview of the future ZMP reference -- so that the planned ZMP
``p = c - (z_c / g) c''`` follows a reference that sits on the support foot in single support and
moves between the feet in double support.  Swing feet follow a cycloid with the step height; the
pelvis is kept upright at constant height and carries the COM offset of the nominal posture; the
legs' joint angles come from the analytic IK of :mod:`gaitgym.envs.biped.kinematics`.

Walking parameters (SI): ``step_length`` (m), ``step_height`` (m), ``step_period`` (s per step),
``double_support`` (fraction of a step), ``hip_height`` (m), ``speed = step_length / step_period``.
The cart-table height is the whole-robot COM height in the nominal posture (from the kinematics).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import solve_discrete_are

__all__ = ["WalkingParameters", "WalkingPattern", "preview_gains"]

G = 9.81


@dataclass(frozen=True)
class WalkingParameters:
    step_length: float = 0.04  # m, forward distance between successive footholds
    step_height: float = 0.015  # m, swing-foot clearance
    step_period: float = 0.6  # s per step (single + double support)
    double_support: float = 0.25  # fraction of a step with both feet down
    hip_height: float = 0.26  # m, hip joint centres above the ground (knees bent ~40 deg)
    zmp_offset: float = 0.015  # m, ZMP ahead of the ankle on the support foot (sole centre)
    zmp_lateral: float = 0.7  # lateral ZMP target as a fraction of the hip offset (1: under the ankle)
    settle_time: float = 1.0  # s standing still before the first step

    def __post_init__(self):
        for name in ("step_period", "hip_height"):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name} must be positive, got {getattr(self, name)!r}")
        if not 0.0 <= self.double_support < 1.0:
            raise ValueError(f"double_support must be in [0, 1), got {self.double_support!r}")
        if not (0.0 <= self.step_length <= 0.12 and 0.0 <= self.step_height <= 0.06):
            raise ValueError("step_length must be in [0, 0.12] m and step_height in [0, 0.06] m for this robot")

    @property
    def speed(self) -> float:
        return self.step_length / self.step_period


def preview_gains(dt: float, z_c: float, horizon: int, q: float = 1.0, r: float = 1e-6):
    """Kajita's preview controller for the cart-table: (A, B, C, G_I, G_x, G_p).

    ``u_k = -G_I sum(p - p_ref) - G_x x_k - sum_j G_p[j] p_ref[k + 1 + j]`` (jerk input).
    """
    a = np.array([[1, dt, dt**2 / 2], [0, 1, dt], [0, 0, 1]])
    b = np.array([[dt**3 / 6], [dt**2 / 2], [dt]])
    c = np.array([[1, 0, -z_c / G]])
    # augmented system with the integral of the ZMP error
    a1 = np.block([[np.eye(1), c @ a], [np.zeros((3, 1)), a]])
    b1 = np.vstack([c @ b, b])
    qm = np.diag([q, 0, 0, 0])
    p = solve_discrete_are(a1, b1, qm, np.array([[r]]))
    k = np.linalg.solve(r + b1.T @ p @ b1, b1.T @ p @ a1)
    ac = a1 - b1 @ k
    x = -ac.T @ p @ np.vstack([np.ones((1, 1)), np.zeros((3, 1))])
    gains = []
    for _ in range(horizon):
        gains.append(np.linalg.solve(r + b1.T @ p @ b1, b1.T @ x).item())
        x = ac.T @ x
    return a, b, c, float(k[0, 0]), k[0, 1:], np.array(gains)


class WalkingPattern:
    """A walk of ``steps`` steps (right foot first) from standing, sampled every ``dt`` seconds.

    Footholds: both feet start side by side at x = 0; each step puts the moving foot
    ``step_length`` ahead of the other; the last step brings the feet together again.
    """

    def __init__(self, kinematics, params: WalkingParameters = WalkingParameters(), steps: int = 30, dt: float = 0.01,
                 ankle_height: float = 0.035, preview_time: float = 1.6):  # fmt: skip
        self.kin, self.p, self.dt = kinematics, params, dt
        p, width = params, kinematics.hip_offset
        # nominal posture: feet under the hips, hips at hip_height; COM relative to the hip centre
        hip = kinematics.hip_offset
        stand = np.zeros(11)
        stand[1:6] = kinematics.leg_ik("left", [0.0, 0.0, ankle_height - p.hip_height])
        stand[6:11] = kinematics.leg_ik("right", [0.0, 0.0, ankle_height - p.hip_height])
        offset = kinematics.com(stand)  # torso frame: origin at the hip centre (waist axis)
        self.com_height = p.hip_height + offset[2]
        t_step, t_ds = p.step_period, p.step_period * p.double_support
        self.t = t = np.arange(0.0, p.settle_time + steps * t_step + 2.0, dt)
        n = len(t)
        ankles = {"left": np.zeros((n, 3)), "right": np.zeros((n, 3))}
        ankles["left"][:, 1], ankles["right"][:, 1] = width, -width
        zmp_ref = np.zeros((n, 2))
        support = np.zeros(n, dtype=int)  # 0 both feet, 1 left foot, 2 right foot
        x = {"left": 0.0, "right": 0.0}
        self.footholds = []
        for k in range(steps):
            mover, stance = ("right", "left") if k % 2 == 0 else ("left", "right")
            origin = x[mover]
            target = x[stance] + p.step_length if k < steps - 1 else x[stance]
            t0 = p.settle_time + k * t_step
            ds, ss, after = (t >= t0) & (t < t0 + t_ds), (t >= t0 + t_ds) & (t < t0 + t_step), t >= t0 + t_step
            i0 = np.searchsorted(t, t0)
            goal = np.array([x[stance] + p.zmp_offset, p.zmp_lateral * (width if stance == "left" else -width)])
            zmp_ref[ds] = zmp_ref[i0 - 1] + (goal - zmp_ref[i0 - 1]) * ((t[ds] - t0) / max(t_ds, 1e-9))[:, None]
            zmp_ref[ss | after] = goal
            support[ss] = 1 if stance == "left" else 2
            s = (t[ss] - t0 - t_ds) / (t_step - t_ds)
            ankles[mover][ss, 0] = origin + (target - origin) * (s - np.sin(2 * np.pi * s) / (2 * np.pi))  # cycloid
            ankles[mover][ss, 2] = p.step_height * 0.5 * (1 - np.cos(2 * np.pi * s))
            ankles[mover][after, 0] = target
            x[mover] = target
            self.footholds.append((float(t0), mover, float(origin), float(target)))
        # come to rest: ZMP back between the feet over one double-support time
        t_end = p.settle_time + steps * t_step
        i_end = np.searchsorted(t, t_end)
        rest = np.array([(x["left"] + x["right"]) / 2 + p.zmp_offset, 0.0])
        sel = t >= t_end
        zmp_ref[sel] = zmp_ref[i_end - 1] + (rest - zmp_ref[i_end - 1]) * np.clip((t[sel] - t_end) / max(t_ds, 1e-9), 0, 1)[:, None]
        # COM by preview control of the cart-table ZMP on each horizontal axis
        horizon = int(round(preview_time / dt))
        a, b, c, ki, kx, gp = preview_gains(dt, self.com_height, horizon)
        future = np.vstack([zmp_ref, np.repeat(zmp_ref[-1:], horizon + 1, axis=0)])
        com, zmp = np.zeros((n, 2)), np.zeros((n, 2))
        for axis in range(2):
            state, err = np.array([zmp_ref[0, axis], 0.0, 0.0]), 0.0
            for i in range(n):
                zmp[i, axis] = float(c[0] @ state)
                com[i, axis] = state[0]
                err += zmp[i, axis] - zmp_ref[i, axis]
                u = -ki * err - kx @ state - gp @ future[i + 1 : i + 1 + horizon, axis]
                state = a @ state + b[:, 0] * u
        self.zmp_ref, self.zmp, self.com, self.support = zmp_ref, zmp, com, support
        self.left_ankle = ankles["left"] + [0.0, 0.0, ankle_height]
        self.right_ankle = ankles["right"] + [0.0, 0.0, ankle_height]
        self.pelvis = np.column_stack([com[:, 0] - offset[0], com[:, 1] - offset[1], np.full(n, p.hip_height)])
        self.joints = np.zeros((n, 11))  # gaitgym.envs.biped.kinematics.JOINTS order, waist at 0
        self.joints[:, 1:6] = kinematics.leg_ik("left", self.left_ankle - (self.pelvis + [0.0, hip, 0.0]))
        self.joints[:, 6:11] = kinematics.leg_ik("right", self.right_ankle - (self.pelvis + [0.0, -hip, 0.0]))

    @property
    def duration(self) -> float:
        return float(self.t[-1])

    def at(self, t):
        """Joint references (..., 11) at times ``t`` (linear interpolation, held past the end)."""
        t = np.clip(np.asarray(t, dtype=float), self.t[0], self.t[-1] - 1e-12)
        i = np.clip((t / self.dt).astype(int), 0, len(self.t) - 2)
        w = ((t - self.t[i]) / self.dt)[..., None]
        return self.joints[i] * (1 - w) + self.joints[i + 1] * w

    def zmp_margin(self, half_length: float, half_width: float, sole_offset: float) -> np.ndarray:
        """Signed distance (m) of the planned ZMP inside the support polygon (positive inside):
        the support sole in single support, the convex hull of both soles in double support."""
        from scipy.spatial import ConvexHull

        margins = np.empty(len(self.t))
        corners = np.array([(sx * half_length + sole_offset, sy * half_width) for sx in (-1, 1) for sy in (-1, 1)])
        for i in range(len(self.t)):
            feet = [
                a
                for side, a in (("left", self.left_ankle[i]), ("right", self.right_ankle[i]))
                if self.support[i] != (2 if side == "left" else 1)
            ]
            hull = ConvexHull(np.vstack([corners + f[:2] for f in feet]))
            margins[i] = -np.max(hull.equations[:, :2] @ self.zmp[i] + hull.equations[:, 2])
        return margins
