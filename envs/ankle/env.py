"""gaitgym/BionicAnkle-v0: the UP+R+S spherical parallel ankle tracking human ankle gait under load.

The foot plate must follow the dissertation's ankle gait reference (:mod:`envs.ankle.reference`)
while carrying the stance load of a humanoid robot: a vertical ground reaction force with the
normative double hump (``robot_mass`` x g x GRF in body weights, :mod:`envs.core.normative`)
applied at the centre of pressure, which moves along the sole from heel to toe during stance and
vanishes in swing.  The load is evaluated at the control rate and held over each control period.

Action (normalized to [-1, 1]): arc-motor torque (+-40 N m) and slider force (+-2500 N).
Observation: see ``observation_structure`` (ankle angles and actuator coordinates with rates,
phase sin/cos, reference now/rate/preview, measured foot load, previous action).
Reward terms: ``tracking`` exp(-|theta - theta_ref|^2 / tracking_scale^2), ``effort`` (mean
squared normalized actuator force), ``action_rate``.  Episode: ``n_cycles`` strides; no
termination (joint limits hold the mechanism), truncation at the end.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from envs.ankle.mjcf import ankle_spec
from envs.ankle.task import AnkleTask
from envs.core.base import GaitEnv
from envs.core.config import Config, RewardWeights, param
from envs.core.metrics import EpisodeMetric, TrackedSignal

__all__ = ["AnkleConfig", "AnkleRewardWeights", "BionicAnkleEnv"]

_DEG = 180.0 / math.pi


@dataclass(frozen=True)
class AnkleRewardWeights(RewardWeights):
    tracking: float = param(1.0, low=0.0, doc="exp-kernel tracking of both ankle angles")
    effort: float = param(-0.1, high=0.0, doc="mean squared normalized actuator force")
    action_rate: float = param(-0.05, high=0.0, doc="mean squared change of the normalized action")


@dataclass(frozen=True)
class AnkleConfig(Config):
    control_dt: float = param(0.005, unit="s", low=0.0005, high=0.05, doc="control period (multiple of the 0.5 ms timestep)")
    n_cycles: int = param(3, low=1, high=1000, doc="gait cycles per episode")
    robot_mass: float = param(60.0, unit="kg", low=0.0, high=300.0, doc="mass of the humanoid carried in stance (0: no load)")
    walking_speed: float | None = param(None, unit="m/s", low=0.3, high=2.5, optional=True,
                                        doc="sets the cadence via the normative speed model; None: the source's 5.3 rad/s")  # fmt: skip
    reset_noise_scale: float = param(0.01, unit="rad", low=0.0, high=0.2, doc="uniform noise on the start angles (and rad/s on rates)")
    random_start_phase: bool = param(False, doc="start each episode at a uniformly random gait phase")
    preview_times: tuple[float, ...] = param((0.05, 0.1), unit="s", low=0.0, high=2.0, doc="reference preview horizons", interface=True)
    tracking_scale: float = param(0.05, unit="rad", low=1e-4, high=1.0, doc="width of the tracking kernel")
    cop_lateral: float = param(0.0, unit="m", low=-0.05, high=0.05, doc="lateral (+Y) offset of the centre of pressure")
    platform_radius: float | None = param(None, unit="m", low=0.04, high=0.08, optional=True,
                                          doc="rod joint radius r = r2 on the plate (None: MJCF's 0.06)")  # fmt: skip
    rod_length: float | None = param(None, unit="m", low=0.10, high=0.12, optional=True, doc="rod length L (None: MJCF's 0.11)")
    reward_weights: AnkleRewardWeights = param(AnkleRewardWeights(), doc="weights of the reward terms")


class BionicAnkleEnv(GaitEnv):
    config_class = AnkleConfig
    task_class = AnkleTask
    model_asset = ("ankle", "ankle.xml")
    default_camera = "side"
    actuator_units = ("N m", "N")
    episode_metrics = (
        EpisodeMetric("rmse_theta_x", "tracking_error_x", "rms", "deg", _DEG),
        EpisodeMetric("rmse_theta_y", "tracking_error_y", "rms", "deg", _DEG),
        EpisodeMetric("peak_arc_torque", "arc_torque", "max_abs", "N m"),
        EpisodeMetric("rms_arc_torque", "arc_torque", "rms", "N m"),
        EpisodeMetric("peak_slider_force", "slider_force", "max_abs", "N"),
        EpisodeMetric("rms_slider_force", "slider_force", "rms", "N"),
        EpisodeMetric("max_loop_residual", "loop_residual", "max", "mm", 1e3),
    )
    tracked_signals = (
        TrackedSignal("theta_x", ("theta", 0), ("reference", 0), "deg", _DEG),
        TrackedSignal("theta_y", ("theta", 1), ("reference", 1), "deg", _DEG),
    )
    effort_signals = (("arc_torque", "N m"), ("slider_force", "N"))

    def build_spec(self, config):
        return ankle_spec(config.platform_radius, config.rod_length)

    # the published model a controller may use (never MjData)
    @property
    def dynamics(self):
        return self.task.dynamics

    @property
    def geometry(self):
        return self.task.geometry

    @property
    def reference(self):
        return self.task.reference

    @property
    def foot_load(self):
        return self.task.foot_load

    def loop_residual(self) -> float:
        """Position error of the closed rod loop (m), at the last physics substep."""
        return float(self.task.loop_residual(self._state))


def vector_env(num_envs: int, **kwargs):
    """Gymnasium vector entry point: ``num_envs`` ankles on ``mujoco.batch`` (envs/core/batch.py)."""
    from envs.core.batch import BatchVectorEnv

    return BatchVectorEnv(BionicAnkleEnv, num_envs, **kwargs)
