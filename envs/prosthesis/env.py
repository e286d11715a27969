"""gaitgym/ProsthesisRig-v0: the leg-prosthesis test robot on a treadmill (Richter et al. 2015).

A PRR robot emulates the hip of a walking person: a ballscrew slide sets the hip height (q1), a
worm-driven rotary stage on it the thigh angle (q2); a passive transfemoral prosthesis hangs from
the stage -- knee hinge with a direction-dependent hydraulic damper (q3), blade foot -- and walks
on a treadmill belt.  The robot must track able-bodied hip-height and thigh-angle profiles with
its two amplifier voltages, in the air (``contact=False``) or landed on the belt
(``contact=True``, stage biased so that the peak belt force reaches ``target_peak_force``).

Action (normalized to [-1, 1]): hip-slide and rotary-stage amplifier voltages (+-8 V, +-10 V).
Observation: q, q', load-cell force (axial, shear), phase sin/cos, reference now, its rate and a
preview, previous action.  Reward terms: hip and thigh tracking (exp kernels), effort (mean
squared normalized voltage), action rate, foot slip (squared foot-belt speed while touching),
and -- weight 0 by default -- knee fidelity to the able-bodied knee angle and belt-force
fidelity to the normative GRF profile.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco

from assets import asset_path
from envs.core.base import GaitEnv
from envs.core.config import Config, RewardWeights, param
from envs.core.metrics import EpisodeMetric, TrackedSignal
from envs.prosthesis.task import ProsthesisTask

__all__ = ["ProsthesisConfig", "ProsthesisRewardWeights", "ProsthesisRigEnv", "vector_env"]

_DEG = 180.0 / math.pi


@dataclass(frozen=True)
class ProsthesisRewardWeights(RewardWeights):
    hip_tracking: float = param(0.5, low=0.0, doc="exp-kernel tracking of the hip height")
    thigh_tracking: float = param(0.5, low=0.0, doc="exp-kernel tracking of the thigh angle")
    effort: float = param(-0.05, high=0.0, doc="mean squared normalized voltage")
    action_rate: float = param(-0.05, high=0.0, doc="mean squared change of the normalized voltages")
    foot_slip: float = param(-0.3, high=0.0, doc="squared foot-belt speed while touching (no-slip stance, no scuffing in swing)")
    knee_fidelity: float = param(0.0, low=0.0, doc="exp kernel of the knee angle vs the able-bodied knee")
    grf_profile: float = param(0.0, low=0.0, doc="exp kernel of the belt force vs the normative GRF profile")


@dataclass(frozen=True)
class ProsthesisConfig(Config):
    control_dt: float = param(0.005, unit="s", low=0.0005, high=0.05, doc="control period (multiple of the 0.5 ms timestep)")
    n_cycles: int = param(3, low=1, high=8, doc="gait cycles per episode (the belt is 24 m long)")
    walking_speed: float = param(1.2, unit="m/s", low=0.5, high=1.8, doc="sets the cadence of the references (normative model)")
    belt_speed: float | None = param(None, unit="m/s", low=0.0, high=2.5, optional=True,
                                     doc="None: the slowest belt on which the no-slip stance needs no knee hyperextension")  # fmt: skip
    contact: bool = param(True, doc="landed on the belt (True) or swinging in the air (False)")
    target_peak_force: float = param(450.0, unit="N", low=50.0, high=1500.0, doc="peak belt force the landing bias aims at")
    belt_stiffness: float = param(2.0e4, unit="N/m", low=5.0e3, high=1.0e6, doc="vertical stiffness of the belt deck")
    belt_damping: float = param(500.0, unit="N s/m", low=0.0, high=1.0e4, doc="vertical damping of the belt deck")
    standoff: float | None = param(None, unit="m", low=0.7, high=1.3, optional=True,
                                   doc="hip axis height above the belt at the mean hip height (None: from target_peak_force)")  # fmt: skip
    knee_flexion_damping: float = param(427.7, unit="N s/m", low=0.0, high=1e4, doc="damper coefficient while the knee flexes")
    knee_extension_damping: float = param(2776.6, unit="N s/m", low=0.0, high=1e4, doc="damper coefficient while the knee extends")
    knee_extension_spring: float = param(
        10.0, unit="N m/rad", low=0.0, high=100.0, doc="extension-assist spring of the knee (0.2 rad preload)"
    )
    foot_offset: float = param(0.01, unit="m", low=-0.05, high=0.05, doc="anterior offset of the foot from the shank axis (alignment)")
    reset_noise_scale: float = param(0.005, unit="m, rad", low=0.0, high=0.1, doc="uniform start noise on q1, q2 (and rates)")
    random_start_phase: bool = param(False, doc="start each episode at a uniformly random gait phase")
    preview_times: tuple[float, ...] = param((0.05, 0.1), unit="s", low=0.0, high=2.0, doc="reference preview horizons", interface=True)
    hip_tracking_scale: float = param(0.005, unit="m", low=1e-5, high=1.0, doc="width of the hip tracking kernel")
    thigh_tracking_scale: float = param(0.035, unit="rad", low=1e-4, high=1.0, doc="width of the thigh tracking kernel")
    knee_scale: float = param(0.17, unit="rad", low=1e-3, high=3.0, doc="width of the knee fidelity kernel")
    grf_scale: float = param(100.0, unit="N", low=1.0, high=1e4, doc="width of the GRF profile kernel")
    reward_weights: ProsthesisRewardWeights = param(ProsthesisRewardWeights(), doc="weights of the reward terms")


class ProsthesisRigEnv(GaitEnv):
    config_class = ProsthesisConfig
    task_class = ProsthesisTask
    model_asset = ("prosthesis", "prosthesis_rig.xml")
    default_camera = "side"
    controlled_actuators = ("hip_motor", "thigh_motor")
    actuator_units = ("V", "V")
    episode_metrics = (
        EpisodeMetric("rmse_hip", "hip_error", "rms", "mm", 1e3),
        EpisodeMetric("rmse_thigh", "thigh_error", "rms", "deg", _DEG),
        EpisodeMetric("max_knee_flexion", "knee_flexion", "max", "deg", _DEG),
        EpisodeMetric("min_knee_flexion", "knee_flexion", "min", "deg", _DEG),
        EpisodeMetric("peak_grf", "vertical_grf", "max", "N"),
        EpisodeMetric("peak_hip_voltage", "hip_voltage", "max_abs", "V"),
        EpisodeMetric("peak_thigh_voltage", "thigh_voltage", "max_abs", "V"),
        EpisodeMetric("rms_hip_voltage", "hip_voltage", "rms", "V"),
        EpisodeMetric("rms_thigh_voltage", "thigh_voltage", "rms", "V"),
        EpisodeMetric("max_foot_slip", "foot_slip", "max_abs", "m/s"),
        EpisodeMetric("saturated_share", "saturated", "mean", "%", 100.0),
    )
    tracked_signals = (
        TrackedSignal("hip_height", ("q", 0), ("reference", 0), "mm", 1e3),
        TrackedSignal("thigh_angle", ("q", 1), ("reference", 1), "deg", _DEG),
    )
    effort_signals = (("hip_voltage", "V"), ("thigh_voltage", "V"), ("vertical_grf", "N"), ("knee_flexion", "rad"))

    def build_spec(self, config):
        spec = mujoco.MjSpec.from_file(str(asset_path(*self.model_asset)))
        deck = spec.joint("belt_deck")
        deck.stiffness = [config.belt_stiffness, 0.0, 0.0]  # linear term of MuJoCo's stiffness polynomial
        deck.damping = [config.belt_damping, 0.0, 0.0]
        spec.actuator("knee_damper").gainprm[2] = -max(config.knee_flexion_damping, config.knee_extension_damping, 1.0)
        knee = spec.joint("knee")  # extension assist: a preloaded spring towards (past) full extension
        knee.stiffness = [config.knee_extension_spring, 0.0, 0.0]
        knee.springref = 0.2
        for name in ("foot_blade", "foot_tip"):  # alignment: the foot ahead of (+) or behind the shank axis
            element = spec.geom(name) if name == "foot_blade" else spec.site(name)
            element.pos = [element.pos[0], element.pos[1], config.foot_offset]
        return spec

    @property
    def rig(self):
        """The analytic model (envs/prosthesis/model.py) a controller may use."""
        return self.task.rig


def vector_env(num_envs: int, **kwargs):
    """Gymnasium vector entry point: ``num_envs`` rigs on ``mujoco.batch`` (envs/core/batch.py)."""
    from envs.core.batch import BatchVectorEnv

    return BatchVectorEnv(ProsthesisRigEnv, num_envs, **kwargs)
