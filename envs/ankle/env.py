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

import numpy as np

from envs.ankle.load import FootLoad
from envs.ankle.mjcf import ankle_spec
from envs.ankle.model import JOINTS, AnkleDynamics
from envs.ankle.reference import SOURCE_STRIDE_FREQUENCY, ankle_reference
from envs.core.base import GaitEnv
from envs.core.config import Config, RewardWeights, param
from envs.core.layout import Layout
from envs.core.metrics import EpisodeMetric, TrackedSignal
from envs.core.normative import normative_gait
from envs.core.rewards import action_rate, exp_tracking, normalized_effort, stack_terms

__all__ = ["AnkleConfig", "AnkleRewardWeights", "BionicAnkleEnv", "reward_terms"]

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
    preview_times: tuple[float, ...] = param((0.05, 0.1), unit="s", low=0.0, high=2.0, doc="reference preview horizons")
    tracking_scale: float = param(0.05, unit="rad", low=1e-4, high=1.0, doc="width of the tracking kernel")
    cop_lateral: float = param(0.0, unit="m", low=-0.05, high=0.05, doc="lateral (+Y) offset of the centre of pressure")
    platform_radius: float | None = param(None, unit="m", low=0.04, high=0.08, optional=True,
                                          doc="rod joint radius r = r2 on the plate (None: MJCF's 0.06)")  # fmt: skip
    rod_length: float | None = param(None, unit="m", low=0.10, high=0.12, optional=True, doc="rod length L (None: MJCF's 0.11)")
    reward_weights: AnkleRewardWeights = param(AnkleRewardWeights(), doc="weights of the reward terms")


def reward_terms(theta_error, action, previous_action, tracking_scale):
    """Unweighted (tracking, effort, action_rate), batch-ready: (..., 2) inputs -> (..., 3)."""
    return stack_terms(exp_tracking(theta_error, tracking_scale), normalized_effort(action, 1.0), action_rate(action, previous_action))


class BionicAnkleEnv(GaitEnv):
    config_class = AnkleConfig
    model_asset = ("ankle", "ankle.xml")
    reward_terms = ("tracking", "effort", "action_rate")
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

    def _setup(self):
        cfg = self.config
        m = self.model
        self._qpos_idx = np.array([m.joint(j).qposadr[0] for j in JOINTS])
        self._dof_idx = np.array([m.joint(j).dofadr[0] for j in JOINTS])
        if list(self._qpos_idx[:2]) != [0, 1] or list(self._dof_idx[:2]) != [0, 1]:
            raise ValueError("ankle MJCF: arc_rotation and plate_pitch must be the first two joints")
        self._slider_q, self._slider_v = int(self._qpos_idx[3]), int(self._dof_idx[3])
        self._tracking_scale = cfg.tracking_scale
        self._ctrl_gain = self.action_scale.half_range if np.allclose(self.action_scale.centre, 0) else None
        self._plate = m.body("foot_plate").id
        self._plate_com = m.body_ipos[self._plate].copy()
        self.dynamics = AnkleDynamics.from_model(m)
        self.geometry = self.dynamics.geometry
        self.reference = ankle_reference()
        self.stride_frequency = (
            SOURCE_STRIDE_FREQUENCY if cfg.walking_speed is None else float(normative_gait().stride_frequency(cfg.walking_speed))
        )
        self.episode_duration = cfg.n_cycles / self.stride_frequency
        self.foot_load = FootLoad.from_model(m, cfg.robot_mass, cfg.cop_lateral)
        self._preview = np.concatenate([[0.0], np.asarray(cfg.preview_times) * self.stride_frequency])
        self._episode_steps = int(np.ceil(self.episode_duration / self.dt - 0.5)) + 1
        self._obs = np.zeros(self._observation_layout().size)
        self._step_index = 0
        self._schedule = self._make_schedule(0.0, 1)

    episode_attributes = GaitEnv.episode_attributes + ("_step_index", "_schedule", "_obs")

    def _observation_layout(self) -> Layout:
        n = len(self.config.preview_times)
        return Layout((
            ("theta", 2, "rad"), ("theta_rate", 2, "rad/s"),
            ("actuator_position", 2, "rad, m"), ("actuator_velocity", 2, "rad/s, m/s"),
            ("phase", 2, "sin, cos"), ("reference", 2, "rad"), ("reference_rate", 2, "rad/s"),
            ("reference_preview", 2 * n, "rad"), ("foot_load", 2, "N, m"), ("previous_action", 2, "1"),
        ))  # fmt: skip

    # -- schedule: everything that depends on time only, for a whole episode in one call ----
    def _make_schedule(self, phase0: float, steps: int) -> dict[str, np.ndarray]:
        """Per control step k (time k dt): phase sin/cos, reference (+ preview), rate, foot load."""
        phase = np.mod(phase0 + np.arange(steps) * self.dt * self.stride_frequency, 1.0)
        angle = 2.0 * np.pi * phase
        force, cop = self.foot_load(phase)
        return {
            "phase": phase,
            # obs columns 8.. : sin, cos, reference, reference rate, preview, load force, COP x
            "obs": np.column_stack(
                [
                    np.sin(angle),
                    np.cos(angle),
                    self.reference.evaluate(phase, 0),
                    self.reference.evaluate(phase, 1) * self.stride_frequency,
                    self.reference.evaluate(phase[:, None] + self._preview[1:], 0).reshape(steps, -1),
                    force,
                    cop[:, 0],
                ]
            ),  # fmt: skip
            "force": np.asarray(force, dtype=float),
            "arm": cop - self._plate_com,  # plate frame
        }

    def _row(self):
        k = self._step_index
        if k >= len(self._schedule["phase"]):  # stepping past the episode end: extend
            self._schedule = self._make_schedule(self._phase0, k + self._episode_steps)
        return k

    @property
    def phase(self) -> float:
        return float(self._schedule["phase"][self._row()])

    # -- state ------------------------------------------------------------------------------
    def _get_obs(self):
        d, obs, k = self.data, self._obs, self._row()
        qpos, qvel = d.qpos, d.qvel
        obs[0:2] = qpos[0:2]  # theta
        obs[2:4] = qvel[0:2]  # theta rate
        obs[4], obs[5] = qpos[0], qpos[self._slider_q]  # alpha, l
        obs[6], obs[7] = qvel[0], qvel[self._slider_v]
        obs[8:-2] = self._schedule["obs"][k]
        obs[-2:] = self._prev_action
        return obs.copy()

    def _start_phase(self) -> float:
        return float(self.np_random.uniform()) if self.config.random_start_phase else 0.0

    def reset_model(self):
        self._step_index = 0
        phase0 = self._start_phase()
        self._schedule = self._make_schedule(phase0, self._episode_steps)
        self._phase0 = phase0
        qpos, qvel = self._sample_initial_state(self.config.reset_noise_scale)
        self.set_state(qpos, qvel)
        self._prev_action = np.zeros(self.model.nu)
        self._last_obs = self._get_obs()
        self._last_metrics = self._metrics()
        return self._last_obs

    def nominal_state(self):
        """Loop-closed pose and velocity on the reference at the start phase."""
        phase = self._phase0
        theta = self.reference.evaluate(phase, 0)
        rate = self.reference.evaluate(phase, 1) * self.stride_frequency
        return self._closed_state(theta, rate)

    def _closed_state(self, theta, rate):
        qpos = self.model.qpos0.copy()
        qvel = np.zeros(self.model.nv)
        jq, _ = self.geometry.joint_jacobian(theta)
        qpos[self._qpos_idx] = self.geometry.joint_coordinates(theta)
        qvel[self._dof_idx] = jq @ rate
        return qpos, qvel

    def _sample_initial_state(self, noise_scale):
        qpos, qvel = self.nominal_state()
        if noise_scale > 0:  # noise in the independent coordinates keeps the loop closed
            theta = qpos[self._qpos_idx[:2]] + self.np_random.uniform(-noise_scale, noise_scale, 2)
            rate = qvel[self._dof_idx[:2]] + self.np_random.uniform(-noise_scale, noise_scale, 2)
            qpos, qvel = self._closed_state(theta, rate)
        return qpos, qvel

    # -- actuation and load -----------------------------------------------------------------
    def _apply_action(self, action):
        """Actuator commands plus the foot load as a wrench on the plate, held for one control step."""
        k = self._row()
        force = self._schedule["force"][k]
        ax, ay, az = self._schedule["arm"][k]
        cx, sx = math.cos(self.data.qpos[0]), math.sin(self.data.qpos[0])
        cy, sy = math.cos(self.data.qpos[1]), math.sin(self.data.qpos[1])
        # world arm = Rot(x) Rot(y) arm (from qpos, so the wrench is a function of the state only)
        x, z = cy * ax + sy * az, -sy * ax + cy * az
        wrench = self.data.xfrc_applied[self._plate]
        wrench[2] = force
        wrench[3] = (cx * ay - sx * z) * force  # arm x (0, 0, F)
        wrench[4] = -x * force
        self.data.ctrl[:] = action * self._ctrl_gain if self._ctrl_gain is not None else self.action_scale.to_physical(action)
        self._step_index += 1

    # -- reward and metrics -----------------------------------------------------------------
    def _tracking_error(self):
        return self._obs[0:2] - self._obs[10:12]

    def _reward_terms(self, action):
        return reward_terms(self._tracking_error(), action, self._prev_action, self._tracking_scale)

    def loop_residual(self) -> float:
        """Position error of the closed rod loop (m), at the last physics substep."""
        # equality rows come first in MuJoCo's constraint list; the weld's first 3 are positional
        if self.data.nefc < 6:
            return 0.0
        p = self.data.efc_pos[:3]
        return math.sqrt(p @ p)

    def _metrics(self):
        ex, ey = self._tracking_error().tolist()
        torque, force = self.data.actuator_force.tolist()
        return {
            "tracking_error_x": ex,
            "tracking_error_y": ey,
            "arc_torque": torque,
            "slider_force": force,
            "loop_residual": self.loop_residual(),
            "foot_load": float(self._obs[-4]),
        }
