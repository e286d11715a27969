"""gaitgym/Biped-v0: the 11-DOF servo biped walking on flat ground (floating base, MuJoCo).

Source: "Kinematic, dynamic modeling and simulation of biped robot".  The robot
(``assets/biped/biped.xml``) is driven by hobby servos: the action is the servo position
targets, normalized to the joint ranges (``action_mode="position"``), the servo torques
normalized to the 1.5 N m limit (``action_mode="torque"``), or position targets as offsets of
up to ``residual_scale`` from the walking pattern (``action_mode="residual"``: zero action
replays it).  The reference is the ZMP walking pattern for the configured walking parameters
(:mod:`gaitgym.envs.biped.gait`).  Metrics: speed, distance, torso height,
joint tracking error, servo power; per episode also step length and period from the foot
touchdowns and the cost of transport.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from gaitgym.assets import asset_path
from gaitgym.envs.biped.task import BipedTask
from gaitgym.envs.core.base import GaitEnv
from gaitgym.envs.core.config import GaitConfig, RewardWeights, param
from gaitgym.envs.core.docs import document_arguments
from gaitgym.envs.core.layout import ActionScale
from gaitgym.envs.core.metrics import NONNEGATIVE, EpisodeMetric, SafetyEvent, TrackedSignal

__all__ = ["BipedConfig", "BipedEnv", "BipedRewardWeights", "vector_env"]

_DEG = 180.0 / math.pi


@dataclass(frozen=True)
class BipedRewardWeights(RewardWeights):
    velocity: float = param(1.0, low=0.0, doc="exp kernel of forward speed vs the pattern's COM speed")
    tracking: float = param(0.5, low=0.0, doc="exp kernel of the joint angles vs the reference")
    effort: float = param(-0.05, high=0.0, doc="mean squared normalized servo torque")
    action_rate: float = param(-0.05, high=0.0, doc="mean squared change of the normalized action")
    alive: float = param(0.5, low=0.0, doc="per control step while upright")


@dataclass(frozen=True)
class BipedConfig(GaitConfig):
    control_dt: float = param(0.02, unit="s", low=0.002, high=0.1, doc="control period (multiple of the 2 ms timestep)")
    action_mode: str = param("position", choices=("position", "torque", "residual"),
                             doc="servo position targets, torques, or targets as offsets from the walking pattern",
                             interface=True)  # fmt: skip
    residual_scale: float = param(0.3, unit="rad", low=1e-3, high=1.0, doc="residual mode: offset at action +-1",
                                   interface=True)  # fmt: skip
    step_length: float = param(0.04, unit="m", low=0.0, high=0.1, doc="distance between successive footholds")
    step_height: float = param(0.015, unit="m", low=0.0, high=0.05, doc="swing-foot clearance")
    step_period: float = param(0.6, unit="s", low=0.3, high=2.0, doc="time per step")
    double_support: float = param(0.25, low=0.0, high=0.6, doc="fraction of a step with both feet down")
    hip_height: float = param(0.26, unit="m", low=0.2, high=0.27, doc="hip height of the walking posture")
    n_steps: int = param(34, low=1, high=500, doc="steps of the walking pattern (the episode lasts the whole pattern)")
    reset_noise_scale: float = param(0.01, unit="rad", low=0.0, high=0.2, doc="uniform noise on the start joint angles")
    preview_times: tuple[float, ...] = param((0.1, 0.2), unit="s", low=0.0, high=2.0, doc="reference preview horizons", interface=True)
    tracking_scale: float = param(0.1, unit="rad", low=1e-3, high=2.0, doc="RMS joint error of the tracking kernel")
    velocity_scale: float = param(0.05, unit="m/s", low=1e-3, high=2.0, doc="width of the velocity kernel")
    fall_height: float = param(0.18, unit="m", low=0.05, high=0.3, doc="torso height below which the robot has fallen")
    link_mass_scale: float = param(1.0, low=0.5, high=2.0, randomizable=True, doc="scale of every link's mass and inertia")
    friction: float | None = param(None, low=0.1, high=2.0, optional=True, randomizable=True,
                                   doc="sliding friction of the soles on the floor (None: the MJCF's 1.0)")  # fmt: skip
    reward_weights: BipedRewardWeights = param(BipedRewardWeights(), doc="weights of the reward terms")


def _touchdowns(values, airborne: int = 10):
    """Control steps of foot touchdowns: contact after at least ``airborne`` steps in the air."""
    out = []
    for side in ("left_contact", "right_contact"):
        c = values[side] > 0.5
        for i in range(airborne, len(c)):
            if c[i] and not c[i - airborne : i].any():
                out.append((i, side))
    return sorted(out)


def _step_period(dt):
    def reduce(values):
        events = [i for i, _ in _touchdowns(values)]
        return float(np.mean(np.diff(events)) * dt) if len(events) > 2 else float("nan")

    return reduce


def _step_length(values):
    """Mean distance between successive footholds (foot positions at touchdown)."""
    x = [values["left_foot_x" if side == "left_contact" else "right_foot_x"][i] for i, side in _touchdowns(values)]
    return float(np.mean(np.abs(np.diff(x)))) if len(x) > 2 else float("nan")


@document_arguments
class BipedEnv(GaitEnv):
    """An 11-DOF hobby-servo biped walks on flat ground (floating base).

    ## Description

    Torso, pelvis on a waist joint, and per leg hip roll and pitch, knee, ankle pitch and roll,
    driven by position servos (kp 20 N m/rad, 1.5 N m limit): a 1.3 kg robot of human proportions
    with acrylic links.  The reference is the ZMP walking pattern of the configured walking
    parameters (:mod:`gaitgym.envs.biped.gait`: preview control of the cart-table model, joint
    angles from the analytic IK of the source's DH model, :mod:`gaitgym.envs.biped.kinematics`).

    ## Action Space

    ``Box(-1, 1, (11,), float32)`` in the order waist, left hip roll, hip pitch, knee, ankle pitch,
    ankle roll, right leg likewise.  By ``action_mode``:

    | mode | meaning of the normalized action | unit |
    |---|---|---|
    | `position` | servo position targets over the joint ranges | rad |
    | `torque` | servo torques over the 1.5 N m limit | N m |
    | `residual` | position targets as offsets of up to `residual_scale` from the pattern (0 replays it) | rad |

    ## Observation Space

    ``Box(-inf, inf, (76,), float64)`` with the default two preview horizons
    (``env.unwrapped.observation_structure``):

    | name | size | unit | content |
    |---|---|---|---|
    | `joint_angles` | 11 | rad | joint angles |
    | `joint_rates` | 11 | rad/s | joint rates |
    | `gravity` | 3 | – | gravity direction in the torso frame (tilt) |
    | `angular_velocity` | 3 | rad/s | torso gyro |
    | `linear_velocity` | 3 | m/s | torso velocimeter |
    | `foot_contact` | 2 | – | left, right sole in contact |
    | `phase` | 2 | – | sin, cos of the gait cycle (two steps) |
    | `reference` | 10 | rad | the pattern's leg joint angles now |
    | `reference_preview` | 10 per horizon | rad | at the `preview_times` horizons |
    | `previous_action` | 11 | – | last normalized action |

    ## Rewards

    ``velocity`` (exp kernel of the forward speed vs the pattern's COM speed, weight 1),
    ``tracking`` (exp kernel of the joint errors, 0.5), ``effort`` (squared normalized servo
    torque, -0.05), ``action_rate`` (-0.05), ``alive`` (0.5).  Metrics in ``info``: ``speed``
    (m/s), ``torso_x``, ``torso_height`` (m), ``tracking_error`` (rad rms), ``power`` (W), foot
    contacts and positions; per episode also distance, step length and period, cost of transport.

    ## Starting State

    Standing on the pattern's first posture, plus uniform noise of ``reset_noise_scale`` on the
    joint angles.

    ## Episode End

    Termination when the torso falls below ``fall_height`` or tilts past 45 deg; truncation at the
    end of the walking pattern (``n_steps`` steps of ``step_period``).

    ## Version History

    - v0: initial version (gaitgym 0.1).
    """

    config_class = BipedConfig
    task_class = BipedTask
    model_asset = ("biped", "biped.xml")
    default_camera = "track"
    actuator_units = ("rad",) * 11
    tracked_signals = (
        TrackedSignal("left_hip_pitch", ("joint_angles", 2), ("reference", 1), "deg", _DEG),
        TrackedSignal("left_knee", ("joint_angles", 3), ("reference", 2), "deg", _DEG),
        TrackedSignal("left_hip_roll", ("joint_angles", 1), ("reference", 0), "deg", _DEG),
    )
    effort_signals = (("speed", "m/s"), ("power", "W"))
    primary_metric = "cost_of_transport"
    speed_metric = "mean_speed"  # a cost of transport is compared at matched speeds (training/tune.py)
    safety_events = (SafetyEvent("fall", "terminated", 0.5, "the torso fell below fall_height or tilted past 45 deg"),)
    # heavier or lighter links (batteries, brackets), floor friction, joint encoder noise (0.3 deg)
    robustness_suite = {
        "vary": {"link_mass_scale": [0.9, 1.15]},
        "randomize": {"link_mass_scale": [0.9, 1.15], "friction": [0.6, 1.2], "observation_noise.joint_angles": [0, 0.005]},
    }

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        dt, weight = self.dt, self.task.weight
        type(self).episode_metrics = (
            EpisodeMetric("mean_speed", "speed", "mean", "m/s"),
            EpisodeMetric("distance", "torso_x", lambda v: v["torso_x"][-1] - v["torso_x"][0], "m", keys=("torso_x",)),
            EpisodeMetric("min_torso_height", "torso_height", "min", "m"),
            EpisodeMetric("rms_tracking_error", "tracking_error", "rms", "deg", _DEG),
            EpisodeMetric(
                "step_length", "left_foot_x", _step_length, "m", keys=("left_foot_x", "right_foot_x", "left_contact", "right_contact")
            ),
            EpisodeMetric("step_period", "torso_x", _step_period(dt), "s", keys=("left_contact", "right_contact"), bounds=NONNEGATIVE),
            EpisodeMetric(
                "cost_of_transport",
                "power",
                lambda v: np.sum(v["power"]) * dt / (weight * max(v["torso_x"][-1] - v["torso_x"][0], 1e-3)),
                "1",
                keys=("power", "torso_x"),
                bounds=NONNEGATIVE,
            ),  # fmt: skip
        )

    model_config_fields = GaitEnv.model_config_fields + ("link_mass_scale", "friction")
    model_config_arrays = ("body_mass", "body_inertia", "geom_friction")

    def apply_model_config(self, arrays, config):
        """Link masses and inertias scaled; the soles' and floor's sliding friction (MuJoCo uses
        the larger of a pair's, so both are set)."""
        super().apply_model_config(arrays, config)
        arrays["body_mass"][1:] = self._mjcf_arrays["body_mass"][1:] * config.link_mass_scale
        arrays["body_inertia"][1:] = self._mjcf_arrays["body_inertia"][1:] * config.link_mass_scale
        for geom in ("floor", "left_sole", "right_sole"):
            g = self.model.geom(geom).id
            nominal = self._mjcf_arrays["geom_friction"][g, 0]
            arrays["geom_friction"][g, 0] = nominal if config.friction is None else config.friction

    def make_action_scale(self):
        scale = super().make_action_scale()
        if self.config.action_mode != "residual":
            return scale
        r = self.config.residual_scale  # offsets from the walking pattern (rad)
        return ActionScale(scale.names, scale.units, np.full(len(scale.names), -r), np.full(len(scale.names), r))

    def build_spec(self, config):
        spec = mujoco.MjSpec.from_file(str(asset_path(*self.model_asset)))
        if config.action_mode == "torque":  # the same servos as torque sources
            for actuator in spec.actuators:
                limit = actuator.forcerange[1]
                actuator.set_to_motor()
                actuator.ctrlrange = [-limit, limit]
        return spec

    @property
    def pattern(self):
        """The walking pattern (envs/biped/gait.py) a controller may use."""
        return self.task.pattern

    @property
    def kinematics(self):
        return self.task.kinematics


def vector_env(num_envs: int, **kwargs):
    """Gymnasium vector entry point: ``num_envs`` bipeds on ``mujoco.batch`` (envs/core/batch.py)."""
    from gaitgym.envs.core.batch import BatchVectorEnv

    return BatchVectorEnv(BipedEnv, num_envs, **kwargs)
