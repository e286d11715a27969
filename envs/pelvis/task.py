"""Task logic of gaitgym/PelvisSwingAssist-v0 as batch-ready functions (see ``envs/core/task.py``).

One episode is one swing phase of the paralyzed right leg, toe-off to heel strike, played over
``swing_duration``.  The episode clock is the swing progress ``p = t / swing_duration`` in [0, 1]
(not wrapped: the last step is heel strike).  References come from gaitgym's normative gait
model: at progress p the gait phase is ``s = s_TO + (1 - s_TO) p`` (``s_TO`` = stance fraction,
toe-off), so that

* the swing-leg joint references are the right leg's hip flexion/adduction/rotation, knee
  flexion and ankle dorsiflexion at s, their rates scaled by ``(1 - s_TO) / swing_duration``;
* the pelvis references (tilt = pelvis obliquity, swivel = pelvis rotation) and the prescribed
  stance hip translations (vertical and lateral pelvis displacement; none fore-aft on the
  treadmill) are the pelvis signals at s;
* the start state is the reference at toe-off, the target state the reference at heel strike;
  the target foot position is the heel's position in the target state.

The treadmill (:mod:`gaitgym.envs.core.treadmill`) runs at ``treadmill_speed`` and collides with
the leg: heel and toe spheres, shank, thigh.  Its surface is placed under the lower of the heel
sphere at heel strike and the toe sphere at toe-off, so that the reference touches it at both
ends.  Foot clearance is the lower of the two spheres' lowest points above the surface (a real
gap: contact keeps it >= 0 up to the contact's few mm of softness).  Scuffing is contact from 10 %
of the swing (the toe has left the belt) until the step before heel strike: the ``scuff`` reward
term is the belt's normal force then, in units of the leg's weight; the foot arriving on the
belt at heel strike is the goal, not a fault.  The start state's noise is drawn until the foot
does not start inside the belt.  The gait model's curves do not depend on speed: the treadmill
speed sets the belt, and through it the heel's landing slip, and -- when ``swing_duration`` is
None -- the normative swing duration ``(1 - s_TO) / stride_frequency(speed)``.

Passive leg moments (envs/pelvis/passive.py) inside MuJoCo.  Each control step linearizes the
polynomial springs about the step's start angles ``q0``: the applied moment ``m(q0)`` plus a joint
spring of stiffness ``-m'(q0)`` about ``q0`` (``jnt_stiffness``, ``qpos_spring``), which MuJoCo
evaluates at every physics step, so one ``mj_step(nstep=frame_skip)`` runs the control step.  The
error is ``m''(q) dq^2 / 2`` over a step's angle change dq: under 0.05 N m along a swing
(tested against the polynomials at every physics step).  The C^2 hard limits begin at the bounds,
where no linearization from inside sees them: a joint that could reach a bound's blend within the
control step (within twice its travel at the current rate plus ``LIMIT_MARGIN``) gets no spring
and its exact moments at every physics step instead (``substep``: polynomial and hard-limit
stiffness as an applied joint force, the limit's damping as joint damping -- MuJoCo integrates it
implicitly; explicitly, 5e2 N m s/rad on the foot would need a 50 us step).  ``passive_substeps``
does so for every joint everywhere (the reference the linearization is tested against).  The stance hip servos
integrate their ctrl into their target (their activation): each control step sets the target
where the prescribed translation is and its rate to where it will be at the step's end, so the
target moves continuously, not in 10 ms stairs.
"""

from __future__ import annotations

import mujoco
import numpy as np

from gaitgym.envs.core.layout import Layout
from gaitgym.envs.core.normative import normative_gait
from gaitgym.envs.core.rewards import action_rate, bound_violation, normalized_effort, stack_terms
from gaitgym.envs.core.task import Task, as_slice, column, where
from gaitgym.envs.core.treadmill import Treadmill
from gaitgym.envs.pelvis.passive import JOINTS as LEG_JOINTS
from gaitgym.envs.pelvis.passive import RANGES, elastic_linearization, elastic_moment, limit_moment, linearization_scalar, passive_scalar

__all__ = ["ANGLES", "SwingTask"]

PELVIS_JOINTS = ("pelvis_tilt", "pelvis_swivel")
ANGLES = PELVIS_JOINTS + LEG_JOINTS  # the 7 rotational coordinates q4..q10
SLIDES = ("stance_hip_x", "stance_hip_y", "stance_hip_z")
_GAIT_SIGNALS = ("pelvis_obliquity", "pelvis_rotation", "hip_flexion", "hip_adduction", "hip_rotation",
                 "knee_flexion", "ankle_dorsiflexion", "pelvis_lateral", "pelvis_vertical")  # fmt: skip
_OBSERVED_SIGNALS = 16  # progress, time remaining, references and rates; then the heel-strike and scuff-window flags
# swing progress window in which the foot must clear the belt (toe-off and heel strike touch it)
CLEARANCE_WINDOW = (0.1, 0.9)
SCUFF_START = 0.1  # swing progress from which touching the belt (before heel strike) is a scuff
TOUCH_FORCE = 1.0  # N: a belt contact of at least this normal force counts as touching
_START_TRIES = 100  # draws of the start noise before falling back to the noise-free start
# signal columns of the stance hip servos' targets at the step's start and their rates over the step
_SERVO_TARGET, _SERVO_RATE = slice(18, 21), slice(21, 24)
LIMIT_MARGIN = 0.02  # rad: a leg joint this close to a bound (plus twice its travel per step) is simulated exactly


class SwingTask(Task):
    state_fields = ("qpos", "qvel", "ctrl", "act", "qfrc_applied", "sensordata", "actuator_force")
    model_fields = ("dof_damping", "jnt_stiffness", "qpos_spring")
    has_substep = True
    reward_terms = ("leg_tracking", "terminal_error", "effort", "pelvis_bound", "scuff", "action_rate")

    def __init__(self, config, model, dt, action_scale):
        super().__init__(config, model, dt, action_scale)
        gait = normative_gait()
        self.toe_off = float(gait.stance_fraction)
        self.swing_duration = float(config.swing_duration or (1.0 - self.toe_off) / gait.stride_frequency(config.treadmill_speed))
        self.episode_duration = self.swing_duration
        self.stride_frequency = 1.0 / self.swing_duration  # progress per second
        self.belt_speed = float(config.treadmill_speed)
        self._curves = gait.reference(_GAIT_SIGNALS)
        self.angle_q = np.array([model.joint(j).qposadr[0] for j in ANGLES])
        self.angle_v = np.array([model.joint(j).dofadr[0] for j in ANGLES])
        self.slide_q = np.array([model.joint(j).qposadr[0] for j in SLIDES])
        self.slide_v = np.array([model.joint(j).dofadr[0] for j in SLIDES])
        self.leg_v = self.angle_v[2:]
        self.servo_ctrl = np.array([model.actuator(f"{j}_servo").id for j in SLIDES])
        self.servo_act = model.actuator_actadr[self.servo_ctrl]
        if np.any(model.actuator_dyntype[self.servo_ctrl] != mujoco.mjtDyn.mjDYN_INTEGRATOR):
            raise ValueError("pelvis MJCF: the stance hip servos must integrate their ctrl into their target (dyntype integrator)")
        leg_joints = [model.joint(j).id for j in LEG_JOINTS]
        self._servo_slice, self._servo_act, self._leg_q_slice, self._leg_v_slice, self._leg_joints = (
            as_slice(i) for i in (self.servo_ctrl, self.servo_act, self.angle_q[2:], self.leg_v, leg_joints)
        )
        kp = model.actuator_gainprm[self.servo_ctrl, 0]
        kv = -model.actuator_biasprm[self.servo_ctrl, 2]
        self.servo_lead = kv / kp  # target = q_ref + (kv / kp) v_ref: the servo tracks position and rate
        self._low, self._high = RANGES[:, 0], RANGES[:, 1]
        self._bounds = tuple((float(low), float(high)) for low, high in RANGES)
        self._leg_dofs = tuple(int(i) for i in self.angle_v[2:])
        adr = lambda s: model.sensor(s).adr[0]
        self._heel, self._toe, self._heel_vel, self._toe_vel = (
            slice(adr(s), adr(s) + 3) for s in ("heel_position", "toe_position", "heel_velocity", "toe_velocity")
        )
        self.treadmill = Treadmill.from_model(model)
        # the sole's contact spheres: their centres are the heel and toe sites
        self.sole_radius = np.array([float(model.geom(g).size[0]) for g in ("heel", "toe")])
        self.leg_weight = float(sum(model.body_mass[model.body(b).id] for b in ("thigh", "shank", "foot")) * -model.opt.gravity[2])
        self.effort_weights = np.asarray(config.effort_weights, dtype=float)
        self._effort_root = np.sqrt(self.effort_weights)
        self.base_damping = model.dof_damping[self.leg_v].copy()
        self.qpos0 = model.qpos0.copy()
        self.nv = model.nv
        self.bounds = np.radians([config.tilt_bound, config.swivel_bound])
        self._low_bounds = -self.bounds
        self.target = self.reference(1.0)  # (7,) angles at heel strike
        self.target_rate = self.reference(1.0, 1)
        self._model, self._data = model, mujoco.MjData(model)  # scratch data for reference kinematics
        self.heel_target = self.site_reference(1.0, "heel")
        # the running surface, where the reference's heel sphere lands and its toe sphere leaves
        heel_low, toe_low = self.heel_target[2] - self.sole_radius[0], self.site_reference(0.0, "toe")[2] - self.sole_radius[1]
        self.belt_height = min(heel_low, toe_low)
        # sensordata columns: the sole spheres' heights and horizontal velocities (heel, toe)
        self._sole_z = np.array([self._heel.start + 2, self._toe.start + 2])
        self._sole_vx, self._sole_vy = (
            np.array([self._heel_vel.start, self._toe_vel.start]),
            np.array([self._heel_vel.start + 1, self._toe_vel.start + 1]),
        )
        self._angle_q, self._angle_v, self._slide_q = (as_slice(i) for i in (self.angle_q, self.angle_v, self.slide_q))
        self.observation_layout = Layout((
            ("q", 7, "rad"), ("q_rate", 7, "rad/s"), ("stance_hip", 3, "m"), ("progress", 1, "1"),
            ("time_remaining", 1, "s"), ("reference", 7, "rad"), ("reference_rate", 7, "rad/s"),
            ("target", 7, "rad"), ("heel_error", 3, "m"), ("foot_clearance", 1, "m"), ("previous_action", 2, "1"),
        ))  # fmt: skip
        self._s = self.observation_layout.slices
        self.scales = (config.tracking_scale, config.terminal_angle_scale, config.terminal_position_scale)

    # -- references ------------------------------------------------------------------------------
    def phase(self, phase0, step):
        """Swing progress in [0, 1] after ``step`` control steps (not wrapped: 1 = heel strike)."""
        return np.minimum(np.asarray(phase0) + np.asarray(step) * (self.dt * self.stride_frequency), 1.0)

    def _gait_phase(self, progress):
        return self.toe_off + (1.0 - self.toe_off) * np.asarray(progress, dtype=float)

    def reference(self, progress, order: int = 0):
        """The 7 angle references (tilt, swivel, leg) in rad, or their time derivatives (order 1, 2)."""
        rate = ((1.0 - self.toe_off) / self.swing_duration) ** order
        return self._curves.evaluate(self._gait_phase(progress), order)[..., :7] * rate

    def stance_hip(self, progress, order: int = 0):
        """Prescribed stance hip translation (x, y, z) in m (order 1: m/s) from its mean position."""
        rate = ((1.0 - self.toe_off) / self.swing_duration) ** order
        v = self._curves.evaluate(self._gait_phase(progress), order)[..., 7:] * rate
        return np.stack([np.zeros_like(v[..., 0]), -v[..., 0], v[..., 1]], -1)  # lateral + = right = -y

    def site_reference(self, progress: float, site: str) -> np.ndarray:
        """World position (m) of ``site`` in the reference pose at swing ``progress``."""
        data = self._data
        data.qpos[:] = self.qpos0
        data.qpos[self.angle_q] = self.reference(progress)
        data.qpos[self.slide_q] = self.stance_hip(progress)
        mujoco.mj_kinematics(self._model, data)
        return data.site(site).xpos.copy()

    def signals(self, progress):
        """progress, time remaining, the 7 references and rates (the observed ones), heel-strike and
        scuff-window flags."""
        p = np.asarray(progress, dtype=float)
        final = p >= 1.0 - 0.5 * self.dt / self.swing_duration
        target, end = self.servo_target(p), self.servo_target(np.minimum(p + self.dt * self.stride_frequency, 1.0))
        return np.concatenate([
            p[..., None], ((1.0 - p) * self.swing_duration)[..., None], self.reference(p), self.reference(p, 1),
            final[..., None], ((p >= SCUFF_START) & ~final)[..., None], target, (end - target) / self.dt,
        ], -1)  # fmt: skip

    def servo_target(self, progress):
        """The stance hip servos' targets (m): the prescribed translation, led by its rate (``servo_lead``)."""
        return self.stance_hip(progress) + self.servo_lead * self.stance_hip(progress, 1)

    # -- actuation and passive moments -----------------------------------------------------------
    def actuate(self, state, action, signals):
        ctrl = state["ctrl"]
        ctrl[..., self.ctrl_index] = self.action_scale.to_physical(action)
        self.treadmill.run(ctrl, self.belt_speed)
        # the stance hip servos' targets (their activations) start the step on the prescribed
        # translation and move at its rate (their ctrl) to where it is at the step's end
        state["act"][..., self._servo_act] = signals[..., _SERVO_TARGET]
        ctrl[..., self._servo_slice] = signals[..., _SERVO_RATE]
        # the passive leg: the elastic moments linearized about the step's start, a joint spring
        # MuJoCo applies at every physics step -- except for the joints near a bound: no spring,
        # their exact moments at every physics step (``substep``; a zero stiffness marks them)
        q = state["qpos"][..., self._leg_q_slice]
        moment, stiffness = linearization_scalar(q.tolist()) if q.ndim == 1 else elastic_linearization(q)
        exact = self.near_bounds(state)
        state["qfrc_applied"][..., self._leg_v_slice] = moment
        state["jnt_stiffness"][..., self._leg_joints] = (
            [0.0 if e else k for e, k in zip(exact, stiffness)] if q.ndim == 1 else np.where(exact, 0.0, stiffness)
        )
        state["qpos_spring"][..., self._leg_q_slice] = q
        state["dof_damping"][..., self._leg_v_slice] = self.base_damping

    def near_bounds(self, state):
        """The leg joints simulated exactly this control step, (..., 5) bool: all with
        ``passive_substeps``, else those that could reach a hard limit's blend within the step
        (within twice their travel at the current rate plus ``LIMIT_MARGIN`` of a bound)."""
        q, v = state["qpos"][..., self._leg_q_slice], state["qvel"][..., self._leg_v_slice]
        if q.ndim == 1:  # one simulation: the same arithmetic on floats
            every = self.config.passive_substeps
            return [every or x - low < (reach := abs(w) * (2.0 * self.dt) + LIMIT_MARGIN) or high - x < reach
                    for x, w, (low, high) in zip(q.tolist(), v.tolist(), self._bounds)]  # fmt: skip
        reach = np.abs(v) * (2.0 * self.dt) + LIMIT_MARGIN
        return (q - self._low < reach) | (self._high - q < reach) | self.config.passive_substeps

    def needs_substeps(self, state):
        """Whether :meth:`actuate` left a leg joint to be simulated exactly this control step (a
        joint without a linearized spring: zero stiffness; :meth:`near_bounds`)."""
        stiffness = state["jnt_stiffness"][..., self._leg_joints]
        return 0.0 in stiffness.tolist() if stiffness.ndim == 1 else np.logical_or.reduce(stiffness == 0.0, -1)

    def substep(self, state, time, rows=None):
        """The exact passive moments (polynomials and hard limits) at this physics step of the
        joints without a linearized spring this control step (zero stiffness), in the simulations
        ``rows`` (a mask over a batch; default all)."""
        if rows is None and state["qpos"].ndim == 1:  # one simulation: scalar arithmetic, bit-identical to the array path (tested)
            joints = [j for j, k in enumerate(state["jnt_stiffness"][self._leg_joints].tolist()) if k == 0.0]
            q = state["qpos"][self._leg_q_slice].tolist()
            moment, damping = passive_scalar([q[j] for j in joints], joints)
            for j, m, d in zip(joints, moment, damping):
                state["qfrc_applied"][self._leg_dofs[j]] = m
                state["dof_damping"][self._leg_dofs[j]] = self.base_damping[j] + d
            return
        exact = state["jnt_stiffness"][..., self._leg_joints] == 0.0
        q = state["qpos"][..., self._leg_q_slice]
        stiff, damping = limit_moment(q)
        moment, damping = elastic_moment(q) + stiff, self.base_damping + damping
        write = exact if rows is None else exact & np.asarray(rows)[..., None]
        state["qfrc_applied"][..., self._leg_v_slice] = np.where(write, moment, state["qfrc_applied"][..., self._leg_v_slice])
        state["dof_damping"][..., self._leg_v_slice] = np.where(write, damping, state["dof_damping"][..., self._leg_v_slice])

    # -- observation, reward, metrics ------------------------------------------------------------
    def sole_clearance(self, sensordata):
        """Heights (m) of the heel and toe spheres' lowest points above the belt surface, (..., 2)."""
        s = sensordata
        return s[..., self._sole_z] - self.sole_radius - self.belt_height

    def clearance(self, state):
        """The foot's clearance above the belt (m): the lower of heel and toe."""
        return np.minimum.reduce(self.sole_clearance(state["sensordata"]), -1)

    def foot_slip(self, state):
        """Horizontal speed of the sole against the belt (m/s) where it touches (heel, toe: the faster), else 0."""
        s = state["sensordata"]
        force = self.treadmill.normal_force(s)
        if np.ndim(force) == 0 and force < TOUCH_FORCE:  # one simulation off the belt (the common case): 0, as below
            return 0.0
        belt = self.treadmill.velocity(state["qvel"])
        relative = np.hypot(s[..., self._sole_vx] - np.asarray(belt)[..., None], s[..., self._sole_vy])  # heel, toe
        touching = (self.sole_clearance(s) <= 1e-3) & (np.asarray(force) >= TOUCH_FORCE)[..., None]
        return np.maximum.reduce(np.where(touching, relative, 0.0), -1)

    def observe(self, state, signals, previous_action):
        q, v, s = state["qpos"], state["qvel"], state["sensordata"]
        target = self.target if q.ndim == 1 else np.broadcast_to(self.target, q.shape[:-1] + (7,))
        return np.concatenate([
            q[..., self._angle_q], v[..., self._angle_v], q[..., self._slide_q], signals[..., :_OBSERVED_SIGNALS],
            target, s[..., self._heel] - self.heel_target, np.minimum.reduce(self.sole_clearance(s), -1)[..., None],
            previous_action,
        ], -1)  # fmt: skip

    def terminal_error(self, obs):
        """Heel-strike error of ``obs``: mean squared angle error over ``terminal_angle_scale`` plus
        squared heel position error over ``terminal_position_scale`` (dimensionless)."""
        s = self._s
        _, angle_scale, position_scale = self.scales
        angles = np.add.reduce(np.square((obs[..., s["q"]] - self.target) / angle_scale), -1) / 7  # (np.mean's arithmetic)
        return angles + np.add.reduce(np.square(obs[..., s["heel_error"]] / position_scale), -1)  # (np.sum's arithmetic)

    def _terminal(self, final, obs):
        """The terminal term: the heel-strike error at the last step (``final`` = 1), else 0."""
        if isinstance(final, np.float64) and final == 0.0:  # one env before heel strike: 0 * (a finite error), without computing it
            return 0.0
        return final * self.terminal_error(obs)

    def scuff_force(self, state, signals):
        """The belt's normal force (N) while contact is a scuff (from 10 % of the swing to the step before heel strike), else 0."""
        return column(signals, _OBSERVED_SIGNALS + 1) * self.treadmill.normal_force(state["sensordata"])

    def shared(self, obs, state):
        """The 7 angles and the belt's normal force."""
        return obs[..., self._s["q"]], self.treadmill.normal_force(state["sensordata"])

    def reward(self, obs, action, previous_action, signals, state, shared=None):
        s = self._s
        q, belt_force = self.shared(obs, state) if shared is None else shared
        leg_error = q[..., 2:] - obs[..., s["reference"]][..., 2:]
        return stack_terms(
            np.exp(-np.add.reduce(np.square(leg_error / self.scales[0]), -1) / 5),  # exp(-mean(...))
            self._terminal(column(signals, _OBSERVED_SIGNALS), obs),
            normalized_effort(action * self._effort_root, 1.0),
            bound_violation(q[..., 0:2], self._low_bounds, self.bounds),
            column(signals, _OBSERVED_SIGNALS + 1) * belt_force / self.leg_weight,
            action_rate(action, previous_action),
        )

    def metrics(self, obs, state, shared=None):
        s = self._s
        q, belt_force = self.shared(obs, state) if shared is None else shared
        tau = self.action_scale.to_physical(obs[..., s["previous_action"]])
        servo = state["actuator_force"][..., self.servo_ctrl]
        heel_vx = column(state["sensordata"], self._heel_vel.start)
        progress, remaining = column(obs, s["progress"].start), column(obs, s["time_remaining"].start)
        in_window = (progress >= SCUFF_START) & (remaining > 0.5 * self.dt)
        heel_error = obs[..., s["heel_error"]]
        joint_error = q - self.target
        return {
            "swing_progress": progress,
            "tilt_moment": column(tau, 0),
            "swivel_moment": column(tau, 1),
            "effort": np.add.reduce(self.effort_weights * tau * tau, -1) * self.dt,  # N^2 m^2 s this step
            "pelvis_tilt": column(q, 0),
            "pelvis_swivel": column(q, 1),
            "position_error": np.sqrt(np.add.reduce(heel_error * heel_error, -1)),  # (np.linalg.norm's arithmetic)
            "joint_error": np.sqrt(np.add.reduce(np.square(joint_error), -1) / 7),
            "foot_clearance": column(obs, s["foot_clearance"].start),
            "heel_slip": heel_vx - self.treadmill.velocity(state["qvel"]),
            "stance_hip_force": np.sqrt(np.add.reduce(servo * servo, -1)),
            "belt_force": belt_force,
            "scuff_force": where(in_window, belt_force, 0.0),
            "scuff_time": (in_window & (belt_force >= TOUCH_FORCE)) * self.dt,  # s of scuffing this step
            "foot_slip": self.foot_slip(state),
        }

    # -- reset -------------------------------------------------------------------------------------
    def initial_state(self, rng, noise_scale, phase0):
        """The reference at toe-off (angles, rates, stance hip), belt running, plus uniform noise on
        the 7 angles and rates -- drawn again while the foot would start inside the belt (the
        reference toe just touches it), up to 100 times, then the noise-free start."""
        qpos, qvel = self.qpos0.copy(), np.zeros(self.nv)
        qpos[self.angle_q] = self.reference(0.0)
        qvel[self.angle_v] = self.reference(0.0, 1)
        qpos[self.slide_q] = self.stance_hip(0.0)
        qvel[self.slide_v] = self.stance_hip(0.0, 1)
        self.treadmill.start(qvel, self.belt_speed)
        if noise_scale > 0:
            for _ in range(_START_TRIES):
                dq, dv = rng.uniform(-noise_scale, noise_scale, 7), rng.uniform(-noise_scale, noise_scale, 7)
                if self._start_clearance(qpos, dq) >= 0.0:
                    qpos[self.angle_q] += dq
                    qvel[self.angle_v] += dv
                    break
        return qpos, qvel

    def _start_clearance(self, qpos, angle_noise) -> float:
        """Clearance (m) of the foot in the start pose ``qpos`` with ``angle_noise`` added."""
        data = self._data
        data.qpos[:] = qpos
        data.qpos[self.angle_q] += angle_noise
        mujoco.mj_kinematics(self._model, data)
        centres = np.array([data.site("heel").xpos[2], data.site("toe").xpos[2]])
        return float(np.min(centres - self.sole_radius - self.belt_height))
