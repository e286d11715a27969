"""Analytic kinematics and dynamics of the UP+R+S 2-DOF spherical parallel ankle.

Implements the dissertation's model of the three-branch ankle (curved arc + sliding rod +
central ball joint) for the geometry of ``assets/ankle/ankle.xml``; every parameter is read from
the compiled ``MjModel`` (:meth:`AnkleGeometry.from_model`, :meth:`AnkleDynamics.from_model`).

Conventions (as in the MJCF): fixed frame OXYZ at the ball-joint centre O, X backwards along the
arc's input axis, Z up; foot-plate orientation ``R = Rot(x, theta_x) Rot(y, theta_y)``
(``theta_y > 0`` dorsiflexion).  Actuator space ``q = [alpha, l]``: arc angle and height of the
upper universal-joint centre S = (r2, 0, l) on the slider line.  The rod's lower joint centre is
P = R (r, 0, 0); the rod keeps |S - P| = L.

MJCF representation: the tree ``world -> arc (hinge X) -> foot plate (hinge Y)`` is the arc branch;
the sliding rod is ``world -> slider -> upper cross (u1) -> upper rod (u2) -> lower rod (u3) ->
lower cross half (w2)``, closed by a weld to the other cross half ``plate -> (w1)``: 8 joints minus
6 independent weld rows = 2 DOF.  The central ball joint has no element of its own: the arc chain
already fixes the plate at O, so its three translational constraints are exactly the source's
three redundant ones (modified Kutzbach-Grubler count M = 2); repeating them would make the
constraint Jacobian rank deficient.

Kinematics (derived here; the source's printed IK/FK are garbled, its FK is not even
dimensionally consistent -- the structure is kept):

* decoupling ``alpha = theta_x``;
* IK ``l = P_z + sqrt(L^2 - (P_x - r2)^2 - P_y^2)``;
* FK ``theta_y = asin((L^2 - r^2 - r2^2 - l^2) / rho) + atan2(r2, l cos theta_x)`` with
  ``rho = 2 r sqrt(l^2 cos^2 theta_x + r2^2)`` (the source's ``asin(.) - atan(.)`` form);
* velocity mapping ``A theta_dot = B q_dot``, ``J = A^-1 B`` (``J = d theta / d q``);
  actuator forces ``tau_q = J^T tau_theta``;
* branch angles u1, u2 (upper universal joint, about X then the rotated Y), u3 (rod revolute
  about the rod axis) and the two hinges w2, w1 of the lower universal joint, in closed form.

Full dynamics (source: Lagrangian of platform, arc, slider, upper and lower rod): here every body
of the MJCF (including the universal-joint crosses) contributes
``M = sum m Jv^T Jv + Jw^T I Jw`` with body Jacobians from the loop-closure velocity equations,
plus the drives' reflected inertia (joint armature) and friction (joint damping).  Gravity is
``G = dU/dtheta``; Coriolis/centrifugal forces use the Christoffel symbols of ``M`` whose partial
derivatives are central differences (step 1e-6 rad; truncation error ~1e-12 relative).

Simplified dynamics (source): ``sin u = u, cos u = 1`` for u1, u2, ``u3 = 0`` and
``l = L - r cos(theta_x) sin(theta_y)`` (exact only for r2 = r, which the MJCF uses): the rods
translate with the slider, platform and arc are exact rigid bodies about O, so ``M``, ``C`` and
``G`` are closed-form.  ``exact_slider`` maps it with the exact Jacobian instead, and
``rod_rotation`` (the source's reading) also tilts the rods by their small branch angles.  Their
errors against the full model and speed-ups are measured by ``benchmarks/ankle_dynamics.py``.

Global performance index ``eta_v`` = mean of ``1/cond(J)`` over the workspace.  ``J`` mixes
rad/rad and rad/m entries, so ``cond(J)`` depends on the length unit; the source's trend
(``eta_v`` falls as r grows from 4 to 8 cm) holds when lengths are expressed in centimetres,
which the source's tables use, so that is the default ``length_unit``.  (In metres the trend
reverses: the index is not unit-invariant; see the test.)  The values do not reproduce the
source's Table 3: 3.5-32 % above it, the gap growing with r -- its index falls as r^-1.35, while
cond(J) = r (cm) at the neutral pose for any slider offset and rod length, so its Jacobian or
normalization differs from this one in a way its printed values do not reveal (tested).

All functions accept a leading batch shape: ``theta`` (..., 2) -> (..., ...).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import cached_property

import mujoco
import numpy as np

from gaitgym.envs.core.kernels import kernel

__all__ = [
    "AnkleDynamics",
    "AnkleGeometry",
    "JOINTS",
    "performance_index",
    "rot_x",
    "rot_y",
    "rot_z",
]

# Joint names of the MJCF in the order of ``AnkleGeometry.joint_coordinates``.
JOINTS = (
    "arc_rotation",  # alpha = theta_x
    "plate_pitch",  # theta_y
    "plate_cross_w1",  # lower universal joint, plate side, about the plate's X
    "slider",  # l
    "rod_upper_u1",  # u1
    "rod_upper_u2",  # u2
    "rod_spin",  # u3
    "rod_lower_w2",  # lower universal joint, rod side, about the rod's Y
)
WORKSPACE = np.deg2rad(25.0)  # |theta_x|, |theta_y| <= 25 deg (source)
_EX, _EY, _EZ = np.eye(3)


def rot_x(a):
    a = np.asarray(a, dtype=float)
    c, s, o, z = np.cos(a), np.sin(a), np.ones_like(a), np.zeros_like(a)
    return np.stack([np.stack([o, z, z], -1), np.stack([z, c, -s], -1), np.stack([z, s, c], -1)], -2)


def rot_y(a):
    a = np.asarray(a, dtype=float)
    c, s, o, z = np.cos(a), np.sin(a), np.ones_like(a), np.zeros_like(a)
    return np.stack([np.stack([c, z, s], -1), np.stack([z, o, z], -1), np.stack([-s, z, c], -1)], -2)


def rot_z(a):
    a = np.asarray(a, dtype=float)
    c, s, o, z = np.cos(a), np.sin(a), np.ones_like(a), np.zeros_like(a)
    return np.stack([np.stack([c, -s, z], -1), np.stack([s, c, z], -1), np.stack([z, z, o], -1)], -2)


def _mv(m, v):
    return np.einsum("...ij,...j->...i", m, v)


def _require(cond, what):
    if not cond:
        raise ValueError(f"ankle MJCF does not match the analytic model: {what}")


@dataclass(frozen=True)
class AnkleGeometry:
    """Geometry of the sliding-rod branch (m).

    ``platform_radius`` r: P = (r, 0, 0) in the plate frame; ``slider_offset`` r2: slider line
    x = r2, y = 0; ``rod_length`` L = |S - P|; ``upper_rod_length``: S to the rod revolute.
    """

    platform_radius: float = 0.06
    slider_offset: float = 0.06
    rod_length: float = 0.11
    upper_rod_length: float = 0.055

    def __post_init__(self):
        for name in ("platform_radius", "slider_offset", "rod_length", "upper_rod_length"):
            if not np.isfinite(getattr(self, name)) or getattr(self, name) <= 0:
                raise ValueError(f"{name} must be a positive length in metres, got {getattr(self, name)!r}")
        if self.upper_rod_length >= self.rod_length:
            raise ValueError("upper_rod_length must be shorter than rod_length")

    @classmethod
    def from_model(cls, model: mujoco.MjModel) -> AnkleGeometry:
        """Read r, r2 and L from the compiled MJCF and check its structure matches this model."""

        def body(name):
            return model.body(name)

        def joint(name):
            j = model.joint(name)
            _require(abs(model.jnt_pos[j.id]).max() < 1e-12, f"joint {name} must sit at its body origin")
            return j

        axes = {
            "arc_rotation": _EX, "plate_pitch": _EY, "plate_cross_w1": _EX, "slider": _EZ,
            "rod_upper_u1": _EX, "rod_upper_u2": _EY, "rod_spin": _EZ, "rod_lower_w2": _EY,
        }  # fmt: skip
        for name, axis in axes.items():
            _require(np.allclose(model.jnt_axis[joint(name).id], axis), f"joint {name} axis must be {axis}")
        for name in ("arc", "foot_plate"):
            _require(np.allclose(body(name).pos, 0.0), f"body {name} must sit at O")
        for name in ("arc", "foot_plate", "plate_cross", "slider", "rod_upper_cross", "rod_upper", "rod_lower", "rod_lower_cross"):
            _require(np.allclose(body(name).quat, [1, 0, 0, 0]), f"body {name} must not be rotated")
        p = body("plate_cross").pos
        _require(abs(p[1]) < 1e-12 and abs(p[2]) < 1e-12, "plate_cross must lie on the plate's X axis")
        s = body("slider").pos
        slider = model.joint("slider")
        _require(abs(s[1]) < 1e-12 and abs(s[2] - model.qpos0[slider.qposadr[0]]) < 1e-12,
                 "slider body height must equal its joint reference (qpos = l)")  # fmt: skip
        _require(np.allclose(body("rod_upper_cross").pos, 0) and np.allclose(body("rod_upper").pos, 0),
                 "the upper universal joint must sit at the slider origin S")  # fmt: skip
        lower, cross = body("rod_lower").pos, body("rod_lower_cross").pos
        _require(np.allclose(lower[:2], 0) and np.allclose(cross[:2], 0), "rod bodies must lie on the rod axis")
        return cls(float(p[0]), float(s[0]), float(-lower[2] - cross[2]), float(-lower[2]))

    # -- position kinematics ------------------------------------------------------------------
    def rod_anchor(self, theta) -> np.ndarray:
        """P, the plate-side rod joint centre in OXYZ (..., 3)."""
        return self._frames(theta)["p"]

    def slider_position(self, theta) -> np.ndarray:
        """Inverse kinematics: slider height l (m) for ankle angles theta (rad)."""
        return self._frames(theta)["l"]

    def inverse(self, theta) -> np.ndarray:
        """Actuator coordinates q = [alpha, l] for theta."""
        theta = np.asarray(theta, dtype=float)
        return np.stack([theta[..., 0], self.slider_position(theta)], -1)

    def forward(self, q) -> np.ndarray:
        """Forward kinematics: theta = [theta_x, theta_y] for q = [alpha, l] (closed form)."""
        q = np.asarray(q, dtype=float)
        alpha, l = q[..., 0], q[..., 1]
        r, r2, length = self.platform_radius, self.slider_offset, self.rod_length
        a = l * np.cos(alpha)
        rho = 2.0 * r * np.sqrt(a**2 + r2**2)
        arg = (length**2 - r**2 - r2**2 - l**2) / rho
        if np.any(np.abs(arg) > 1):
            raise ValueError(f"slider position outside the reachable range for alpha: asin argument {arg}")
        return np.stack([alpha, np.arcsin(arg) + np.arctan2(r2, a)], -1)

    def _frames(self, theta, with_jacobian: bool = False):
        """Rotations and points of the loop at theta: dict of arrays (compiled, :func:`_loop_closure`),
        with the joint Jacobian (..., 8, 2) as ``"jacobian"`` where asked for."""
        theta = np.asarray(theta, dtype=float)
        lead = theta.shape[:-1]
        rows = np.ascontiguousarray(theta.reshape(-1, 2))
        rotations, points, angles = np.empty((len(rows), 5, 3, 3)), np.empty((len(rows), 2, 3)), np.empty((len(rows), 6))
        jacobian = np.empty((len(rows) if with_jacobian else 0, 8, 2))
        _loop_closure(rows, self.platform_radius, self.slider_offset, self.rod_length, rotations, points, angles, jacobian)
        f = {name: rotations[:, k].reshape(lead + (3, 3)) for k, name in enumerate(_ROTATIONS)}
        f.update({name: points[:, k].reshape(lead + (3,)) for k, name in enumerate(("p", "s"))})
        f.update({name: angles[:, k].reshape(lead) for k, name in enumerate(_ANGLES)})
        f.update(theta=theta)
        if with_jacobian:
            f["jacobian"] = jacobian.reshape(lead + (8, 2))
        return f

    def branch_angles(self, theta) -> np.ndarray:
        """u1, u2 (upper universal joint) and u3 (rod revolute), rad, (..., 3)."""
        f = self._frames(theta)
        return np.stack([f["u1"], f["u2"], f["u3"]], -1)

    def joint_coordinates(self, theta) -> np.ndarray:
        """All MJCF joint coordinates (order :data:`JOINTS`) of the closed loop at theta."""
        return self.frame_coordinates(self._frames(theta))

    @staticmethod
    def frame_coordinates(f) -> np.ndarray:
        """:meth:`joint_coordinates` from the loop's frames (:meth:`joint_jacobian` returns them)."""
        th = f["theta"]
        return np.stack([th[..., 0], th[..., 1], f["w1"], f["l"], f["u1"], f["u2"], f["u3"], f["w2"]], -1)

    # -- velocity kinematics ------------------------------------------------------------------
    def velocity_matrices(self, theta):
        """A, B of the velocity mapping ``A theta_dot = B q_dot`` (source's structure)."""
        f = self._frames(theta)
        d = f["s"] - f["p"]
        dp = self._plate_point_jacobian(f, f["p"])  # (..., 3, 2)
        g_theta = -2.0 * np.einsum("...i,...ik->...k", d, dp)
        g_l = 2.0 * d[..., 2]
        shape = g_l.shape
        a = np.zeros(shape + (2, 2))
        b = np.zeros(shape + (2, 2))
        a[..., 0, 0] = 1.0
        a[..., 1, :] = g_theta
        b[..., 0, 0] = 1.0
        b[..., 1, 1] = -g_l
        return a, b

    def jacobian(self, theta) -> np.ndarray:
        """J = A^-1 B = d theta / d q (..., 2, 2)."""
        a, b = self.velocity_matrices(theta)
        return np.linalg.solve(a, b)

    def inverse_jacobian(self, theta) -> np.ndarray:
        """d q / d theta = B^-1 A."""
        a, b = self.velocity_matrices(theta)
        return np.linalg.solve(b, a)

    @staticmethod
    def _plate_point_jacobian(f, point):
        """d point / d theta for a point fixed in the plate (..., 3, 2)."""
        ax0 = np.broadcast_to(_EX, point.shape)
        ax1 = f["rx"][..., :, 1]
        return np.stack([np.cross(ax0, point), np.cross(ax1, point)], -1)

    def joint_jacobian(self, theta):
        """d(joint coordinates)/d theta (..., 8, 2) from the loop-closure velocity equations.

        Translation at P: ``e_z l' + (e_x x d) u1' + (a2 x d) u2' = omega_plate x P``;
        rotation of the lower cross: ``R_u e_z u3' + R_l e_y w2' - R_p e_x w1' = omega_plate - omega_rod``.
        """
        f = self._frames(theta, with_jacobian=True)
        return f["jacobian"], f


# -- the loop's kinematics, compiled (envs/core/kernels.py): one theta per row --------------------
_ROTATIONS = ("rx", "rp", "ruc", "ru", "rl")  # Rot(x, theta_x); plate; upper cross Rot(x, u1); upper rod; lower rod
_ANGLES = ("l", "u1", "u2", "u3", "w1", "w2")


# Written element by element on scalars (no array temporaries, no LAPACK): Numba compiles these in
# about a second, where array expressions and np.linalg.solve took ~15 s on a first run.


@kernel(inline=True)
def _rot_xy(out, a, b):
    """``out`` (3, 3) = Rot(x, a) Rot(y, b)."""
    ca, sa, cb, sb = np.cos(a), np.sin(a), np.cos(b), np.sin(b)
    out[0, 0], out[0, 1], out[0, 2] = cb, 0.0, sb
    out[1, 0], out[1, 1], out[1, 2] = sa * sb, ca, -sa * cb
    out[2, 0], out[2, 1], out[2, 2] = -ca * sb, sa, ca * cb


@kernel(inline=True)
def _rot_x(out, a):
    """``out`` (3, 3) = Rot(x, a)."""
    c, s = np.cos(a), np.sin(a)
    out[0, 0], out[0, 1], out[0, 2] = 1.0, 0.0, 0.0
    out[1, 0], out[1, 1], out[1, 2] = 0.0, c, -s
    out[2, 0], out[2, 1], out[2, 2] = 0.0, s, c


@kernel(inline=True)
def _column_dot(a, i, b, j):
    """Column ``i`` of ``a`` dotted with column ``j`` of ``b`` (both (3, 3)): ``(a^T b)[i, j]``."""
    return a[0, i] * b[0, j] + a[1, i] * b[1, j] + a[2, i] * b[2, j]


@kernel(inner=True)
def _cross(ax, ay, az, bx, by, bz):
    return ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx


@kernel(inner=True)
def _solve3(c0x, c0y, c0z, c1x, c1y, c1z, c2x, c2y, c2z, bx, by, bz):
    """x of ``[c0 c1 c2] x = b`` for a 3x3 system given by its columns (Cramer's rule through cross
    products; the loop's systems are well conditioned away from the workspace's singular edges,
    where the error is ~cond * 1e-16 as for LU)."""
    nx, ny, nz = _cross(c1x, c1y, c1z, c2x, c2y, c2z)
    det = c0x * nx + c0y * ny + c0z * nz
    ux, uy, uz = _cross(bx, by, bz, c2x, c2y, c2z)
    wx, wy, wz = _cross(c1x, c1y, c1z, bx, by, bz)
    return ((bx * nx + by * ny + bz * nz) / det, (c0x * ux + c0y * uy + c0z * uz) / det,
            (c0x * wx + c0y * wy + c0z * wz) / det)  # fmt: skip


@kernel
def _loop_closure(theta, r, r2, length, rotations, points, angles, jacobian):
    """Closed-form loop closure per row of theta (N, 2): rotations (N, 5, 3, 3) in _ROTATIONS order,
    points P and S (N, 2, 3), angles (N, 6) in _ANGLES order (module docstring, "Kinematics"); and
    where ``jacobian`` has the N rows (not 0), d(joint coordinates)/d theta (N, 8, 2) from the
    loop-closure velocity equations (AnkleGeometry.joint_jacobian).  One kernel for both: a first
    run compiles it once."""
    for k in range(theta.shape[0]):
        rx, rp, ruc, ru, rl = rotations[k, 0], rotations[k, 1], rotations[k, 2], rotations[k, 3], rotations[k, 4]
        _rot_x(rx, theta[k, 0])
        _rot_xy(rp, theta[k, 0], theta[k, 1])
        px, py, pz = rp[0, 0] * r, rp[1, 0] * r, rp[2, 0] * r  # P = R (r, 0, 0)
        l = pz + np.sqrt(length**2 - ((px - r2) ** 2 + py**2))  # IK
        nx, ny, nz = (px - r2) / length, py / length, (pz - l) / length  # the rod's axis, S to P
        u2, u1 = np.arcsin(-nx), np.arctan2(ny, -nz)
        _rot_x(ruc, u1)
        _rot_xy(ru, u1, u2)
        u3 = np.arctan2(_column_dot(ru, 1, rp, 0), _column_dot(ru, 0, rp, 0))  # the plate's X axis in the upper-rod frame
        c3, s3 = np.cos(u3), np.sin(u3)
        for i in range(3):  # rl = ru Rot(z, u3)
            rl[i, 0] = ru[i, 0] * c3 + ru[i, 1] * s3
            rl[i, 1] = ru[i, 1] * c3 - ru[i, 0] * s3
            rl[i, 2] = ru[i, 2]
        # rl^T rp = Rot(y, w2) Rot(x, -w1)
        w2 = np.arctan2(-_column_dot(rl, 2, rp, 0), _column_dot(rl, 0, rp, 0))
        w1 = np.arctan2(_column_dot(rl, 1, rp, 2), _column_dot(rl, 1, rp, 1))
        points[k, 0, 0], points[k, 0, 1], points[k, 0, 2] = px, py, pz
        points[k, 1, 0], points[k, 1, 1], points[k, 1, 2] = r2, 0.0, l
        angles[k, 0], angles[k, 1], angles[k, 2], angles[k, 3], angles[k, 4], angles[k, 5] = l, u1, u2, u3, w1, w2
        if jacobian.shape[0] == 0:
            continue
        dx, dy, dz = px - r2, py, pz - l  # d = P - S
        a2x, a2y, a2z = ruc[0, 1], ruc[1, 1], ruc[2, 1]  # the upper cross's second axis
        ayx, ayy, ayz = rx[0, 1], rx[1, 1], rx[2, 1]  # the plate's pitch axis
        # translation at P: e_z l' + (e_x x d) u1' + (a2 x d) u2' = omega_p x P, omega_p = e_x, a_y per unit theta rate
        t1x, t1y, t1z = _cross(1.0, 0.0, 0.0, dx, dy, dz)
        t2x, t2y, t2z = _cross(a2x, a2y, a2z, dx, dy, dz)
        for j in range(2):
            wx, wy, wz = (1.0, 0.0, 0.0) if j == 0 else (ayx, ayy, ayz)
            vx, vy, vz = _cross(wx, wy, wz, px, py, pz)
            dl, du1, du2 = _solve3(0.0, 0.0, 1.0, t1x, t1y, t1z, t2x, t2y, t2z, vx, vy, vz)
            # the lower cross's rotation: R_u e_z u3' + R_l e_y w2' - R_p e_x w1' = omega_p - omega_rod
            ox, oy, oz = wx - (du1 + a2x * du2), wy - a2y * du2, wz - a2z * du2
            du3, dw2, dw1 = _solve3(ru[0, 2], ru[1, 2], ru[2, 2], rl[0, 1], rl[1, 1], rl[2, 1], -rp[0, 0], -rp[1, 0], -rp[2, 0],
                                    ox, oy, oz)  # fmt: skip
            jacobian[k, 0, j], jacobian[k, 1, j] = 1.0 if j == 0 else 0.0, 0.0 if j == 0 else 1.0
            jacobian[k, 2, j], jacobian[k, 3, j], jacobian[k, 4, j] = dw1, dl, du1
            jacobian[k, 5, j], jacobian[k, 6, j], jacobian[k, 7, j] = du2, du3, dw2


def _inertia_about(mass, com, inertia_world):
    """Inertia of a body about the origin (parallel axis), (..., 3, 3)."""
    c2 = np.einsum("...i,...i->...", com, com)
    return inertia_world + mass * (c2[..., None, None] * np.eye(3) - np.einsum("...i,...j->...ij", com, com))


@dataclass(frozen=True)
class AnkleDynamics:
    """Lagrangian dynamics ``tau_q = J^T [M theta'' + C theta' + G + D theta' - tau_load]``.

    Body parameters (mass, centre of mass and principal inertia in the body frame), joint
    armature and damping come from the compiled model.
    """

    geometry: AnkleGeometry
    masses: dict
    coms: dict
    inertias: dict  # body-frame inertia tensors about the centre of mass
    armature: np.ndarray  # per joint in JOINTS order
    damping: np.ndarray
    gravity: float = 9.81

    BODIES = ("arc", "foot_plate", "plate_cross", "slider", "rod_upper_cross", "rod_upper", "rod_lower", "rod_lower_cross")

    @classmethod
    def from_model(cls, model: mujoco.MjModel) -> AnkleDynamics:
        masses, coms, inertias = {}, {}, {}
        for name in cls.BODIES:
            b = model.body(name)
            rot = np.zeros(9)
            mujoco.mju_quat2Mat(rot, model.body_iquat[b.id])
            rot = rot.reshape(3, 3)
            masses[name] = float(model.body_mass[b.id])
            coms[name] = model.body_ipos[b.id].copy()
            inertias[name] = rot @ np.diag(model.body_inertia[b.id]) @ rot.T
        dofs = [model.joint(j).dofadr[0] for j in JOINTS]
        g = model.opt.gravity
        _require(np.allclose(g[:2], 0) and g[2] < 0, "gravity must point along -Z")
        return cls(AnkleGeometry.from_model(model), masses, coms, inertias,
                   model.dof_armature[dofs].copy(), model.dof_damping[dofs].copy(), float(-g[2]))  # fmt: skip

    def with_geometry(self, **changes) -> AnkleDynamics:
        return replace(self, geometry=replace(self.geometry, **changes))

    # -- full model ---------------------------------------------------------------------------
    def _body_jacobians(self, theta):
        """Per body: (mass, COM position, world inertia, Jv (...,3,2), Jw (...,3,2))."""
        g = self.geometry
        jq, f = g.joint_jacobian(theta)
        shape = f["l"].shape
        ex = np.broadcast_to(_EX, shape + (3,))
        ez = np.broadcast_to(_EZ, shape + (3,))
        col = lambda i: jq[..., i, :][..., None, :]  # noqa: E731  (..., 1, 2)
        w_arc = ex[..., :, None] * col(0)
        w_plate = w_arc + f["rx"][..., :, 1][..., :, None] * col(1)
        w_pc = w_plate + f["rp"][..., :, 0][..., :, None] * col(2)
        w_uc = ex[..., :, None] * col(4)
        w_rod = w_uc + f["ruc"][..., :, 1][..., :, None] * col(5)
        w_lower = w_rod + f["ru"][..., :, 2][..., :, None] * col(6)
        w_lc = w_lower + f["rl"][..., :, 1][..., :, None] * col(7)
        v_s = ez[..., :, None] * col(3)
        cross = lambda w, r: np.cross(w, r[..., :, None], axis=-2)  # noqa: E731  omega x r, (...,3,2)
        r_pc, r_lc = f["rp"] @ rot_x(f["w1"]), f["rl"] @ rot_y(f["w2"])
        lower_origin = f["s"] + _mv(f["ru"], np.broadcast_to([0, 0, -g.upper_rod_length], shape + (3,)))
        frames = {  # body: (rotation, origin, origin velocity Jacobian, angular Jacobian)
            "arc": (f["rx"], np.zeros(shape + (3,)), np.zeros(shape + (3, 2)), w_arc),
            "foot_plate": (f["rp"], np.zeros(shape + (3,)), np.zeros(shape + (3, 2)), w_plate),
            "plate_cross": (r_pc, f["p"], cross(w_plate, f["p"]), w_pc),
            "slider": (np.broadcast_to(np.eye(3), shape + (3, 3)), f["s"], v_s, np.zeros(shape + (3, 2))),
            "rod_upper_cross": (f["ruc"], f["s"], v_s, w_uc),
            "rod_upper": (f["ru"], f["s"], v_s, w_rod),
            "rod_lower": (f["rl"], lower_origin, v_s + cross(w_rod, lower_origin - f["s"]), w_lower),
            "rod_lower_cross": (r_lc, f["p"], cross(w_plate, f["p"]), w_lc),
        }
        out = {}
        for name, (rot, origin, jv0, jw) in frames.items():
            arm = _mv(rot, np.broadcast_to(self.coms[name], shape + (3,)))
            out[name] = (self.masses[name], origin + arm, rot @ self.inertias[name] @ np.swapaxes(rot, -1, -2),
                         jv0 + cross(jw, arm), jw)  # fmt: skip
        return out, jq, f

    def _mass_gravity(self, bodies, jq):
        m = np.einsum("...ji,j,...jk->...ik", jq, self.armature, jq)
        grav = 0.0
        for mass, _, inertia, jv, jw in bodies.values():
            m = m + mass * np.einsum("...ji,...jk->...ik", jv, jv) + np.einsum("...ji,...jl,...lk->...ik", jw, inertia, jw)
            grav = grav + mass * self.gravity * jv[..., 2, :]
        return m, grav

    def mass_matrix(self, theta) -> np.ndarray:
        """M(theta) (..., 2, 2), including the drives' reflected inertia."""
        bodies, jq, _ = self._body_jacobians(theta)
        return self._mass_gravity(bodies, jq)[0]

    def gravity_forces(self, theta) -> np.ndarray:
        """G(theta) = dU/dtheta (..., 2)."""
        bodies, jq, _ = self._body_jacobians(theta)
        return self._mass_gravity(bodies, jq)[1]

    def damping_matrix(self, theta) -> np.ndarray:
        jq, _ = self.geometry.joint_jacobian(theta)
        return np.einsum("...ji,j,...jk->...ik", jq, self.damping, jq)

    def terms(self, theta, dtheta, step: float = 1e-6):
        """M, C theta', G, D theta' and J at (theta, theta') from one batched evaluation.

        C theta' uses the Christoffel symbols of M, with dM/dtheta_k by central differences.
        """
        theta = np.asarray(theta, dtype=float)
        dtheta = np.asarray(dtheta, dtype=float)
        offsets = np.array([[0, 0], [step, 0], [-step, 0], [0, step], [0, -step]])
        stacked = theta[..., None, :] + offsets  # (..., 5, 2)
        bodies, jq, _ = self._body_jacobians(stacked)
        m_all, g_all = self._mass_gravity(bodies, jq)
        m = m_all[..., 0, :, :]
        dm = np.stack([m_all[..., 1, :, :] - m_all[..., 2, :, :], m_all[..., 3, :, :] - m_all[..., 4, :, :]], -1) / (2 * step)
        coriolis = np.einsum("...ijk,...j,...k->...i", dm, dtheta, dtheta) - 0.5 * np.einsum("...jki,...j,...k->...i", dm, dtheta, dtheta)
        jq0 = jq[..., 0, :, :]
        damping = np.einsum("...ji,j,...jk,...k->...i", jq0, self.damping, jq0, dtheta)
        jac = np.linalg.inv(jq0[..., [0, 3], :])  # J = (dq/dtheta)^-1, q = [alpha, l]
        return m, coriolis, g_all[..., 0, :], damping, jac

    def coriolis_forces(self, theta, dtheta) -> np.ndarray:
        """C(theta, theta') theta' (..., 2)."""
        return self.terms(theta, dtheta)[1]

    def load_forces(self, theta, point, force) -> np.ndarray:
        """Generalized force of a world ``force`` (..., 3) applied at plate point ``point`` (plate frame)."""
        g = self.geometry
        f = g._frames(theta)
        world = _mv(f["rp"], np.asarray(point, dtype=float))
        return np.einsum("...ik,...i->...k", g._plate_point_jacobian(f, world), np.asarray(force, dtype=float))

    def inverse_dynamics(self, theta, dtheta, ddtheta, load=None) -> np.ndarray:
        """Actuator forces [arc torque N m, slider force N] producing ddtheta.

        ``load``: optional (point in plate frame, world force) applied to the foot plate.
        """
        m, coriolis, grav, damping, jac = self.terms(theta, dtheta)
        tau = np.einsum("...ij,...j->...i", m, ddtheta) + coriolis + grav + damping
        if load is not None:
            tau = tau - self.load_forces(theta, *load)
        return np.einsum("...ji,...j->...i", jac, tau)

    # -- simplified model ---------------------------------------------------------------------
    @cached_property
    def _simplified_constants(self):
        """Plate (+ plate cross), arc and rod constants of the simplified model."""
        r = self.geometry.platform_radius
        anchor = np.array([r, 0.0, 0.0])
        mp, mc = self.masses["foot_plate"], self.masses["plate_cross"]
        com_p = (mp * self.coms["foot_plate"] + mc * (anchor + self.coms["plate_cross"])) / (mp + mc)
        i_plate = _inertia_about(mp, self.coms["foot_plate"], self.inertias["foot_plate"])
        i_plate = i_plate + _inertia_about(mc, anchor + self.coms["plate_cross"], self.inertias["plate_cross"])
        i_arc = _inertia_about(self.masses["arc"], self.coms["arc"], self.inertias["arc"])[0, 0]
        rod = ("slider", "rod_upper_cross", "rod_upper", "rod_lower", "rod_lower_cross")
        m_rod = sum(self.masses[b] for b in rod)
        cache = dict(i_plate=i_plate + np.diag([0, self.armature[1], 0]), m_plate=mp + mc, com_plate=com_p,
                     i_arc=i_arc + self.armature[0], m_arc=self.masses["arc"], com_arc=self.coms["arc"],
                     m_slider=m_rod + self.armature[3], m_rod=m_rod, r=r,
                     d_arc=self.damping[0], d_pitch=self.damping[1], d_slider=self.damping[3])  # fmt: skip
        return cache

    def _anchor_derivatives(self, sa, ca, sb, cb):
        """The rod's lower joint P = R(theta) (r, 0, 0) relative to the slider line: (P_x - r2, P_y),
        the first derivatives of (P_x, P_y, P_z) by theta (pairs) and the second ({(i, j): ...})."""
        r = self.geometry.platform_radius
        u, v = r * cb - self.geometry.slider_offset, r * sa * sb
        du, dv, dw = (np.zeros_like(sb), -r * sb), (r * ca * sb, r * sa * cb), (r * sa * sb, -r * ca * cb)
        ddu = {(0, 0): 0.0, (0, 1): 0.0, (1, 1): -r * cb}
        ddv = {(0, 0): -r * sa * sb, (0, 1): r * ca * cb, (1, 1): -r * sa * sb}
        ddw = {(0, 0): r * ca * sb, (0, 1): r * sa * cb, (1, 1): r * ca * sb}
        return (u, v), (du, dv, dw), (ddu, ddv, ddw)

    @cached_property
    def _rod_bodies(self):
        """The rods' bodies as they hang from the slider's joint S at zero branch angles: (mass,
        centre of mass from S, inertia about it in the rest frame, whether it tilts about y too)."""
        lower = np.array([0.0, 0.0, -self.geometry.upper_rod_length])
        plate = np.array([0.0, 0.0, -self.geometry.rod_length])
        arms = {"rod_upper_cross": 0.0, "rod_upper": 0.0, "rod_lower": lower, "rod_lower_cross": plate}
        return tuple((self.masses[b], arms[b] + self.coms[b], self.inertias[b], b != "rod_upper_cross") for b in arms)

    def _rod_rotation_forces(self, sa, ca, sb, cb, dtheta, ddtheta, gl, ldd):
        """Generalized forces (..., 2) of the rods tilting by small angles about S (the source's
        reading: sin u = u, cos u = 1, u3 = 0), their translation with the slider included.

        The rod's tilt is its direction's horizontal part ``d = (P_x - r2, P_y) / L``: the small
        rotation ``phi = (d_y, -d_x, 0)`` (the upper cross only about x), a body's centre of mass
        ``S + c + phi x c``.  Each body contributes ``J^T m (a + g e_z) + Phi^T I phi''`` with
        ``J = d(S + phi x c)/d theta``, ``a`` its acceleration and ``Phi = d phi / d theta``.
        """
        length = self.geometry.rod_length
        _, (du, dv, _), (ddu, ddv, _) = self._anchor_derivatives(sa, ca, sb, cb)
        rates = (dtheta[..., 0], dtheta[..., 1])
        pairs = ((0, 0), (0, 1), (1, 1))
        quadratic = lambda dd: sum((1 if i == j else 2) * dd[(i, j)] * rates[i] * rates[j] for i, j in pairs)  # noqa: E731
        dx1 = [du[i] / length for i in range(2)]  # d d_x / d theta_i
        dy1 = [dv[i] / length for i in range(2)]
        ddx = (du[0] * ddtheta[..., 0] + du[1] * ddtheta[..., 1] + quadratic(ddu)) / length  # d_x''
        ddy = (dv[0] * ddtheta[..., 0] + dv[1] * ddtheta[..., 1] + quadratic(ddv)) / length
        zero = np.zeros_like(ddx)
        tau = np.zeros(np.shape(ddx) + (2,))
        for mass, c, inertia, tilts_about_y in self._rod_bodies:
            ax = np.stack([-c[2] * ddx, -c[2] * ddy, c[0] * ddx + c[1] * ddy + ldd + self.gravity], -1)  # a + g e_z
            phi_dd = np.stack([ddy, -ddx if tilts_about_y else zero, zero], -1)
            spin = np.einsum("ij,...j->...i", inertia, phi_dd)
            for i in range(2):
                jac = np.stack([-c[2] * dx1[i], -c[2] * dy1[i], c[0] * dx1[i] + c[1] * dy1[i] + gl[..., i]], -1)
                tilt = np.stack([dy1[i], -dx1[i] if tilts_about_y else zero, zero], -1)
                tau[..., i] += mass * np.einsum("...k,...k->...", jac, ax) + np.einsum("...k,...k->...", tilt, spin)
        return tau

    def _slider_gradient(self, sa, ca, sb, cb, da, db, exact: bool):
        """dl/dtheta (..., 2) and theta'^T Hess(l) theta' of the slider height: the source's
        ``l = L - r cos(theta_x) sin(theta_y)``, or the exact IK ``l = P_z + sqrt(L^2 - (P_x - r2)^2 - P_y^2)``."""
        r = self.geometry.platform_radius
        if not exact:
            gl = np.stack([r * sa * sb, -r * ca * cb], -1)
            return gl, r * ca * sb * (da**2 + db**2) + 2 * r * sa * cb * da * db
        g = self.geometry
        (u, v), (du, dv, dw), (ddu, ddv, ddw) = self._anchor_derivatives(sa, ca, sb, cb)
        root = np.sqrt(g.rod_length**2 - u * u - v * v)
        dq = [2 * (u * du[i] + v * dv[i]) for i in range(2)]  # Q = u^2 + v^2
        gl = np.stack([dw[i] - dq[i] / (2 * root) for i in range(2)], -1)
        rates = (da, db)
        hl = 0.0
        for i, j in ((0, 0), (0, 1), (1, 1)):
            ddq = 2 * (du[i] * du[j] + u * ddu[(i, j)] + dv[i] * dv[j] + v * ddv[(i, j)])
            lij = ddw[(i, j)] - ddq / (2 * root) - dq[i] * dq[j] / (4 * root**3)
            hl = hl + (1 if i == j else 2) * lij * rates[i] * rates[j]
        return gl, hl

    def simplified_inverse_dynamics(self, theta, dtheta, ddtheta, load=None, exact_slider: bool = False,
                                    rod_rotation: bool = False) -> np.ndarray:  # fmt: skip
        """Actuator forces from the source's simplified model (closed form, batch).

        ``exact_slider=True`` keeps the simplification of the rods (they translate with the
        slider) but maps the slider with the exact IK instead of the source's
        ``l = L - r cos(theta_x) sin(theta_y)``: that approximation's Jacobian is what limits the
        source's model (``benchmarks/ankle_dynamics.py``).  ``rod_rotation=True`` (with
        ``exact_slider``: the exact Jacobian) is the source's own reading: the rods also tilt about
        the slider's joint by their small branch angles (:meth:`_rod_rotation_forces`)."""
        if rod_rotation and not exact_slider:
            raise ValueError("rod_rotation=True is the source's reading with the exact Jacobian: pass exact_slider=True too")
        k = self._simplified_constants
        theta, dtheta, ddtheta = (np.asarray(x, dtype=float) for x in (theta, dtheta, ddtheta))
        a, b = theta[..., 0], theta[..., 1]
        da, db = dtheta[..., 0], dtheta[..., 1]
        sa, ca, sb, cb = np.sin(a), np.cos(a), np.sin(b), np.cos(b)
        ip = k["i_plate"]
        # platform about O: M = E^T I E, E = [[cb, 0], [0, 1], [sb, 0]] (body-frame angular velocity)
        m11 = cb**2 * ip[0, 0] + 2 * sb * cb * ip[0, 2] + sb**2 * ip[2, 2] + k["i_arc"]
        m12 = cb * ip[0, 1] + sb * ip[1, 2]
        m22 = ip[1, 1]
        dm11 = 2 * cb * sb * (ip[2, 2] - ip[0, 0]) + 2 * (cb**2 - sb**2) * ip[0, 2]
        dm12 = -sb * ip[0, 1] + cb * ip[1, 2]
        # slider and rods translate with l (the source's approximation, or the exact IK)
        gl, hl_dd = self._slider_gradient(sa, ca, sb, cb, da, db, exact_slider)
        ms = k["m_slider"] - (k["m_rod"] - self.masses["slider"] if rod_rotation else 0.0)  # (the rods tilting, below)
        tau0 = m11 * ddtheta[..., 0] + m12 * ddtheta[..., 1] + dm11 * da * db + dm12 * db**2
        tau1 = m12 * ddtheta[..., 0] + m22 * ddtheta[..., 1] - 0.5 * dm11 * da**2
        tau = np.stack([tau0, tau1], -1)
        ldd = np.einsum("...i,...i->...", gl, ddtheta) + hl_dd
        tau = tau + (ms * ldd)[..., None] * gl
        # gravity: U = g (m_p z_p + m_a z_a + m_rod l)
        c, ca_ = k["com_plate"], k["com_arc"]
        ryc_z = -sb * c[0] + cb * c[2]
        dz_da = ca * c[1] - sa * ryc_z
        dz_db = ca * (-cb * c[0] - sb * c[2])
        dza_da = ca * ca_[1] - sa * ca_[2]
        grav = self.gravity * np.stack([k["m_plate"] * dz_da + k["m_arc"] * dza_da, k["m_plate"] * dz_db], -1)
        if rod_rotation:
            rods = self._rod_rotation_forces(sa, ca, sb, cb, dtheta, ddtheta, gl, ldd)
            tau = tau + grav + self.gravity * self.masses["slider"] * gl + rods
        else:
            tau = tau + grav + self.gravity * k["m_rod"] * gl
        # drive friction on alpha, theta_y and l
        tau = tau + np.stack([k["d_arc"] * da, k["d_pitch"] * db], -1)
        tau = tau + (k["d_slider"] * np.einsum("...i,...i->...", gl, dtheta))[..., None] * gl
        if load is not None:
            point, force = (np.asarray(x, dtype=float) for x in load)
            rp = rot_x(a) @ rot_y(b)
            world = _mv(rp, point)
            ax1 = np.stack([np.zeros_like(a), ca, sa], -1)
            jp = np.stack([np.cross(np.broadcast_to(_EX, world.shape), world), np.cross(ax1, world)], -1)
            tau = tau - np.einsum("...ik,...i->...k", jp, force)
        # tau_q = J_s^T tau with J_s^-1 = [[1, 0], gl]
        t_slider = tau[..., 1] / gl[..., 1]
        return np.stack([tau[..., 0] - gl[..., 0] * t_slider, t_slider], -1)


def performance_index(geometry: AnkleGeometry, length_unit: float = 0.01, samples: int = 21, limit: float = WORKSPACE) -> float:
    """Global performance index eta_v = mean over |theta_x|, |theta_y| <= limit of 1/cond(J).

    The slider row of ``dq/dtheta`` is expressed in ``length_unit`` metres (default 1 cm, the
    source's unit); ``cond(J) = cond(J^-1)``.
    """
    grid = np.linspace(-limit, limit, samples)
    theta = np.stack(np.meshgrid(grid, grid, indexing="ij"), -1).reshape(-1, 2)
    jinv = geometry.inverse_jacobian(theta)
    jinv[..., 1, :] /= length_unit
    return float(np.mean(1.0 / np.linalg.cond(jinv)))
