"""Task logic of gaitgym/Biped-v0 as batch-ready functions (see ``envs/core/task.py``).

The reference is the ZMP walking pattern of :mod:`gaitgym.envs.biped.gait` (joint angles from IK),
indexed by time since the episode start; the task's "phase" is that time in gait cycles (two
steps per cycle), not wrapped, so the signals are a time table while the observation still gets
sin/cos of the cycle.  Reward terms: forward-velocity tracking of the pattern's COM velocity,
joint-reference tracking, effort (squared normalized servo torque), action rate, alive.  The
episode terminates when the torso falls (height below ``fall_height`` or tilted past 45 deg).
"""

from __future__ import annotations

import numpy as np

from gaitgym.envs.biped.gait import WalkingParameters, WalkingPattern
from gaitgym.envs.biped.kinematics import JOINTS, BipedKinematics
from gaitgym.envs.core.layout import Layout
from gaitgym.envs.core.rewards import action_rate, exp_tracking, normalized_effort, stack_terms
from gaitgym.envs.core.task import Task, as_slice, column

__all__ = ["BipedTask"]


class BipedTask(Task):
    state_fields = ("qpos", "qvel", "ctrl", "sensordata", "actuator_force")
    reward_terms = ("velocity", "tracking", "effort", "action_rate", "alive")

    def __init__(self, config, model, dt, action_scale):
        super().__init__(config, model, dt, action_scale)
        self.kinematics = BipedKinematics.from_model(model)
        self.params = WalkingParameters(
            config.step_length, config.step_height, config.step_period, config.double_support, config.hip_height
        )
        try:
            self.pattern = WalkingPattern(self.kinematics, self.params, steps=config.n_steps)
        except ValueError as exc:  # the pattern's geometry does not fit the legs: name the config fields
            fields = ", ".join(f"{k} = {getattr(config, k)}" for k in ("step_length", "step_height", "hip_height", "double_support"))
            raise ValueError(
                f"BipedConfig: the walking pattern for {fields} does not fit the robot ({exc}); "
                "shorten step_length or lower hip_height (the defaults 0.04 m and 0.26 m walk)"
            ) from None
        self.stride_frequency = 1.0 / (2.0 * self.params.step_period)  # gait cycles (two steps) per second
        self.episode_duration = self.pattern.duration
        self.qpos_index = as_slice([model.joint(j).qposadr[0] for j in JOINTS])
        self.dof_index = as_slice([model.joint(j).dofadr[0] for j in JOINTS])
        self.qpos0 = model.keyframe("home").qpos.copy()
        self.nv = model.nv
        adr = {
            name: model.sensor(name).adr[0]
            for name in ("torso_orientation", "torso_gyro", "torso_velocity", "left_foot_touch", "right_foot_touch")
        }
        self._quat = slice(adr["torso_orientation"], adr["torso_orientation"] + 4)
        self._gyro = slice(adr["torso_gyro"], adr["torso_gyro"] + 3)
        self._vel = slice(adr["torso_velocity"], adr["torso_velocity"] + 3)
        self._touch = np.array([adr["left_foot_touch"], adr["right_foot_touch"]])
        self._sole_x = [model.sensor("left_sole_position").adr[0], model.sensor("right_sole_position").adr[0]]
        self.force_limit = float(model.actuator_forcerange[0, 1])
        self.ctrl_low, self.ctrl_high = model.actuator_ctrlrange[self.ctrl_index].T.copy()
        self.weight = self.kinematics.mass * float(-model.opt.gravity[2])
        self.sole_height = 0.035  # ankle above the sole (MJCF)
        self.fall_height = config.fall_height
        self.preview = np.asarray(config.preview_times) / self.params.step_period / 2.0  # in cycles
        n = len(config.preview_times)
        com_rate = np.gradient(self.pattern.com[:, 0], self.pattern.dt)
        self._com_rate = com_rate
        self.observation_layout = Layout((
            ("joint_angles", 11, "rad"), ("joint_rates", 11, "rad/s"), ("gravity", 3, "1 (torso frame)"),
            ("angular_velocity", 3, "rad/s"), ("linear_velocity", 3, "m/s"), ("foot_contact", 2, "1"),
            ("phase", 2, "sin, cos"), ("reference", 10, "rad"), ("reference_preview", 10 * n, "rad"), ("previous_action", 11, "1"),
        ))  # fmt: skip
        s = self.observation_layout.slices
        self._q, self._ref, self._lin, self._gravity = s["joint_angles"], s["reference"], s["linear_velocity"], s["gravity"]
        self._contact = s["foot_contact"].start
        self._n_signals = 2 + 10 + 10 * n
        self.tracking_scale, self.velocity_scale = config.tracking_scale, config.velocity_scale
        self._joint_scale = self.tracking_scale * np.sqrt(11)

    # -- time-only signals -----------------------------------------------------------------------
    def phase(self, phase0, step):
        """Gait cycles since the start (not wrapped: the pattern is a time table)."""
        return np.asarray(phase0) + np.asarray(step) * (self.dt * self.stride_frequency)

    def time(self, phase):
        return np.asarray(phase, dtype=float) / self.stride_frequency

    def signals(self, phase):
        phase = np.asarray(phase, dtype=float)
        t = self.time(phase)
        angle = 2.0 * np.pi * phase
        # leg joints only: the pattern keeps the waist at 0 (a constant is no information)
        preview = self.pattern.at(self.time(phase[..., None] + self.preview))[..., 1:].reshape(phase.shape + (-1,))
        target_speed = np.interp(t, self.pattern.t, self._com_rate)
        return np.concatenate(
            [np.sin(angle)[..., None], np.cos(angle)[..., None], self.pattern.at(t)[..., 1:], preview, target_speed[..., None]], -1
        )

    # -- actuation -------------------------------------------------------------------------------------
    def actuate(self, state, action, signals):
        if self.config.action_mode != "residual":
            return super().actuate(state, action, signals)
        reference = np.concatenate([np.zeros(signals.shape[:-1] + (1,)), signals[..., 2:12]], -1)  # waist at 0
        target = reference + self.action_scale.to_physical(action)
        state["ctrl"][..., self.ctrl_index] = np.clip(target, self.ctrl_low, self.ctrl_high)

    # -- observation, reward, metrics --------------------------------------------------------------
    def observe(self, state, signals, previous_action):
        q, v, s = state["qpos"], state["qvel"], state["sensordata"]
        w, x, y, z = column(s, self._quat)
        gravity = stack_terms(-2 * (x * z - w * y), -2 * (y * z + w * x), -(1 - 2 * (x * x + y * y)))  # world -z in the torso frame
        contact = (s[..., self._touch] > 0.5).astype(float)
        return np.concatenate([q[..., self.qpos_index], v[..., self.dof_index], gravity, s[..., self._gyro], s[..., self._vel], contact,
                               signals[..., : self._n_signals], previous_action], -1)  # fmt: skip

    def joint_error(self, obs):
        """Joint angles minus the reference (the waist's reference is 0), (..., 11)."""
        q = obs[..., self._q]
        return np.concatenate([q[..., :1], q[..., 1:] - obs[..., self._ref]], -1)  # (q - 0 is q: the same values)

    def shared(self, obs, state):
        return self.joint_error(obs)

    def reward(self, obs, action, previous_action, signals, state, shared=None):
        err = self.shared(obs, state) if shared is None else shared
        speed_err = state["qvel"][..., 0:1] - signals[..., -1:]
        return stack_terms(
            exp_tracking(speed_err, self.velocity_scale),
            exp_tracking(err, self._joint_scale),
            normalized_effort(state["actuator_force"], self.force_limit),
            action_rate(action, previous_action),
            np.ones(obs.shape[:-1]) if obs.ndim > 1 else 1.0,
        )

    def terminated(self, obs, state):
        upright = -column(obs, self._gravity.start + 2)
        return (column(state["qpos"], 2) < self.fall_height) | (upright < np.cos(np.pi / 4))

    def metrics(self, obs, state, shared=None):
        err = self.shared(obs, state) if shared is None else shared
        q, v, s = state["qpos"], state["qvel"], state["sensordata"]
        power = np.add.reduce(np.abs(state["actuator_force"] * v[..., self.dof_index]), -1)  # np.sum, without its call overhead
        return {
            "speed": column(v, 0),
            "torso_x": column(q, 0),
            "torso_height": column(q, 2),
            "tracking_error": np.sqrt(np.add.reduce(err * err, -1) / err.shape[-1]),  # (np.mean's arithmetic)
            "power": power,
            "left_contact": column(obs, self._contact),  # (the observation's contact flags)
            "right_contact": column(obs, self._contact + 1),
            "left_foot_x": column(s, self._sole_x[0]),
            "right_foot_x": column(s, self._sole_x[1]),
        }

    # -- reset ---------------------------------------------------------------------------------------
    def initial_state(self, rng, noise_scale, phase0):
        """Standing on the pattern's first posture, soles on the ground; joint noise, torso dropped to fit."""
        qpos, qvel = self.qpos0.copy(), np.zeros(self.nv)
        q = self.pattern.at(self.time(phase0))
        if noise_scale > 0:
            q = q + rng.uniform(-noise_scale, noise_scale, q.shape)
        qpos[self.qpos_index] = q
        qpos[2] = self.params.hip_height + 1e-4
        return qpos, qvel
