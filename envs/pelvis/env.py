"""gaitgym/PelvisSwingAssist-v0: a robot at the pelvis swings a paralyzed leg over a treadmill.

Source: "Robotic configuration for paralyzed swing leg with effort minimization of stance hip
torques and bounded stance hip orientation" (body-weight-supported treadmill training).  The env
is documented in :class:`PelvisSwingAssistEnv` (``help()`` shows it); the task logic is in
:mod:`gaitgym.envs.pelvis.task`, the passive leg moments in :mod:`gaitgym.envs.pelvis.passive`,
the treadmill in :mod:`gaitgym.envs.core.treadmill`.

Deviations from the source, and the readings of what it leaves open:

* Hip segment: Table 1's ``hip`` 0.15 m is read as the segment joining the two hip joints, so the
  hip joint centres are 0.15 m apart (human hip joint centres are 0.16-0.20 m apart; reading it
  as half the pelvis width would put them 0.30 m apart, wider than the pelvis), and the trunk's
  centre of mass is on the midline between them.  This halves the lever of the swing leg's
  weight about the stance hip -- the tilt moment the source found most of the effort going to --
  compared with the 0.30 m reading (tested: the geometry, and MuJoCo's static tilt moment).
* Upper-leg inertia: the printed diag(30.16, 0.035, 1.15) kg m^2 violates the triangle
  inequality (30.16 > 0.035 + 1.15; MuJoCo rejects it).  1.15 is also impossible for a 9.54 kg
  segment 0.47 m long whose centre of mass is 0.17 m below the hip: its radius of gyration
  (0.347 m) exceeds the largest distance of any of its points from the centre of mass (about
  0.30 m).  Both transverse moments are therefore set from de Leva's (1996) radius of gyration of
  the thigh, 0.329 of the segment length: 9.54 (0.329 * 0.47)^2 = 0.228 kg m^2; the
  longitudinal 0.035 is kept.  ``thigh_inertia`` overrides them; impossible values are refused.
* Ground: the belt is simulated (friction contact with heel and toe spheres, shank and thigh; a
  moving surface at the treadmill speed), not only a constraint of the optimization.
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
from gaitgym.envs.pelvis.task import SwingTask

__all__ = ["PelvisSwingAssistEnv", "SwingConfig", "SwingRewardWeights", "vector_env"]

_DEG = 180.0 / math.pi


@dataclass(frozen=True)
class SwingRewardWeights(RewardWeights):
    leg_tracking: float = param(0.1, low=0.0, doc="exp kernel of the swing-leg angles vs their references")
    terminal_error: float = param(-1.0, high=0.0, doc="heel-strike angle and heel position error (last step)")
    effort: float = param(-0.5, high=0.0, doc="sum w tau^2 of the robot moments, normalized by the limit")
    pelvis_bound: float = param(-10.0, high=0.0, doc="squared excursion (rad^2) of tilt/swivel past their bounds")
    scuff: float = param(-0.5, high=0.0, doc="the step's mean belt normal force (in leg weights, every physics step) while the foot scuffs")
    action_rate: float = param(-0.05, high=0.0, doc="mean squared change of the normalized moments")


@dataclass(frozen=True)
class SwingConfig(GaitConfig):
    control_dt: float = param(0.01, unit="s", low=0.001, high=0.05, doc="control period (multiple of the 1 ms timestep)")
    swing_duration: float | None = param(0.45, unit="s", low=0.2, high=1.0, optional=True, randomizable=True,
                                         doc="toe-off to heel strike (source: 0.45, 0.60); None: normative at the speed")  # fmt: skip
    treadmill_speed: float = param(1.25, unit="m/s", low=0.3, high=2.0, randomizable=True, doc="belt speed (source: 0.75, 1.25, 1.75)")
    moment_limit: float = param(300.0, unit="N m", low=1.0, high=2000.0, doc="the robot's stance-hip moment limit")
    tilt_bound: float = param(30.0, unit="deg", low=1.0, high=90.0, doc="pelvis tilt bound (penalized beyond)")
    swivel_bound: float = param(30.0, unit="deg", low=1.0, high=90.0, doc="pelvis swivel bound (source: 30)")
    effort_weights: tuple[float, ...] = param((1.0, 1.0), low=0.0, doc="w_4, w_5 of the effort sum w tau^2")
    thigh_inertia: tuple[float, ...] = param((0.228, 0.228, 0.035), unit="kg m^2", low=0.0,
                                             doc="upper-leg principal inertia (MuJoCo x, y, z axes)")  # fmt: skip
    leg_mass_scale: float = param(1.0, low=0.5, high=2.0, randomizable=True,
                                  doc="scale of the swing leg's masses and inertias (the subject's build)")  # fmt: skip
    tracking_scale: float = param(0.3, unit="rad", low=1e-3, doc="leg tracking kernel width")
    terminal_angle_scale: float = param(0.1, unit="rad", low=1e-3, doc="terminal angle error scale")
    terminal_position_scale: float = param(0.05, unit="m", low=1e-3, doc="terminal heel position error scale")
    reset_noise_scale: float = param(0.02, unit="rad, rad/s", low=0.0, high=0.2, doc="uniform start noise on the 7 angles and rates")
    passive_substeps: bool = param(
        False,
        doc="passive moments (leg and stance hip) evaluated exactly at every physics step (a kernel; slower) "
        "instead of their elastic part linearized per control step inside MuJoCo where the joints move slowly",
    )
    reward_weights: SwingRewardWeights = param(SwingRewardWeights(), doc="weights of the reward terms")

    def validate(self):
        if len(self.effort_weights) != 2:
            raise ValueError(f"SwingConfig.effort_weights must be 2 numbers (w_4, w_5), got {self.effort_weights!r}")
        if len(self.thigh_inertia) != 3:
            raise ValueError(f"SwingConfig.thigh_inertia must be 3 principal moments (kg m^2), got {self.thigh_inertia!r}")
        steps = None if self.swing_duration is None else self.swing_duration / self.control_dt
        if steps is not None and not math.isclose(steps, round(steps), abs_tol=1e-6):
            raise ValueError(
                f"SwingConfig.control_dt = {self.control_dt} s must divide swing_duration = {self.swing_duration} s "
                "(the swing must last an integer multiple of control steps)"
            )


def _window_min(values):
    """The lowest clearance (m) inside the clearance window, over every physics step (NaN: no step in it)."""
    window = values["window_clearance"]
    window = window[np.isfinite(window)]
    return window.min() if window.size else float("nan")


@document_arguments
class PelvisSwingAssistEnv(GaitEnv):
    """A robot at the pelvis swings a paralyzed leg from toe-off to heel strike over a treadmill.

    ## Description

    Body-weight-supported treadmill training: the robot holds the upper trunk at the stance hip,
    prescribes the stance hip's three translations (stiff servos following the gait model's
    pelvis displacement continuously) and applies the two stance-hip moments tau_4 (tilt, about the forward
    axis: abducting the stance hip) and tau_5 (swivel, about the vertical).  The paralyzed swing
    leg (3-hinge hip, knee, ankle; tau_6 ... tau_10 = 0) moves only through the pelvis motion,
    gravity and its passive joint moments (:mod:`gaitgym.envs.pelvis.passive`).  The robot should
    bring the leg to the heel-strike state with little effort and a bounded pelvis orientation.

    ## Action Space

    ``Box(-1, 1, (2,), float32)``, mapped affinely to the stance-hip moments:

    | index | actuator | unit | range |
    |---|---|---|---|
    | 0 | `tilt_motor`: tau_4 | N m | -moment_limit ... moment_limit (300) |
    | 1 | `swivel_motor`: tau_5 | N m | -moment_limit ... moment_limit (300) |

    ## Observation Space

    ``Box(-inf, inf, (46,), float64)`` (``env.unwrapped.observation_structure``):

    | name | size | unit | content |
    |---|---|---|---|
    | `q` | 7 | rad | tilt, swivel, hip flexion, adduction, internal rotation, knee flexion, ankle dorsiflexion |
    | `q_rate` | 7 | rad/s | their rates |
    | `stance_hip` | 3 | m | stance hip translation (prescribed) |
    | `progress` | 1 | – | swing progress t / `swing_duration` (1 = heel strike) |
    | `time_remaining` | 1 | s | time to heel strike |
    | `reference` | 7 | rad | gait-model angles now |
    | `reference_rate` | 7 | rad/s | their rates |
    | `target` | 7 | rad | heel-strike angles |
    | `heel_error` | 3 | m | heel position minus its heel-strike target |
    | `foot_clearance` | 1 | m | lower of heel and toe above the belt |
    | `previous_action` | 2 | – | last normalized action |

    ## Rewards

    ``leg_tracking`` (exp kernel of width ``tracking_scale``, weight 0.1), ``terminal_error``
    (last step only: angle errors over ``terminal_angle_scale`` and heel error over
    ``terminal_position_scale``, squared; -1), ``effort`` (sum w tau^2 normalized by the limit,
    ``effort_weights``; -0.5), ``pelvis_bound`` (squared excursion past +-``tilt_bound``,
    +-``swivel_bound``; -10), ``scuff`` (the step's mean belt normal force in leg weights while
    the foot touches it from 10 % of the swing until the step before heel strike; -0.5),
    ``action_rate`` (-0.05).  The stance hip's own passive moments act on tilt and swivel (its
    adduction and rotation ranges, so past +30 deg of tilt and +-60 deg of swivel its hard limits
    stop the pelvis).  Metrics in ``info``: heel position and joint errors, the moments,
    pelvis tilt and swivel, stance-hip servo force, heel slip against the belt.  The contact
    metrics see every 1 ms physics step of the 10 ms control step, not only its end (a toe can
    brush the belt for 3 ms between two samples): ``foot_clearance`` (m, the step's lowest gap
    between sole and belt -- a real gap: the belt is simulated; negative: pressed into the belt's
    soft contact), ``window_clearance`` (the lowest inside the mid-swing clearance window; +inf
    outside it), ``belt_force`` (N, the step's peak), ``scuff_force`` (N, peak), ``scuff_time``
    (s) and ``scuff_impulse`` (N s) of the scuffing, ``foot_slip`` (m/s, the fastest the sole
    slides against the belt where it touches).

    ## Starting State

    The gait model's toe-off pose and rates, the belt running, plus uniform noise of
    ``reset_noise_scale`` on the 7 angles (rad) and rates (rad/s), drawn again while the foot
    would start inside the belt (the reference toe touches it at toe-off).

    ## Episode End

    Truncation at heel strike, after ``swing_duration`` (the foot arriving on the belt is the
    goal); no termination.

    ## Version History

    - v0: initial version (gaitgym 0.1): hip joints 0.15 m apart, the treadmill belt simulated.
    """

    config_class = SwingConfig
    task_class = SwingTask
    model_asset = ("pelvis", "pelvis_swing.xml")
    default_camera = "side"
    controlled_actuators = ("tilt_motor", "swivel_motor")
    actuator_units = ("N m", "N m")
    episode_metrics = (
        EpisodeMetric("final_position_error", "position_error", "final", "mm", 1e3, bounds=NONNEGATIVE),
        EpisodeMetric("final_joint_error", "joint_error", "final", "deg", _DEG, bounds=NONNEGATIVE),
        EpisodeMetric("robot_effort", "effort", "sum", "N^2 m^2 s", bounds=NONNEGATIVE),
        EpisodeMetric(
            "tilt_effort_share",
            "tilt_moment",
            lambda v: (v["tilt_moment"] ** 2).sum() / max(float((v["tilt_moment"] ** 2 + v["swivel_moment"] ** 2).sum()), 1e-12),
            "1",
            keys=("tilt_moment", "swivel_moment"),
            bounds=(0.0, 1.0),
        ),  # fmt: skip
        EpisodeMetric("peak_tilt", "pelvis_tilt", "max_abs", "deg", _DEG),
        EpisodeMetric("peak_swivel", "pelvis_swivel", "max_abs", "deg", _DEG),
        EpisodeMetric("min_foot_clearance", "window_clearance", _window_min, "mm", 1e3, keys=("window_clearance",)),
        EpisodeMetric("peak_tilt_moment", "tilt_moment", "max_abs", "N m"),
        EpisodeMetric("peak_swivel_moment", "swivel_moment", "max_abs", "N m"),
        EpisodeMetric("peak_stance_hip_force", "stance_hip_force", "max_abs", "N"),
        EpisodeMetric("heel_strike_slip", "heel_slip", "final", "m/s"),
        EpisodeMetric("peak_scuff_force", "scuff_force", "max", "N", bounds=NONNEGATIVE),
        EpisodeMetric("scuff_duration", "scuff_time", "sum", "s", bounds=NONNEGATIVE),
        EpisodeMetric("scuff_impulse", "scuff_impulse", "sum", "N s", bounds=NONNEGATIVE),
        EpisodeMetric("max_foot_slip", "foot_slip", "max", "m/s", bounds=NONNEGATIVE),
    )
    primary_metric = "final_position_error"
    safety_events = (
        SafetyEvent("scuff", "scuff_impulse", 0.0, "the foot touched the belt inside the clearance window (at any physics step)"),
        # the optimum rides the bound and its replay overshoots it by up to ~0.7 deg
        SafetyEvent("swivel_past_bound", "peak_swivel", 31.0, "the pelvis swivelled more than 1 deg past the source's +-30 deg bound"),
    )
    # the source's treadmill speeds and swing durations, a lighter or heavier leg
    robustness_suite = {
        # (the belt speed barely matters in the air once the swing duration is fixed: the leg's mass does)
        "vary": {"leg_mass_scale": [0.8, 1.25]},
        "randomize": {"swing_duration": {"choice": [0.45, 0.6]}, "treadmill_speed": [0.75, 1.75], "leg_mass_scale": [0.8, 1.25]},
    }
    tracked_signals = (
        TrackedSignal("pelvis_tilt", ("q", 0), ("reference", 0), "deg", _DEG),
        TrackedSignal("pelvis_swivel", ("q", 1), ("reference", 1), "deg", _DEG),
        TrackedSignal("hip_flexion", ("q", 2), ("reference", 2), "deg", _DEG),
        TrackedSignal("knee_flexion", ("q", 5), ("reference", 5), "deg", _DEG),
        TrackedSignal("ankle_dorsiflexion", ("q", 6), ("reference", 6), "deg", _DEG),
    )
    effort_signals = (("tilt_moment", "N m"), ("swivel_moment", "N m"), ("foot_clearance", "m"))

    model_config_arrays = ("body_mass", "body_inertia")
    LEG = ("thigh", "shank", "foot")

    def apply_model_config(self, arrays, config):
        """The swing leg's masses and inertias scaled by ``leg_mass_scale`` (the subject's build)."""
        super().apply_model_config(arrays, config)
        for body in self.LEG:
            b = self.model.body(body).id
            arrays["body_mass"][b] = self._mjcf_arrays["body_mass"][b] * config.leg_mass_scale
            arrays["body_inertia"][b] = self._mjcf_arrays["body_inertia"][b] * config.leg_mass_scale

    def build_spec(self, config):
        spec = mujoco.MjSpec.from_file(str(asset_path(*self.model_asset)))
        spec.body("thigh").inertia = list(config.thigh_inertia)
        for name in self.controlled_actuators:
            spec.actuator(name).ctrlrange = [-config.moment_limit, config.moment_limit]
        return spec

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        belt = self.model.body("belt").id  # the running surface where the reference heel lands and toe leaves
        self.model.body_pos[belt, 2] += self.task.belt_height - self.task.treadmill.top(self.model)


def vector_env(num_envs: int, **kwargs):
    """Gymnasium vector entry point: ``num_envs`` swing simulations on ``mujoco.batch``."""
    from gaitgym.envs.core.batch import BatchVectorEnv

    return BatchVectorEnv(PelvisSwingAssistEnv, num_envs, **kwargs)
