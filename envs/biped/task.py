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
from gaitgym.envs.core.kernels import kernel, named, put, rows
from gaitgym.envs.core.layout import Layout
from gaitgym.envs.core.task import Task, as_slice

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
        if not all(isinstance(i, slice) for i in (self.qpos_index, self.dof_index, self.ctrl_index, self._gyro, self._vel)):
            raise ValueError("biped MJCF: the joints, their actuators and the torso sensors must be in order")
        self._k = np.array([self.ctrl_index.start, self.qpos_index.start, self.dof_index.start, self._quat.start, self._gyro.start,
                            self._vel.start, *self._touch, *self._sole_x, self._n_signals, self._ref.start,
                            int(config.action_mode == "residual")], dtype=np.int64)  # fmt: skip
        scalars = [self.velocity_scale, self._joint_scale, self.force_limit, self.fall_height, np.cos(np.pi / 4)]
        self._p = np.concatenate([action_scale.centre, action_scale.half_range, self.ctrl_low, self.ctrl_high, scalars])[None]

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

    # -- the per-step logic: compiled kernels over rows (module end; envs/core/kernels.py) ----------
    def actuate(self, state, action, signals):
        """Servo targets: the normalized action mapped to the joint range, or (``residual``) added to
        the pattern's joint angles (waist at 0) and clipped to the range."""
        _actuate(rows(state["ctrl"]), rows(signals), rows(action), self._k, self._p)

    def observe(self, state, signals, previous_action):
        q = state["qpos"]
        obs = np.empty(q.shape[:-1] + (self.observation_layout.size,))
        _observe(rows(q), rows(state["qvel"]), rows(state["sensordata"]), rows(signals), rows(previous_action), self._k, rows(obs))
        return obs

    def reward(self, obs, action, previous_action, signals, state):
        terms = np.empty(obs.shape[:-1] + (len(self.reward_terms),))
        _reward(rows(obs), rows(action), rows(previous_action), rows(signals), rows(state["qvel"]), rows(state["actuator_force"]),
                self._k, self._p, rows(terms))  # fmt: skip
        return terms

    def terminated(self, obs, state):
        fallen = np.empty(obs.shape[:-1], dtype=bool)
        _terminated(rows(obs), rows(state["qpos"]), self._k, self._p, fallen.reshape(-1))
        return fallen if obs.ndim > 1 else bool(fallen)

    def metrics(self, obs, state):
        values = np.empty(obs.shape[:-1] + (len(METRICS),))
        _metrics(rows(obs), rows(state["qpos"]), rows(state["qvel"]), rows(state["sensordata"]), rows(state["actuator_force"]),
                 self._k, rows(values))  # fmt: skip
        return named(METRICS, values)

    def outcome(self, state, signals, action, previous_action):
        q = state["qpos"]
        lead = q.shape[:-1]
        (obs, terms, values), fallen = self.step_outputs(lead, len(METRICS)), np.empty(lead, dtype=bool)
        _step(rows(q), rows(state["qvel"]), rows(state["sensordata"]), rows(state["actuator_force"]), rows(signals), rows(action),
              rows(previous_action), self._k, self._p, rows(obs), rows(terms), rows(values), fallen.reshape(-1))  # fmt: skip
        return obs, terms, named(METRICS, values), bool(fallen) if q.ndim == 1 else fallen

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


# -- compiled per-step kernels (envs/core/kernels.py): one env's row, looped over a batch's --------
METRICS = ("speed", "torso_x", "torso_height", "tracking_error", "power", "left_contact", "right_contact", "left_foot_x", "right_foot_x")
NJ = len(JOINTS)  # 11 servos: waist, then the legs
# BipedTask._k: first actuator, qpos and dof of the joints; sensordata addresses; signals; reference; residual mode
_CTRL, _QPOS, _DOF, _QUAT, _GYRO, _VEL, _LEFT_TOUCH, _RIGHT_TOUCH, _LEFT_SOLE, _RIGHT_SOLE, _N_SIGNALS, _REF, _RESIDUAL = range(13)
# BipedTask._p, one row: action centre, half range, ctrl low, ctrl high (NJ each); scales, force limit, fall height, cos 45 deg
_CENTRE, _HALF, _LOW, _HIGH = 0, NJ, 2 * NJ, 3 * NJ
_VELOCITY_SCALE, _JOINT_SCALE, _FORCE_LIMIT, _FALL_HEIGHT, _COS_TILT = range(4 * NJ, 4 * NJ + 5)


@kernel(inner=True)
def _actuate_row(ctrl, signals, action, k, p):
    for j in range(NJ):
        target = p[_CENTRE + j] + p[_HALF + j] * action[j]
        if k[_RESIDUAL]:  # on the pattern's joint angles (the waist's is 0), within the joint range
            target = (0.0 if j == 0 else signals[1 + j]) + target
            target = min(max(target, p[_LOW + j]), p[_HIGH + j])
        ctrl[k[_CTRL] + j] = target


@kernel(inner=True)
def _observe_row(q, v, s, signals, previous_action, k, obs):
    """Joint angles, rates, gravity (world -z) in the torso frame, gyro, velocity, contacts, signals, previous action."""
    put(obs, 0, q, k[_QPOS], NJ)
    put(obs, NJ, v, k[_DOF], NJ)
    w, x, y, z = s[k[_QUAT]], s[k[_QUAT] + 1], s[k[_QUAT] + 2], s[k[_QUAT] + 3]
    g = 2 * NJ
    obs[g], obs[g + 1], obs[g + 2] = -2 * (x * z - w * y), -2 * (y * z + w * x), -(1 - 2 * (x * x + y * y))
    put(obs, g + 3, s, k[_GYRO], 3)
    put(obs, g + 6, s, k[_VEL], 3)
    obs[g + 9] = 1.0 if s[k[_LEFT_TOUCH]] > 0.5 else 0.0
    obs[g + 10] = 1.0 if s[k[_RIGHT_TOUCH]] > 0.5 else 0.0
    n = k[_N_SIGNALS]
    put(obs, g + 11, signals, 0, n)
    put(obs, g + 11 + n, previous_action, 0, previous_action.size)


@kernel(inner=True)
def _joint_error(obs, k, j):
    """Joint ``j``'s angle minus the pattern's (the waist's reference is 0)."""
    return obs[0] if j == 0 else obs[j] - obs[k[_REF] + j - 1]


@kernel(inner=True)
def _reward_row(obs, action, previous_action, signals, v, force, k, p, terms):
    """Forward-speed and joint tracking kernels, effort (normalized servo torque^2), action rate, alive."""
    speed = (v[0] - signals[signals.size - 1]) / p[_VELOCITY_SCALE]
    tracking = effort = rate = 0.0
    for j in range(NJ):
        e = _joint_error(obs, k, j) / p[_JOINT_SCALE]
        f = force[j] / p[_FORCE_LIMIT]
        d = action[j] - previous_action[j]
        tracking += e * e
        effort += f * f
        rate += d * d
    terms[0], terms[1], terms[2], terms[3], terms[4] = np.exp(-(speed * speed)), np.exp(-tracking), effort / NJ, rate / NJ, 1.0


@kernel(inner=True)
def _fallen(obs, q, k, p):
    """The torso below the fall height or tilted past 45 deg."""
    return q[2] < p[_FALL_HEIGHT] or -obs[2 * NJ + 2] < p[_COS_TILT]


@kernel(inner=True)
def _metrics_row(obs, q, v, s, force, k, m):
    squares = power = 0.0
    for j in range(NJ):
        e = _joint_error(obs, k, j)
        squares += e * e
        power += abs(force[j] * v[k[_DOF] + j])
    m[0], m[1], m[2], m[3], m[4] = v[0], q[0], q[2], np.sqrt(squares / NJ), power
    m[5], m[6] = obs[2 * NJ + 9], obs[2 * NJ + 10]  # the observation's contact flags
    m[7], m[8] = s[k[_LEFT_SOLE]], s[k[_RIGHT_SOLE]]


@kernel
def _actuate(ctrl, signals, action, k, p):
    for r in range(ctrl.shape[0]):
        pr = p[r % p.shape[0]]
        _actuate_row(ctrl[r], signals[r], action[r], k, pr)


@kernel
def _observe(q, v, s, signals, previous_action, k, obs):
    for r in range(obs.shape[0]):
        _observe_row(q[r], v[r], s[r], signals[r], previous_action[r], k, obs[r])


@kernel
def _reward(obs, action, previous_action, signals, v, force, k, p, terms):
    for r in range(obs.shape[0]):
        pr = p[r % p.shape[0]]
        _reward_row(obs[r], action[r], previous_action[r], signals[r], v[r], force[r], k, pr, terms[r])


@kernel
def _terminated(obs, q, k, p, fallen):
    for r in range(obs.shape[0]):
        pr = p[r % p.shape[0]]
        fallen[r] = _fallen(obs[r], q[r], k, pr)


@kernel
def _metrics(obs, q, v, s, force, k, m):
    for r in range(obs.shape[0]):
        _metrics_row(obs[r], q[r], v[r], s[r], force[r], k, m[r])


@kernel
def _step(q, v, s, force, signals, action, previous_action, k, p, obs, terms, m, fallen):
    for r in range(obs.shape[0]):
        pr = p[r % p.shape[0]]
        _observe_row(q[r], v[r], s[r], signals[r], action[r], k, obs[r])
        _reward_row(obs[r], action[r], previous_action[r], signals[r], v[r], force[r], k, pr, terms[r])
        _metrics_row(obs[r], q[r], v[r], s[r], force[r], k, m[r])
        fallen[r] = _fallen(obs[r], q[r], k, pr)
