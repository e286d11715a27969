"""Task logic of gaitgym/BionicAnkle-v0 as batch-ready functions (see ``envs/core/task.py``).

Signals (time only): phase sin/cos, reference theta now, its rate, the preview, the foot load
(vertical force, COP x) and the load's lever arm about the plate's centre of mass.  The load is
applied as a wrench on the plate, computed from the state at the start of each control step and
held over it.
"""

from __future__ import annotations

import numpy as np

from gaitgym.envs.ankle.load import FootLoad
from gaitgym.envs.ankle.model import JOINTS, AnkleDynamics
from gaitgym.envs.ankle.reference import SOURCE_STRIDE_FREQUENCY, ankle_reference
from gaitgym.envs.core.layout import Layout
from gaitgym.envs.core.normative import normative_gait
from gaitgym.envs.core.rewards import action_rate, exp_tracking, normalized_effort, stack_terms
from gaitgym.envs.core.task import Task, column

__all__ = ["AnkleTask"]


class AnkleTask(Task):
    state_fields = ("qpos", "qvel", "ctrl", "xfrc_applied", "actuator_force", "site_xpos")
    reward_terms = ("tracking", "effort", "action_rate")

    def __init__(self, config, model, dt, action_scale):
        super().__init__(config, model, dt, action_scale)
        self.qpos_index = np.array([model.joint(j).qposadr[0] for j in JOINTS])
        self.dof_index = np.array([model.joint(j).dofadr[0] for j in JOINTS])
        if list(self.qpos_index[:2]) != [0, 1] or list(self.dof_index[:2]) != [0, 1]:
            raise ValueError("ankle MJCF: arc_rotation and plate_pitch must be the first two joints")
        self.slider_q, self.slider_v = int(self.qpos_index[3]), int(self.dof_index[3])
        self.qpos0 = model.qpos0.copy()
        self.nv = model.nv
        self.plate = model.body("foot_plate").id
        self.plate_com = model.body_ipos[self.plate].copy()
        self.anchor_sites = (model.site("rod_anchor_rod").id, model.site("rod_anchor_plate").id)
        self.dynamics = AnkleDynamics.from_model(model)
        self.geometry = self.dynamics.geometry
        self.reference = ankle_reference()
        speed = config.walking_speed
        self.stride_frequency = SOURCE_STRIDE_FREQUENCY if speed is None else float(normative_gait().stride_frequency(speed))
        self.episode_duration = config.n_cycles / self.stride_frequency
        self.foot_load = FootLoad.from_model(model, config.robot_mass, config.cop_lateral)
        self.preview = np.asarray(config.preview_times) * self.stride_frequency
        n = len(config.preview_times)
        self.observation_layout = Layout((
            ("theta", 2, "rad"), ("theta_rate", 2, "rad/s"),
            ("actuator_position", 2, "rad, m"), ("actuator_velocity", 2, "rad/s, m/s"),
            ("phase", 2, "sin, cos"), ("reference", 2, "rad"), ("reference_rate", 2, "rad/s"),
            ("reference_preview", 2 * n, "rad"), ("foot_load", 2, "N, m"), ("previous_action", 2, "1"),
        ))  # fmt: skip
        s = self.observation_layout.slices
        self._theta, self._ref, self._load = s["theta"], s["reference"], s["foot_load"]
        self._n_obs_signals = 8 + 2 * n  # phase .. foot_load
        self._force = self._n_obs_signals - 2  # signal column of the vertical force
        self._arm = slice(self._n_obs_signals, self._n_obs_signals + 3)  # the lever-arm columns follow the observed signals
        self._gain = action_scale.half_range
        self._centre = action_scale.centre
        self.tracking_scale = config.tracking_scale

    # -- time-only signals -----------------------------------------------------------------------
    def start_phase(self, rng):
        return float(rng.uniform()) if self.config.random_start_phase else 0.0

    def signals(self, phase):
        phase = np.asarray(phase, dtype=float)
        angle = 2.0 * np.pi * phase
        force, cop = self.foot_load(phase)
        preview = self.reference.evaluate(phase[..., None] + self.preview, 0).reshape(phase.shape + (-1,))
        return np.concatenate(
            [
                np.sin(angle)[..., None],
                np.cos(angle)[..., None],
                self.reference.evaluate(phase, 0),
                self.reference.evaluate(phase, 1) * self.stride_frequency,
                preview,
                np.asarray(force, dtype=float)[..., None],
                cop[..., :1],
                cop - self.plate_com,
            ],
            -1,
        )

    # -- actuation: motor commands and the foot load ---------------------------------------------
    def actuate(self, state, action, signals):
        qpos = state["qpos"]
        force = column(signals, self._force)
        ax, ay, az = column(signals, self._arm)
        rx, ry = column(qpos, 0), column(qpos, 1)
        cx, sx, cy, sy = np.cos(rx), np.sin(rx), np.cos(ry), np.sin(ry)
        x, z = cy * ax + sy * az, -sy * ax + cy * az  # lever arm in the world: Rot(x) Rot(y) arm
        wrench = state["xfrc_applied"][..., self.plate, :]
        wrench[..., 2] = force
        wrench[..., 3] = (cx * ay - sx * z) * force  # arm x (0, 0, F)
        wrench[..., 4] = -x * force
        state["ctrl"][..., self.ctrl_index] = self._centre + self._gain * action

    # -- observation, reward, metrics ------------------------------------------------------------
    def observe(self, state, signals, previous_action):
        q, v = state["qpos"], state["qvel"]
        sq, sv = self.slider_q, self.slider_v
        return np.concatenate(
            [q[..., 0:2], v[..., 0:2], q[..., 0:1], q[..., sq : sq + 1], v[..., 0:1], v[..., sv : sv + 1],
             signals[..., : self._n_obs_signals], previous_action],
            -1,
        )  # fmt: skip

    def tracking_error(self, obs):
        return obs[..., self._theta] - obs[..., self._ref]

    def shared(self, obs, state):
        return self.tracking_error(obs)

    def reward(self, obs, action, previous_action, signals, state, shared=None):
        err = self.shared(obs, state) if shared is None else shared
        return stack_terms(
            exp_tracking(err, self.tracking_scale),
            normalized_effort(action, 1.0),
            action_rate(action, previous_action),
        )

    def loop_residual(self, state):
        """Distance between the two halves of the welded universal-joint cross (m)."""
        a, b = self.anchor_sites
        d = state["site_xpos"][..., a, :] - state["site_xpos"][..., b, :]
        return np.sqrt(np.vecdot(d, d))

    def metrics(self, obs, state, shared=None):
        err = self.shared(obs, state) if shared is None else shared
        force = state["actuator_force"]
        return {
            "tracking_error_x": column(err, 0),
            "tracking_error_y": column(err, 1),
            "arc_torque": column(force, 0),
            "slider_force": column(force, 1),
            "loop_residual": self.loop_residual(state),
            "foot_load": column(obs, self._load.start),
        }

    # -- reset -------------------------------------------------------------------------------------
    def closed_state(self, theta, rate):
        """Loop-closed (qpos, qvel) for ankle angles and rates (inverse kinematics)."""
        qpos = self.qpos0.copy()
        qvel = np.zeros(self.nv)
        jq, _ = self.geometry.joint_jacobian(theta)
        qpos[self.qpos_index] = self.geometry.joint_coordinates(theta)
        qvel[self.dof_index] = jq @ rate
        return qpos, qvel

    def initial_state(self, rng, noise_scale, phase0):
        """On the reference at ``phase0``; noise in the independent coordinates keeps the loop closed."""
        theta = self.reference.evaluate(phase0, 0)
        rate = self.reference.evaluate(phase0, 1) * self.stride_frequency
        if noise_scale > 0:
            theta = theta + rng.uniform(-noise_scale, noise_scale, 2)
            rate = rate + rng.uniform(-noise_scale, noise_scale, 2)
        return self.closed_state(theta, rate)
