"""Analytic model of the leg-prosthesis test robot (Richter et al., Appl. Math. Model. 39 (2015)).

``M(q) q'' + C(q, q') q' + B(q, q') + F_f(q') + Je^T Fe + g(q) = K u`` with q = [q1 hip height
(m), q2 thigh angle from the horizontal (rad), q3 knee angle (rad, flexion < 0)], as in the
MJCF (``assets/prosthesis/prosthesis_rig.xml``), whose compiled model supplies every parameter
(:meth:`RigParameters.from_model`).

Inertia (paper's appendix, with the corrections below), a2 = l2 + c2::

    D11 = m1 + m2 + m3
    D12 = m2 a2 cos q2 + m3 (l2 cos q2 + c3 cos(q2 + q3))
    D13 = m3 c3 cos(q2 + q3)
    D22 = I2z + m2 a2^2 + I3z + m3 (l2^2 + c3^2 + 2 l2 c3 cos q3)
    D23 = I3z + m3 (c3^2 + l2 c3 cos q3),     D33 = I3z + m3 c3^2
    M = D + diag(m0, i^2 Jm, 0)

Coriolis/centrifugal forces are the Christoffel-symbol form of this D (h = m3 l2 c3 sin q3)::

    (C q')1 = -(m2 a2 + m3 l2) sin q2 q2'^2 - m3 c3 sin(q2 + q3) (q2' + q3')^2
    (C q')2 = -h (2 q2' q3' + q3'^2),          (C q')3 = h q2'^2

Gravity (our frames: q1 up, angles from the horizontal, so the signs are positive)::

    g1 = g (m1 + m2 + m3),  g2 = g (m2 a2 cos q2 + m3 (l2 cos q2 + c3 cos(q2 + q3))),
    g3 = g m3 c3 cos(q2 + q3)

Knee damper (Rayleigh dissipation R = 1/2 b_k xd'^2 along the damper)::

    B3 = -b_k o_d^2 r_d^2 cos^2(q3) q3' / l_d^2,   l_d^2 = o_d^2 + r_d^2 - 2 o_d r_d sin q3

with ``b_k`` = 427.7 N s/m while the knee flexes (q3' < 0, the damper extends) and 2776.6 N s/m
while it extends.  The source gives the two values without saying which is which.  With the
able-bodied thigh profile the other assignment (stiff flexion) extends the knee too late: the foot
hits the belt in terminal swing (simulated; ``test_other_knee_settings_scuff_the_belt_in_swing``).
Free flexion with damped extension and the extension-assist spring extends it before heel strike.

Corrections and the one consistent actuator set (documented in the MJCF too):

* D12: the printed entry drops the m3 factor of the shank terms (a dimension error); restored.
* Ballscrew: the paper writes the reflected inertia as ``m0 = J_b / (gamma l)`` in one place and
  ``J / r^2`` in the free-fall equation.  Kinetic energy gives ``J / r^2`` with r = lead / 2 pi;
  the free-fall test ``(m + J/r^2) v' = m g - f`` uses J = 2.59e-4 kg m^2 (motor + screw), so
  m0 = 63.39 kg.  (``J_b/(gamma l)`` = 3.2 kg is not the inertia of anything.)  gamma = r / 0.84
  = 2.406e-3 m (the paper's 0.0024), f = 0.2 N m / gamma = 83.3 N, k1 = 482 N/V.
* Rotary stage: G2(s) = 1/(0.1 s + 0.65) rad/s per V with k2 = 15 N m/V means J = 1.5 kg m^2
  and b_r = 9.75 N m s; the reflected rotor i^2 Jm = 1.165 kg m^2 leaves J_o = 0.335 kg m^2 for
  the stage's output.  Sec. 4.4 counts it inside the link-2 inertia: I2z = J_o + J_r = 0.435 with
  the prosthesis part J_r = 0.105 (SolidWorks), so J_o = 0.33 -- the MJCF splits I2z so between
  the stage's output flange and the thigh link, and M22 holds it once (MuJoCo's M equals
  D(q) + diag(m0, i^2 Jm, 0) with Table 1's values; tested).  The stage alone then has
  J_o + i^2 Jm = 1.495 kg m^2, G2's 1.5 within 0.3 %.  The real worm drive is self-locking; like
  the paper's own model J q'' + b q' = k u + tau_d, the MJCF is back-drivable through b_r (an
  unpowered stage yields to the leg's weight at < 2.6 rad/s).
* Table 1's first row, "l_1 = 53.49 kg", is a mass, not a length; it matches none of the rig's
  masses (m1 = 21.29 kg) and is closest to the ballscrew's reflected inertia J / (gamma r) =
  53.39 kg -- the paper's "J_b / (gamma l)" with the lead radius r for l.  That expression mixes
  the friction lever gamma (= r / 0.84) into an inertia and is not what the free-fall experiment
  implies (``J / r^2`` = 63.39 kg, which fits the paper's fall within 1 %, tested): the row is not
  used.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

__all__ = ["JOINTS", "RigParameters", "RigModel"]

JOINTS = ("hip_slide", "thigh", "knee")
B_FLEXION, B_EXTENSION = 427.7, 2776.6  # N s/m along the damper (Table 1; which is which: see the docstring)


@dataclass(frozen=True)
class RigParameters:
    """Parameters of the analytic model (SI), read from the MJCF by :meth:`from_model`."""

    m1: float  # carriage + rotary stage (moving with q1 only), kg
    m2: float  # thigh link, kg
    m3: float  # shank + foot, kg
    l2: float  # hip to knee, m
    c2: float  # thigh COM from the knee along the thigh (negative: towards the hip), m
    c3: float  # shank COM from the knee, m
    l3: float  # knee to foot tip, m
    i2z: float  # link-2 inertia about its COM (hinge axis), the stage output J_o included (Sec. 4.4), kg m^2
    i3z: float  # shank inertia about its COM, kg m^2
    m0: float  # ballscrew reflected inertia (armature of q1), kg
    i2jm: float  # worm reflected rotor inertia (armature of q2), kg m^2
    friction: float  # Coulomb friction of the slide, N
    b_slide: float  # viscous friction of the slide, N s/m
    b_rotary: float  # viscous friction of the rotary stage, N m s
    k1: float  # N/V
    k2: float  # N m/V
    o_d: float  # damper offset on the thigh, m
    r_d: float  # damper attachment on the shank, m
    b_flexion: float = B_FLEXION
    b_extension: float = B_EXTENSION
    gravity: float = 9.81

    @classmethod
    def from_model(cls, model: mujoco.MjModel, b_flexion: float = B_FLEXION, b_extension: float = B_EXTENSION) -> RigParameters:
        """``b_flexion``/``b_extension``: the damper's coefficients (N s/m) by knee direction."""

        def body(name):
            return model.body(name)

        def require(cond, what):
            if not cond:
                raise ValueError(f"prosthesis MJCF does not match the analytic model: {what}")

        for j, axis in (("hip_slide", (0, 0, 1)), ("thigh", (0, -1, 0)), ("knee", (0, -1, 0))):
            require(np.allclose(model.jnt_axis[model.joint(j).id], axis), f"joint {j} axis must be {axis}")
        thigh, shank, foot = body("thigh_link"), body("shank"), body("foot")
        require(np.allclose(thigh.pos, 0) and np.allclose(shank.pos[1:], 0), "thigh and shank frames must lie on the thigh axis")
        l2 = float(shank.pos[0])
        # shank and the welded foot are one rigid link: combined mass, COM and inertia
        parts = [(model.body_mass[shank.id], model.body_ipos[shank.id][0], model.body_inertia[shank.id][1]),
                 (model.body_mass[foot.id], foot.pos[0] + model.body_ipos[foot.id][0], model.body_inertia[foot.id][1])]  # fmt: skip
        m3 = float(sum(m for m, _, _ in parts))
        c3 = float(sum(m * x for m, x, _ in parts) / m3)
        i3z = float(sum(i + m * (x - c3) ** 2 for m, x, i in parts))
        tip = model.geom("foot_blade")
        dof = {j: model.joint(j).dofadr[0] for j in JOINTS}
        damper_thigh, damper_shank = model.site("damper_thigh"), model.site("damper_shank")
        kv = -model.actuator_gainprm[model.actuator("knee_damper").id][2]  # damper actuator: gain = -kv * velocity
        require(max(b_flexion, b_extension) <= kv + 1e-9, f"damper coefficients must not exceed the damper actuator's kv = {kv}")
        return cls(
            m1=float(model.body_mass[body("carriage").id] + model.body_mass[body("rotary_flange").id]),
            m2=float(model.body_mass[thigh.id]),
            m3=m3,
            l2=l2,
            c2=float(model.body_ipos[thigh.id][0] - l2),
            c3=c3,
            l3=float(foot.pos[0] + model.geom_pos[tip.id][0] + model.geom_size[tip.id][0]),
            # I2z = J_o + J_r: the stage's output flange (on the hinge axis) and the thigh link
            i2z=float(model.body_inertia[thigh.id][1] + model.body_inertia[body("rotary_flange").id][1]),
            i3z=i3z,
            m0=float(model.dof_armature[dof["hip_slide"]]),
            i2jm=float(model.dof_armature[dof["thigh"]]),
            friction=float(model.dof_frictionloss[dof["hip_slide"]]),
            b_slide=float(model.dof_damping[dof["hip_slide"]]),
            b_rotary=float(model.dof_damping[dof["thigh"]]),
            k1=float(model.actuator_gear[model.actuator("hip_motor").id][0]),
            k2=float(model.actuator_gear[model.actuator("thigh_motor").id][0]),
            o_d=float(model.site_pos[damper_thigh.id][2]),
            r_d=float(model.site_pos[damper_shank.id][0]),
            b_flexion=b_flexion,
            b_extension=b_extension,
            gravity=float(-model.opt.gravity[2]),
        )


@dataclass(frozen=True)
class RigModel:
    """Closed-form M, C q', g, damper and friction forces; all functions batch over leading axes."""

    p: RigParameters

    @classmethod
    def from_model(cls, model: mujoco.MjModel, **damping) -> RigModel:
        return cls(RigParameters.from_model(model, **damping))

    def inertia(self, q, with_actuators: bool = True) -> np.ndarray:
        """D(q), or M(q) = D + diag(m0, i^2 Jm, 0) with the drives (..., 3, 3)."""
        p = self.p
        q = np.asarray(q, dtype=float)
        q2, q3 = q[..., 1], q[..., 2]
        a2 = p.l2 + p.c2
        c2, c23, cq3 = np.cos(q2), np.cos(q2 + q3), np.cos(q3)
        d = np.zeros(q.shape[:-1] + (3, 3))
        d[..., 0, 0] = p.m1 + p.m2 + p.m3
        d[..., 0, 1] = d[..., 1, 0] = p.m2 * a2 * c2 + p.m3 * (p.l2 * c2 + p.c3 * c23)
        d[..., 0, 2] = d[..., 2, 0] = p.m3 * p.c3 * c23
        d[..., 1, 1] = p.i2z + p.m2 * a2**2 + p.i3z + p.m3 * (p.l2**2 + p.c3**2 + 2 * p.l2 * p.c3 * cq3)
        d[..., 1, 2] = d[..., 2, 1] = p.i3z + p.m3 * (p.c3**2 + p.l2 * p.c3 * cq3)
        d[..., 2, 2] = p.i3z + p.m3 * p.c3**2
        if with_actuators:
            d[..., 0, 0] += p.m0
            d[..., 1, 1] += p.i2jm
        return d

    def coriolis(self, q, qd) -> np.ndarray:
        """C(q, q') q' (..., 3)."""
        p = self.p
        q, qd = np.asarray(q, dtype=float), np.asarray(qd, dtype=float)
        q2, q3 = q[..., 1], q[..., 2]
        w2, w3 = qd[..., 1], qd[..., 2]
        h = p.m3 * p.l2 * p.c3 * np.sin(q3)
        first = -(p.m2 * (p.l2 + p.c2) + p.m3 * p.l2) * np.sin(q2) * w2**2 - p.m3 * p.c3 * np.sin(q2 + q3) * (w2 + w3) ** 2
        return np.stack([first, -h * (2 * w2 * w3 + w3**2), h * w2**2], -1)

    def gravity(self, q) -> np.ndarray:
        """g(q) = dU/dq (..., 3)."""
        p = self.p
        q = np.asarray(q, dtype=float)
        c2, c23 = np.cos(q[..., 1]), np.cos(q[..., 1] + q[..., 2])
        g = p.gravity
        g1 = np.full(q.shape[:-1], g * (p.m1 + p.m2 + p.m3))
        g2 = g * (p.m2 * (p.l2 + p.c2) * c2 + p.m3 * (p.l2 * c2 + p.c3 * c23))
        return np.stack([g1, g2, g * p.m3 * p.c3 * c23], -1)

    def damper_length(self, q3):
        p = self.p
        return np.sqrt(p.o_d**2 + p.r_d**2 - 2 * p.o_d * p.r_d * np.sin(q3))

    def damper_coefficient(self, q3_rate):
        """b_k (N s/m): the flexion value while the knee flexes (q3' < 0), else the extension value."""
        return np.where(np.asarray(q3_rate) < 0, self.p.b_flexion, self.p.b_extension)

    def damper_torque(self, q3, q3_rate):
        """B3 as a generalized force on q3 (N m): -b_k o_d^2 r_d^2 cos^2(q3) q3' / l_d^2."""
        p = self.p
        return -self.damper_coefficient(q3_rate) * (p.o_d * p.r_d * np.cos(q3)) ** 2 * np.asarray(q3_rate) / self.damper_length(q3) ** 2

    def knee_foot(self, q, offset: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
        """Knee and foot-tip positions (x forward, z up) relative to the hip axis, (..., 2) each.

        ``offset``: the foot's distance off the shank axis, positive anterior at a vertical shank.
        """
        p = self.p
        q = np.asarray(q, dtype=float)
        q2, q23 = q[..., 1], q[..., 1] + q[..., 2]
        knee = np.stack([p.l2 * np.cos(q2), p.l2 * np.sin(q2)], -1)
        along = np.stack([np.cos(q23), np.sin(q23)], -1)
        across = np.stack([-np.sin(q23), np.cos(q23)], -1)
        return knee, knee + p.l3 * along + offset * across

    def no_slip_knee(self, q2, foot_x, offset: float = 0.0) -> np.ndarray:
        """Knee angle q3 (rad) that puts the foot tip at ``foot_x`` (m, forward of the hip axis).

        In stance the belt holds the foot (no slip) while the stage sets q2: the passive knee is
        what the constraint leaves free.  Solves ``l2 cos q2 + l3 cos q23 - offset sin q23 =
        foot_x`` on the branch with the shank below the knee; NaN where the foot is out of reach.
        """
        p = self.p
        q2 = np.asarray(q2, dtype=float)
        reach = np.hypot(p.l3, offset)
        cosine = (np.asarray(foot_x) - p.l2 * np.cos(q2)) / reach
        with np.errstate(invalid="ignore"):
            q23 = -np.arccos(np.where(np.abs(cosine) <= 1.0, cosine, np.nan)) - np.arctan2(offset, p.l3)
        return q23 - q2

    def bias(self, q, qd) -> np.ndarray:
        """C q' + g, the velocity-product and gravity forces (MuJoCo's qfrc_bias)."""
        return self.coriolis(q, qd) + self.gravity(q)
