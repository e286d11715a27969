"""gaitgym/ProsthesisRig-v0: the leg-prosthesis test robot on a treadmill (Richter et al. 2015).

Richter, Simon, Smith, Samorezov, "Dynamic modeling, parameter estimation and control of a leg
prosthesis test robot", Applied Mathematical Modelling 39 (2015) 559-573.  The env is documented
in :class:`ProsthesisRigEnv` (``help()`` shows it); the paper's Lagrangian model and the parameter
choices are in :mod:`gaitgym.envs.prosthesis.model`, the stance geometry and landing in
:mod:`gaitgym.envs.prosthesis.task`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from gaitgym.assets import asset_path
from gaitgym.envs.core.base import GaitEnv
from gaitgym.envs.core.config import GaitConfig, RewardWeights, param
from gaitgym.envs.core.docs import document_arguments
from gaitgym.envs.core.metrics import NONNEGATIVE, EpisodeMetric, SafetyEvent, TrackedSignal
from gaitgym.envs.prosthesis.task import ProsthesisTask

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
class ProsthesisConfig(GaitConfig):
    control_dt: float = param(0.005, unit="s", low=0.0005, high=0.05, doc="control period (multiple of the 0.5 ms timestep)")
    n_cycles: int = param(3, low=1, high=8, doc="gait cycles per episode (the belt is 24 m long)")
    walking_speed: float = param(
        1.2, unit="m/s", low=0.5, high=1.8, randomizable=True, doc="sets the cadence of the references (normative model)"
    )
    belt_speed: float | None = param(None, unit="m/s", low=0.0, high=2.5, optional=True, randomizable=True,
                                     doc="None: the slowest belt on which the no-slip stance needs no knee hyperextension")  # fmt: skip
    contact: bool = param(True, doc="landed on the belt (True) or swinging in the air (False)")
    target_peak_force: float = param(
        450.0, unit="N", low=50.0, high=1500.0, randomizable=True, doc="peak belt force the landing bias aims at"
    )
    belt_stiffness: float = param(2.0e4, unit="N/m", low=5.0e3, high=1.0e6, randomizable=True, doc="vertical stiffness of the belt deck")
    belt_damping: float = param(500.0, unit="N s/m", low=0.0, high=1.0e4, randomizable=True, doc="vertical damping of the belt deck")
    standoff: float | None = param(None, unit="m", low=0.7, high=1.3, optional=True,
                                   doc="hip axis height above the belt at the mean hip height (None: from target_peak_force)")  # fmt: skip
    knee_flexion_damping: float = param(
        427.7, unit="N s/m", low=0.0, high=1e4, randomizable=True, doc="damper coefficient while the knee flexes"
    )
    knee_extension_damping: float = param(
        2776.6, unit="N s/m", low=0.0, high=1e4, randomizable=True, doc="damper coefficient while the knee extends"
    )
    knee_extension_spring: float = param(
        10.0, unit="N m/rad", low=0.0, high=100.0, randomizable=True, doc="extension-assist spring of the knee (0.2 rad preload)"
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


def _lift_off(values):
    """The gait phase at which the foot leaves the belt (its contact force falling below 1 N), the
    median over the episode's cycles; NaN if it never does."""
    touching = values["contact_force"] >= 1.0
    leaves = np.flatnonzero(touching[:-1] & ~touching[1:]) + 1
    return float(np.median(values["gait_phase"][leaves])) if leaves.size else float("nan")


@document_arguments
class ProsthesisRigEnv(GaitEnv):
    """A PRR robot emulates a walker's hip over a passive prosthetic knee on a treadmill belt.

    ## Description

    A ballscrew slide sets the hip height q1, a worm-driven rotary stage on it the thigh angle q2
    (from the horizontal; -90 deg is a vertical thigh), and a passive transfemoral prosthesis
    hangs from the stage: a knee hinge q3 (flexion negative, stop at 0) with a direction-dependent
    hydraulic damper and a small extension-assist spring, and a blade foot on a treadmill belt.
    The robot tracks the normative hip height and thigh angle at ``walking_speed`` with its two
    amplifier voltages, landed on the belt (``contact=True``: the stage is biased so that the
    peak belt force reaches ``target_peak_force``) or swinging in the air.  The treadmill is
    MuJoCo-native: a belt body driven at ``belt_speed`` by a velocity servo on a deck sprung by
    ``belt_stiffness``; the foot-belt friction contact holds the foot in stance (no slip).

    ## Action Space

    ``Box(-1, 1, (2,), float32)``, mapped affinely to the amplifier voltages:

    | index | actuator | unit | range |
    |---|---|---|---|
    | 0 | `hip_motor`: hip-slide amplifier (thrust 482 N/V) | V | -8 ... 8 |
    | 1 | `thigh_motor`: rotary-stage amplifier (15 N m/V) | V | -10 ... 10 |

    The knee damper's check valve and the belt drive are set by the env.

    ## Observation Space

    ``Box(-inf, inf, (20,), float64)`` with the default two preview horizons
    (``env.unwrapped.observation_structure``):

    | name | size | unit | content |
    |---|---|---|---|
    | `q` | 3 | m, rad, rad | hip height, thigh angle, knee angle |
    | `q_rate` | 3 | m/s, rad/s, rad/s | their rates |
    | `load_cell` | 2 | N | axial and shear force between shank and foot |
    | `phase` | 2 | – | sin, cos of the gait phase |
    | `reference` | 2 | m, rad | hip height and thigh angle references now |
    | `reference_rate` | 2 | m/s, rad/s | their rates |
    | `reference_preview` | 2 per horizon | m, rad | references at the `preview_times` horizons |
    | `previous_action` | 2 | – | last normalized action |

    ## Rewards

    ``hip_tracking`` and ``thigh_tracking`` (exp kernels of width ``hip_tracking_scale``,
    ``thigh_tracking_scale``; weights 0.5, 0.5), ``effort`` (mean squared normalized voltage,
    -0.05), ``action_rate`` (-0.05), ``foot_slip`` (squared foot-belt speed while touching, m^2/s^2,
    -0.3), and with weight 0 by default ``knee_fidelity`` (knee vs the able-bodied knee) and
    ``grf_profile`` (belt force vs the normative GRF profile scaled to the target).  Metrics in
    ``info``: ``hip_error`` (m), ``thigh_error`` (rad), ``knee_flexion`` (rad), ``vertical_grf``
    (N, on the deck's support, as a force-plate treadmill measures it: the deck's own spring and
    damper dynamics included, so it overshoots the contact and reads about -40 N as the deck
    rebounds after lift-off), ``contact_force`` (N, the foot-belt contact's normal force: the
    belt's touch sensor), ``gait_phase``, ``hip_voltage``, ``thigh_voltage`` (V), ``foot_slip``
    (m/s), ``saturated`` (1 while an amplifier is at its limit).  Episode metrics include both
    peaks and ``lift_off_phase`` (% of the cycle at which the contact force falls below 1 N).

    ## Starting State

    Landed: at the no-slip stance's first belt contact (``landing_phase``, about 2 % of the cycle
    after heel strike) with the knee on that stance and the deck under the foot; in the air: at
    heel strike with the knee straight.  Uniform noise of ``reset_noise_scale`` on q1, q2 and
    their rates; ``random_start_phase=True`` starts at a random phase.

    ## Episode End

    Truncation after ``n_cycles`` gait cycles; no termination.  A diverging simulation truncates
    with ``info["sim_unstable"]``.

    ## Version History

    - v0: initial version (gaitgym 0.1).
    """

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
        EpisodeMetric("peak_grf", "vertical_grf", "max", "N", bounds=NONNEGATIVE),
        EpisodeMetric("peak_contact_force", "contact_force", "max", "N", bounds=NONNEGATIVE),
        EpisodeMetric("lift_off_phase", "contact_force", _lift_off, "%", 100.0, keys=("contact_force", "gait_phase"), bounds=(0.0, 100.0)),
        EpisodeMetric("peak_hip_voltage", "hip_voltage", "max_abs", "V"),
        EpisodeMetric("peak_thigh_voltage", "thigh_voltage", "max_abs", "V"),
        EpisodeMetric("rms_hip_voltage", "hip_voltage", "rms", "V"),
        EpisodeMetric("rms_thigh_voltage", "thigh_voltage", "rms", "V"),
        EpisodeMetric("max_foot_slip", "foot_slip", "max_abs", "m/s"),
        EpisodeMetric("saturated_share", "saturated", "mean", "%", 100.0, bounds=(0.0, 100.0)),
    )
    primary_metric = "rmse_thigh"
    safety_events = (
        # a foot held by the belt moves with it to within ~0.03 m/s; a slipping one by ~0.8 m/s (about the belt speed)
        SafetyEvent("belt_slip", "max_foot_slip", 0.1, "the foot slid over the belt faster than 0.1 m/s while touching it"),
        SafetyEvent("rail_saturation", "saturated_share", 5.0, "an amplifier sat at its voltage rail for more than 5 % of the episode"),
    )
    # the belt deck's compliance, damper settings +-20 %, another walking speed, amplifier gains +-10 %
    robustness_suite = {
        "vary": {"belt_stiffness": [15000, 30000]},  # (the nominal 20000 is the nominal column)
        "randomize": {"belt_stiffness": [15000, 30000], "knee_flexion_damping": [342, 513], "knee_extension_damping": [2221, 3332],
                      "walking_speed": [1.0, 1.4], "actuator_strength": [0.9, 1.1]},
    }  # fmt: skip
    tracked_signals = (
        TrackedSignal("hip_height", ("q", 0), ("reference", 0), "mm", 1e3),
        TrackedSignal("thigh_angle", ("q", 1), ("reference", 1), "deg", _DEG),
    )
    effort_signals = (("hip_voltage", "V"), ("thigh_voltage", "V"), ("vertical_grf", "N"), ("knee_flexion", "rad"))

    # the knee spring is the model's alone; the deck and the damper also set the task's numbers
    model_config_fields = GaitEnv.model_config_fields + ("knee_extension_spring",)
    model_config_arrays = ("jnt_stiffness", "dof_damping")

    def build_spec(self, config):
        """The foot's alignment (geometry: fixed per env) and the knee spring's preload."""
        spec = mujoco.MjSpec.from_file(str(asset_path(*self.model_asset)))
        spec.joint("knee").springref = 0.2  # extension assist: a preloaded spring towards (past) full extension
        for name in ("foot_blade", "foot_tip"):  # alignment: the foot ahead of (+) or behind the shank axis
            element = spec.geom(name) if name == "foot_blade" else spec.site(name)
            element.pos = [element.pos[0], element.pos[1], config.foot_offset]
        return spec

    def apply_model_config(self, arrays, config):
        """Deck suspension, knee damper strength and extension spring on the compiled model."""
        super().apply_model_config(arrays, config)
        deck, knee = self.model.joint("belt_deck"), self.model.joint("knee")
        arrays["jnt_stiffness"][deck.id] = config.belt_stiffness
        arrays["dof_damping"][deck.dofadr[0]] = config.belt_damping
        arrays["jnt_stiffness"][knee.id] = config.knee_extension_spring
        damper = self.model.actuator("knee_damper").id
        arrays["actuator_gainprm"][damper, 2] = -max(config.knee_flexion_damping, config.knee_extension_damping, 1.0)

    @property
    def rig(self):
        """The analytic model (envs/prosthesis/model.py) a controller may use."""
        return self.task.rig


def vector_env(num_envs: int, **kwargs):
    """Gymnasium vector entry point: ``num_envs`` rigs on ``mujoco.batch`` (envs/core/batch.py)."""
    from gaitgym.envs.core.batch import BatchVectorEnv

    return BatchVectorEnv(ProsthesisRigEnv, num_envs, **kwargs)
