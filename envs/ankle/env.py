"""gaitgym/BionicAnkle-v0: the UP+R+S spherical parallel ankle tracking human ankle gait under load.

Source: the dissertation on a three-branch UP+R+S bionic ankle (kinematics, Lagrangian dynamics,
sliding-mode control).  The env is documented in :class:`BionicAnkleEnv` (``help()`` shows it);
the analytic models and their deviations from the source are in :mod:`gaitgym.envs.ankle.model`,
the reference in :mod:`gaitgym.envs.ankle.reference`, the load in :mod:`gaitgym.envs.ankle.load`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from gaitgym.envs.ankle.mjcf import ankle_spec
from gaitgym.envs.ankle.task import AnkleTask
from gaitgym.envs.core.base import GaitEnv
from gaitgym.envs.core.config import GaitConfig, RewardWeights, param
from gaitgym.envs.core.docs import document_arguments
from gaitgym.envs.core.metrics import NONNEGATIVE, EpisodeMetric, TrackedSignal

__all__ = ["AnkleConfig", "AnkleRewardWeights", "BionicAnkleEnv"]

_DEG = 180.0 / math.pi


def _worst_axis_rms(values) -> float:
    """The larger of the two ankle angles' RMS tracking errors (rad)."""
    return max(float(np.sqrt(np.mean(np.square(values[k])))) for k in ("tracking_error_x", "tracking_error_y"))


@dataclass(frozen=True)
class AnkleRewardWeights(RewardWeights):
    tracking: float = param(1.0, low=0.0, doc="exp-kernel tracking of both ankle angles")
    effort: float = param(-0.1, high=0.0, doc="mean squared normalized actuator force")
    action_rate: float = param(-0.05, high=0.0, doc="mean squared change of the normalized action")


@dataclass(frozen=True)
class AnkleConfig(GaitConfig):
    control_dt: float = param(0.005, unit="s", low=0.0005, high=0.05, doc="control period (multiple of the 0.5 ms timestep)")
    n_cycles: int = param(3, low=1, high=1000, doc="gait cycles per episode")
    robot_mass: float = param(
        60.0, unit="kg", low=0.0, high=300.0, randomizable=True, doc="mass of the humanoid carried in stance (0: no load)"
    )
    walking_speed: float | None = param(None, unit="m/s", low=0.3, high=2.5, optional=True, randomizable=True,
                                        doc="sets the cadence via the normative speed model; None: the source's 5.3 rad/s")  # fmt: skip
    reset_noise_scale: float = param(0.01, unit="rad", low=0.0, high=0.2, doc="uniform noise on the start angles (and rad/s on rates)")
    random_start_phase: bool = param(False, doc="start each episode at a uniformly random gait phase")
    preview_times: tuple[float, ...] = param((0.05, 0.1), unit="s", low=0.0, high=2.0, doc="reference preview horizons", interface=True)
    tracking_scale: float = param(0.05, unit="rad", low=1e-4, high=1.0, doc="width of the tracking kernel")
    cop_lateral: float = param(0.0, unit="m", low=-0.05, high=0.05, randomizable=True, doc="lateral (+Y) offset of the centre of pressure")
    platform_radius: float | None = param(None, unit="m", low=0.04, high=0.08, optional=True,
                                          doc="rod joint radius r = r2 on the plate (None: MJCF's 0.06)")  # fmt: skip
    rod_length: float | None = param(None, unit="m", low=0.10, high=0.12, optional=True, doc="rod length L (None: MJCF's 0.11)")
    arc_drive_inertia: float | None = param(
        None, unit="kg m^2", low=0.0, high=10.0, optional=True, randomizable=True,
        doc="gear motor's reflected inertia on the arc (None: MJCF's 0.1; 0: links only, the source's ADAMS model)",
    )  # fmt: skip
    slider_drive_mass: float | None = param(
        None, unit="kg", low=0.0, high=1000.0, optional=True, randomizable=True,
        doc="ballscrew's reflected inertia on the slider (None: MJCF's 100; 0: links only)",
    )  # fmt: skip
    reward_weights: AnkleRewardWeights = param(AnkleRewardWeights(), doc="weights of the reward terms")


@document_arguments
class BionicAnkleEnv(GaitEnv):
    """A humanoid's ankle as a 2-DOF spherical parallel mechanism tracks human ankle gait under load.

    ## Description

    Three branches carry the foot plate about the spherical centre O: a curved arc driven by a
    gear motor about the arc axis X (the lateral muscle group), a sliding rod driven by a linear
    actuator (the Achilles tendon group), and the central ball joint.  The plate must follow the
    dissertation's ankle gait reference (Fourier series, :mod:`gaitgym.envs.ankle.reference`) while
    carrying the stance load of a humanoid of ``robot_mass``: a vertical ground reaction force with
    the normative double hump (peak 1.03 body weights) at a centre of pressure that moves from heel
    to toe during stance and vanishes in swing, evaluated at the control rate.

    Frame OXYZ at O, X backwards, Y right, Z up; foot orientation R = Rot(x, theta_x) Rot(y, theta_y),
    theta_y > 0 is dorsiflexion.  Geometry r = r2 = 6 cm, L = 11 cm, steel parts; the drives'
    reflected rotor inertias and friction are joint armature and damping.  0.5 ms timestep,
    ``implicitfast``; the rod loop is closed by a weld (2 ms time constant), its residual is
    reported (``info["loop_residual"]``, < 0.1 mm under the full stance load).

    ## Action Space

    ``Box(-1, 1, (2,), float32)``, mapped affinely to the actuators' ranges and held for one
    control period (``env.unwrapped.action_scale``):

    | index | actuator | unit | range |
    |---|---|---|---|
    | 0 | `arc_motor`: torque about X on the arc | N m | -40 ... 40 |
    | 1 | `slider_motor`: force along Z on the slider | N | -2500 ... 2500 |

    ## Observation Space

    ``Box(-inf, inf, (22,), float64)`` with the default two preview horizons; the named layout is
    ``env.unwrapped.observation_structure``:

    | name | size | unit | content |
    |---|---|---|---|
    | `theta` | 2 | rad | theta_x, theta_y |
    | `theta_rate` | 2 | rad/s | their rates |
    | `actuator_position` | 2 | rad, m | arc angle alpha, slider height l |
    | `actuator_velocity` | 2 | rad/s, m/s | their rates |
    | `phase` | 2 | – | sin, cos of the gait phase (0 = heel strike) |
    | `reference` | 2 | rad | reference theta now |
    | `reference_rate` | 2 | rad/s | reference rate now |
    | `reference_preview` | 2 per horizon | rad | reference at each of `preview_times` |
    | `foot_load` | 2 | N, m | measured vertical load and centre-of-pressure x on the plate |
    | `previous_action` | 2 | – | last normalized action |

    ## Rewards

    ``tracking`` exp(-|theta - theta_ref|^2 / tracking_scale^2) (weight 1), ``effort`` mean squared
    normalized actuator force (-0.1), ``action_rate`` mean squared action change (-0.05).  Each
    weighted term is ``info["reward/<term>"]``; their sum is the reward.  Physical metrics in
    ``info``: ``tracking_error_x``, ``tracking_error_y`` (rad), ``arc_torque`` (N m),
    ``slider_force`` (N), ``loop_residual`` (m), ``foot_load`` (N).

    ## Starting State

    At heel strike (or a uniformly random phase with ``random_start_phase=True``) on the
    reference, plus uniform noise of ``reset_noise_scale`` on the angles (rad) and rates (rad/s),
    applied in the independent coordinates; the loop is closed by inverse kinematics.

    ## Episode End

    Truncation after ``n_cycles`` gait cycles (default 3 x 1.186 s).  No termination: the joint
    limits hold the mechanism.  A diverging simulation truncates with ``info["sim_unstable"]``.

    ## Version History

    - v0: initial version (gaitgym 0.1).
    """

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
        EpisodeMetric("max_loop_residual", "loop_residual", "max", "mm", 1e3, bounds=NONNEGATIVE),
        EpisodeMetric("rmse_worst_axis", "tracking_error_x", _worst_axis_rms, "deg", _DEG, keys=("tracking_error_x", "tracking_error_y"),
                      bounds=NONNEGATIVE),
    )
    primary_metric = "rmse_worst_axis"
    # a heavier or lighter humanoid, another cadence, a ballscrew that is not the model's, encoder
    # noise (0.1 deg) and up to two control periods of latency
    robustness_suite = {
        "vary": {"robot_mass": [40, 80, 100]},
        "randomize": {"robot_mass": [40, 100], "walking_speed": [0.8, 1.6], "slider_drive_mass": [50, 150],
                      "observation_noise.theta": [0, 0.002], "action_latency": [0, 2]},
    }  # fmt: skip
    tracked_signals = (
        TrackedSignal("theta_x", ("theta", 0), ("reference", 0), "deg", _DEG),
        TrackedSignal("theta_y", ("theta", 1), ("reference", 1), "deg", _DEG),
    )
    effort_signals = (("arc_torque", "N m"), ("slider_force", "N"))

    model_config_fields = GaitEnv.model_config_fields + ("arc_drive_inertia", "slider_drive_mass")
    model_config_arrays = ("dof_armature",)

    def build_spec(self, config):
        return ankle_spec(config.platform_radius, config.rod_length)

    def apply_model_config(self, arrays, config):
        """The drives' reflected inertias (joint armature; None: the MJCF's)."""
        super().apply_model_config(arrays, config)
        for joint, value in (("arc_rotation", config.arc_drive_inertia), ("slider", config.slider_drive_mass)):
            dof = self.model.joint(joint).dofadr[0]
            arrays["dof_armature"][dof] = self._mjcf_arrays["dof_armature"][dof] if value is None else value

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
        return self.task.metrics(self._last_obs, self._state)["loop_residual"]  # (the step's metrics kernel; it reads only the sites)


def vector_env(num_envs: int, **kwargs):
    """Gymnasium vector entry point: ``num_envs`` ankles on ``mujoco.batch`` (envs/core/batch.py)."""
    from gaitgym.envs.core.batch import BatchVectorEnv

    return BatchVectorEnv(BionicAnkleEnv, num_envs, **kwargs)
