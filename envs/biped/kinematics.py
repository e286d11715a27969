"""Denavit-Hartenberg kinematics and Lagrangian mass matrix of the 11-DOF servo biped.

Source: "Kinematic, dynamic modeling and simulation of biped robot", DH table (i, alpha_{i-1},
a_{i-1}, d_i, theta_i).  Deviation: the source prints its eq. (1) as the standard DH product
``Rot_z(theta) Trans_z(d) Trans_x(a) Rot_x(alpha)``, but its table is laid out in the modified
(Craig) convention, and read with the printed eq. (1) it is no leg (the hip roll, knee and ankle
axes come out vertical, the ankle 0.285 m to the side at hip height; tested).  The table is
therefore applied with the modified transform its layout implies,
``T_{i-1,i} = Rot_x(alpha_{i-1}) Trans_x(a_{i-1}) Rot_z(theta_i) Trans_z(d_i)``, which gives the
robot's joint axes:

    left:  (1, 0, 0, 0, T1), (2, 90, l2, 0, T2+90), (3, 90, 0, 0, T3), (4, 0, l4, 0, T4), (5, 0, l5, 0, T5), (6, -90, 0, 0, T6)
    right: (1, 0, 0, 0, T1), (7, -90, l7, 0, T7+90), (8, -90, 0, 0, T8), (9, 0, l9, 0, T9), (10, 0, l10, 0, T10), (11, 90, 0, 0, T11)

Foot (ankle) pose ``0H6 = 0H1 1H2 ... 5H6``.  Base frames (the table does not print them; these
are the ones for which the chains hang down): left ``x left, y forward, z down``; right ``x right,
y forward, z up`` -- the mirrored chain needs a mirrored base, so a proper right-handed right base
turns the shared waist the other way: the right chain uses -T1.  With modified DH joint i turns
about z_i through O_i, so the geometric Jacobian columns are ``Jv_i = z_i x (O_n - O_i)``,
``Jw_i = z_i`` (the source writes z_{i-1}, O_{i-1}: the standard-DH form of the same thing).

Lagrangian mass matrix ``D(q) = sum_links m Jv^T Jv + Jw^T R I R^T Jw`` (+ joint armature) with
each link's mass, centre of mass and inertia from the compiled MJCF (constant in its DH frame).
Link lengths l2 = l7, l4 = l9, l5 = l10 are read from the MJCF too.

Analytic leg IK: ankle position relative to the hip in the pelvis frame, foot parallel to the
pelvis -> hip roll, hip pitch, knee, ankle pitch, ankle roll (closed form).
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

__all__ = ["JOINTS", "LEG_JOINTS", "BipedKinematics", "dh_transform"]

LEG_JOINTS = {
    "left": ("left_hip_roll", "left_hip_pitch", "left_knee", "left_ankle_pitch", "left_ankle_roll"),
    "right": ("right_hip_roll", "right_hip_pitch", "right_knee", "right_ankle_pitch", "right_ankle_roll"),
}
LEG_BODIES = {
    "left": ("pelvis", "left_hip", "left_thigh", "left_shank", "left_ankle", "left_foot"),
    "right": ("pelvis", "right_hip", "right_thigh", "right_shank", "right_ankle", "right_foot"),
}
# base frames in the torso frame (x forward, y left, z up), as columns (x, y, z axes)
BASE = {
    "left": np.column_stack([[0, 1, 0], [1, 0, 0], [0, 0, -1]]).astype(float),  # x left, y forward, z down
    "right": np.column_stack([[0, -1, 0], [1, 0, 0], [0, 0, 1]]).astype(float),  # x right, y forward, z up
}
JOINTS = ("waist",) + LEG_JOINTS["left"] + LEG_JOINTS["right"]


def dh_transform(alpha: float, a: float, d: float, theta: float) -> np.ndarray:
    """Modified DH: Rot_x(alpha) Trans_x(a) Rot_z(theta) Trans_z(d), 4x4."""
    ca, sa, ct, st = np.cos(alpha), np.sin(alpha), np.cos(theta), np.sin(theta)
    return np.array([[ct, -st, 0, a], [st * ca, ct * ca, -sa, -sa * d], [st * sa, ct * sa, ca, ca * d], [0, 0, 0, 1]])


@dataclass(frozen=True)
class BipedKinematics:
    """DH chains of both legs (waist + 5 leg joints), with link parameters from the MJCF."""

    hip_offset: float  # l2 = l7
    thigh: float  # l4 = l9
    shank: float  # l5 = l10
    links: dict  # side -> [(mass, com in DH frame i, inertia in DH frame i)] for frames 1..6
    armature: dict  # side -> armature of (waist, 5 leg joints)
    torso: tuple = (0.0, np.zeros(3))  # mass and centre of mass (torso frame) of the base link

    def chain(self, side: str, q) -> np.ndarray:
        """(waist, 5 leg joints) of one side from the 11 joint values in :data:`JOINTS` order."""
        q = np.asarray(q, dtype=float)
        return np.concatenate([q[..., :1], q[..., 1:6] if side == "left" else q[..., 6:11]], -1)

    @classmethod
    def from_model(cls, model: mujoco.MjModel) -> BipedKinematics:
        l2 = float(model.body("left_hip").pos[1])
        l4 = float(-model.body("left_shank").pos[2])
        l5 = float(-model.body("left_ankle").pos[2])
        if not np.isclose(-model.body("right_hip").pos[1], l2):
            raise ValueError("biped MJCF: the hips must be symmetric (l2 = l7)")
        data = mujoco.MjData(model)
        mujoco.mj_resetDataKeyframe(model, data, model.keyframe("home").id)
        mujoco.mj_kinematics(model, data)
        torso = model.body("torso").id
        t_world = np.eye(4)
        t_world[:3, :3], t_world[:3, 3] = data.xmat[torso].reshape(3, 3), data.xpos[torso]
        self = cls(
            l2, l4, l5, {}, {}, (float(model.body_mass[torso]), data.xmat[torso].reshape(3, 3).T @ (data.xipos[torso] - data.xpos[torso]))
        )
        for side in ("left", "right"):
            frames = self.frames(side, np.zeros(6))  # DH frames 1..6 at the zero pose, torso coordinates
            links = []
            for frame, body in zip(frames, LEG_BODIES[side]):
                b = model.body(body).id
                world_frame = t_world @ frame
                rot = world_frame[:3, :3]
                com_world = data.xipos[b]
                inertia_world = data.ximat[b].reshape(3, 3) @ np.diag(model.body_inertia[b]) @ data.ximat[b].reshape(3, 3).T
                com = rot.T @ (com_world - world_frame[:3, 3])
                links.append((float(model.body_mass[b]), com, rot.T @ inertia_world @ rot))
            self.links[side] = links
            dofs = [model.joint("waist").dofadr[0]] + [model.joint(j).dofadr[0] for j in LEG_JOINTS[side]]
            self.armature[side] = model.dof_armature[dofs].copy()
        return self

    def table(self, side: str, q) -> list[tuple[float, float, float, float]]:
        """(alpha_{i-1}, a_{i-1}, d_i, theta_i) rows of one chain for q = (waist, 5 leg joints)."""
        t1, t2, t3, t4, t5, t6 = q
        h = np.pi / 2
        if side == "left":
            return [
                (0, 0, 0, t1),
                (h, self.hip_offset, 0, t2 + h),
                (h, 0, 0, t3),
                (0, self.thigh, 0, t4),
                (0, self.shank, 0, t5),
                (-h, 0, 0, t6),
            ]
        if side == "right":
            return [
                (0, 0, 0, -t1),
                (-h, self.hip_offset, 0, t2 + h),
                (-h, 0, 0, t3),
                (0, self.thigh, 0, t4),
                (0, self.shank, 0, t5),
                (h, 0, 0, t6),
            ]
        raise ValueError(f"side must be 'left' or 'right', got {side!r}")

    def frames(self, side: str, q) -> list[np.ndarray]:
        """DH frames 1..6 (4x4) in the torso frame (origin at the waist axis)."""
        base = np.eye(4)
        base[:3, :3] = BASE[side]
        out, t = [], base
        for row in self.table(side, q):
            t = t @ dh_transform(*row)
            out.append(t)
        return out

    def foot_pose(self, side: str, q) -> np.ndarray:
        """0H6 of a chain in the torso frame (4x4)."""
        return self.frames(side, q)[-1]

    def jacobian(self, side: str, q, point=None) -> np.ndarray:
        """Geometric Jacobian (6 x 6: linear; angular) of ``point`` (default O_6) in the torso frame."""
        frames = self.frames(side, q)
        target = frames[-1][:3, 3] if point is None else np.asarray(point, float)
        sign = np.array([1.0 if side == "left" else -1.0, 1, 1, 1, 1, 1])  # the right chain turns the waist by -T1
        cols = [np.concatenate([np.cross(f[:3, 2], target - f[:3, 3]), f[:3, 2]]) * s for f, s in zip(frames, sign)]
        return np.stack(cols, -1)

    def mass_matrix(self, q) -> np.ndarray:
        """Lagrangian D(q) of all 11 joints (order :data:`JOINTS`) with the torso fixed, plus armature.

        ``D = sum_links m Jv^T Jv + Jw^T R I R^T Jw``; the pelvis (DH frame 1 of either chain) is
        counted once, each leg's links have Jacobian columns for the waist and their own joints.
        """
        q = np.asarray(q, dtype=float)
        d = np.diag(np.concatenate([self.armature["left"], self.armature["right"][1:]])).astype(float)
        for side, cols in (("left", [0, 1, 2, 3, 4, 5]), ("right", [0, 6, 7, 8, 9, 10])):
            chain = np.concatenate([[q[0]], q[cols[1:]]])
            frames = self.frames(side, chain)
            for i, (frame, (mass, com, inertia)) in enumerate(zip(frames, self.links[side])):
                if side == "right" and i == 0:
                    continue  # the pelvis is in the left chain already
                rot = frame[:3, :3]
                jac = self.jacobian(side, chain, rot @ com + frame[:3, 3])
                jac[:, i + 1 :] = 0.0  # joints beyond link i do not move it
                full = np.zeros((6, 11))
                full[:, cols] = jac
                jv, jw = full[:3], full[3:]
                d += mass * jv.T @ jv + jw.T @ (rot @ inertia @ rot.T) @ jw
        return d

    def com(self, q) -> np.ndarray:
        """Whole-robot centre of mass in the torso frame for the 11 joint values q."""
        q = np.asarray(q, dtype=float)
        total, moment = self.torso[0], self.torso[0] * self.torso[1]
        for side in ("left", "right"):
            for i, (frame, (mass, com, _)) in enumerate(zip(self.frames(side, self.chain(side, q)), self.links[side])):
                if side == "right" and i == 0:
                    continue  # the pelvis, counted in the left chain
                total += mass
                moment = moment + mass * (frame[:3, :3] @ com + frame[:3, 3])
        return moment / total

    @property
    def mass(self) -> float:
        return self.torso[0] + sum(m for m, _, _ in self.links["left"]) + sum(m for m, _, _ in self.links["right"][1:])

    # -- inverse kinematics ----------------------------------------------------------------------------
    def leg_ik(self, side: str, ankle) -> np.ndarray:
        """(hip roll, hip pitch, knee, ankle pitch, ankle roll) putting the ankle at ``ankle`` (pelvis
        frame, relative to the hip joint centre; x forward, y left, z up) with the foot parallel to
        the pelvis.  Batch: ankle (..., 3) -> (..., 5)."""
        p = np.asarray(ankle, dtype=float)
        x, y, z = p[..., 0], p[..., 1], p[..., 2]
        roll = np.arctan2(y, -z)  # leg plane tilt towards +y
        vertical = np.sqrt(y**2 + z**2)
        dist = np.sqrt(x**2 + vertical**2)
        cos_knee = (dist**2 - self.thigh**2 - self.shank**2) / (2 * self.thigh * self.shank)
        if np.any(np.abs(cos_knee) > 1):
            raise ValueError(f"ankle target out of reach of the leg (distance {np.max(dist):.4f} m > {self.thigh + self.shank} m)")
        knee = np.arccos(np.clip(cos_knee, -1, 1))
        alpha = np.arctan2(self.shank * np.sin(knee), self.thigh + self.shank * np.cos(knee))
        pitch = -np.arctan2(x, vertical) - alpha  # thigh forward of the hip-ankle line by alpha
        s = 1.0 if side == "left" else -1.0  # roll joints: -x axis on the left, +x on the right
        hip_roll = -s * roll
        return np.stack([hip_roll, pitch, knee, -(pitch + knee), -hip_roll], -1)
