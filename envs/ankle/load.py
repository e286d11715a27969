"""Stance load of a humanoid robot on the ankle's foot plate.

Vertical ground reaction force ``F = m g GRF(phase)`` (GRF in body weights from the normative
walking model: double hump, zero in swing) applied at the centre of pressure on the sole, which
travels from the heel edge towards the toe as ``cop(phase)`` (fraction of the foot length).  The
sole's extent and height come from the MJCF geom ``sole``.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from gaitgym.envs.core.normative import NormativeGait, normative_gait

__all__ = ["FootLoad"]

GRAVITY = 9.81  # m/s^2


@dataclass(frozen=True)
class FootLoad:
    """Load model; plate frame: heel at ``heel_x`` (+X points to the heel), sole plane ``sole_z``."""

    body_weight: float  # N
    heel_x: float  # m
    toe_x: float  # m
    sole_z: float  # m
    lateral: float  # m, COP offset along +Y
    gait: NormativeGait

    @classmethod
    def from_model(cls, model: mujoco.MjModel, robot_mass: float, lateral: float = 0.0) -> FootLoad:
        sole = model.geom("sole")
        if model.geom_type[sole.id] != mujoco.mjtGeom.mjGEOM_BOX or not np.allclose(model.geom_quat[sole.id], [1, 0, 0, 0]):
            raise ValueError("the ankle MJCF's 'sole' geom must be an unrotated box")
        pos, size = model.geom_pos[sole.id], model.geom_size[sole.id]
        return cls(robot_mass * GRAVITY, pos[0] + size[0], pos[0] - size[0], pos[2] - size[2], lateral, normative_gait())

    @property
    def foot_length(self) -> float:
        return self.heel_x - self.toe_x

    def centre_of_pressure(self, phase) -> np.ndarray:
        """COP in the plate frame (..., 3), m."""
        x = self.heel_x - self.foot_length * np.asarray(self.gait.center_of_pressure(phase))
        return np.stack(np.broadcast_arrays(x, self.lateral, self.sole_z), -1).astype(float)

    def __call__(self, phase):
        """(vertical force N, COP point in the plate frame) at ``phase``."""
        return self.body_weight * self.gait.vertical_grf(phase), self.centre_of_pressure(phase)
