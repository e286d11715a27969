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
term is the step's mean belt normal force then (over its physics steps), in units of the leg's
weight; the foot arriving on the
belt at heel strike is the goal, not a fault.  The start state's noise is drawn until the foot
does not start inside the belt.  The gait model's curves do not depend on speed: the treadmill
speed sets the belt, and through it the heel's landing slip, and -- when ``swing_duration`` is
None -- the normative swing duration ``(1 - s_TO) / stride_frequency(speed)``.

Passive leg moments (envs/pelvis/passive.py) inside MuJoCo.  Each control step linearizes the
polynomial springs about the step's start angles ``q0``: the applied moment ``m(q0)`` plus a joint
spring of stiffness ``-m'(q0)`` about ``q0`` (``jnt_stiffness``, ``qpos_spring``), which MuJoCo
evaluates at every physics step.  The error is ``m''(q) dq^2 / 2`` over a step's angle change dq:
0.24 N m on the knee at the 10 rad/s of the fastest swings, so a joint whose predicted error
``|m''(q)| (q' dt)^2 / 2`` exceeds ``LINEARIZATION_TOLERANCE`` (0.03 N m) is simulated exactly
instead: under 0.05 N m on the swings of every baseline and the shipped policy (measured 0.028 N
m; tested against the polynomials at every physics step).  The C^2 hard limits begin at the bounds,
where no linearization from inside sees them: a joint that could reach a bound's blend within the
control step (within twice its travel at the current rate plus ``LIMIT_MARGIN``) gets no spring
and its exact moments at every physics step instead (``substep``: polynomial and hard-limit
stiffness as an applied joint force, the limit's damping as joint damping -- MuJoCo integrates it
implicitly; explicitly, 5e2 N m s/rad on the foot would need a 50 us step).  ``passive_substeps``
does so for every joint everywhere (the reference the linearization is tested against).  The stance hip servos
integrate their ctrl into their target (their activation): each control step sets the target
where the prescribed translation is and its rate to where it will be at the step's end, so the
target moves continuously, not in 10 ms stairs.

Contacts between control samples.  A toe can brush the belt for 3 ms between two 10 ms samples
(the default PD swing does, at 1.1 kN), so the sensors are recorded at every physics step
(``recorded_fields``) and the contact metrics, the ``scuff`` reward term and the optimal
baseline's ground constraint read all of them (:func:`_events`): the step's peak and impulse of
the scuff force, its duration, the lowest clearance (overall and inside ``CLEARANCE_WINDOW``),
the peak belt force and the fastest sole slip (tested against a 1 ms replay that reads MuJoCo's
contacts itself).  The observation stays the control sample: what a controller sees.
"""

from __future__ import annotations

import mujoco
import numpy as np

from gaitgym.envs.core.kernels import kernel, named, not_terminated, put
from gaitgym.envs.core.kernels import rows as as_rows
from gaitgym.envs.core.layout import Layout
from gaitgym.envs.core.normative import normative_gait
from gaitgym.envs.core.task import Task, as_slice
from gaitgym.envs.core.treadmill import Treadmill
from gaitgym.envs.pelvis.passive import JOINTS as LEG_JOINTS
from gaitgym.envs.pelvis.passive import RANGES, STANCE_HIP, joint_curvature, joint_linearization, joint_passive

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
# N m: a leg joint whose linearized spring could miss its polynomial by more than this within the step is simulated exactly
LINEARIZATION_TOLERANCE = 0.03
RATE_MARGIN = 1.0  # the travel the tolerance is checked over: this many times the joint's rate times the control period


class SwingTask(Task):
    state_fields = ("qpos", "qvel", "ctrl", "act", "qfrc_applied", "sensordata", "actuator_force")
    model_fields = ("dof_damping", "jnt_stiffness", "qpos_spring")
    has_substep = True
    recorded_fields = ("sensordata",)  # contacts between control samples: events are read at every physics step
    reward_terms = ("leg_tracking", "terminal_error", "effort", "pelvis_bound", "scuff", "action_rate")

    def __init__(self, config, model, dt, action_scale):
        super().__init__(config, model, dt, action_scale)
        self._substep_rows = None  # (state, its row views) of the single env that calls substep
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
        self._servo_slice, self._servo_act, self._leg_q_slice, self._leg_v_slice, self._leg_joints, self._passive_joints = (
            as_slice(i) for i in (self.servo_ctrl, self.servo_act, self.angle_q[2:], self.leg_v, leg_joints,
                                  [model.joint(j).id for j in ANGLES])
        )  # fmt: skip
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
        self.base_damping = model.dof_damping[self.angle_v].copy()  # of the 7 passive joints (stance hip, leg)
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
        # sensordata columns: the sole spheres' horizontal velocities (heel, toe)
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
        ordered = (self._angle_q, self._angle_v, self._slide_q, self._leg_q_slice, self._leg_v_slice, self._passive_joints)
        if not all(isinstance(i, slice) for i in ordered):
            raise ValueError("pelvis MJCF: the pelvis and leg joints and the stance hip slides must each be in order")
        s = self._s
        self._k = np.array([
            *np.arange(model.nu)[self.ctrl_index], self.treadmill.drive, *self.servo_ctrl, *self.servo_act,
            self._passive_joints.start, self._angle_q.start, self._angle_v.start, self._slide_q.start, self._heel.start, self._toe.start,
            self._heel_vel.start, self._toe_vel.start, self.treadmill.force, self.treadmill.belt_v, int(config.passive_substeps),
            adr("belt_velocity"),
        ], dtype=np.int64)  # fmt: skip
        assert s["reference"].start == _REF_OBS and s["previous_action"].start == _PREVIOUS_OBS  # the kernels' layout
        self._p = np.concatenate([
            action_scale.centre, action_scale.half_range, self.base_damping, self.target, self.heel_target, self.sole_radius,
            self.effort_weights, self._effort_root, self.bounds,
            [self.belt_speed, self.dt, self.belt_height, *self.scales, self.leg_weight, self.swing_duration],
        ])[None]  # fmt: skip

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

    # -- the per-step logic: compiled kernels over rows (module end; envs/core/kernels.py) ----------
    def actuate(self, state, action, signals):
        """Pelvis moments, the belt, the stance hip servos, the passive leg's springs.

        The stance hip servos' targets (their activations) start the step on the prescribed
        translation and move at its rate (their ctrl) to where it is at the step's end.  The
        passive leg: the elastic moments linearized about the step's start, a joint spring MuJoCo
        applies at every physics step -- except for the joints near a bound or moving fast (:meth:`exact_joints`):
        no spring, their exact moments at every physics step (:meth:`substep`; a zero stiffness
        marks them).
        """
        _actuate(as_rows(state["ctrl"]), as_rows(state["act"]), as_rows(state["qpos"]), as_rows(state["qvel"]),
                 as_rows(state["qfrc_applied"]), as_rows(state["jnt_stiffness"]), as_rows(state["qpos_spring"]),
                 as_rows(state["dof_damping"]), as_rows(signals), as_rows(action), self._k, self._p)  # fmt: skip

    def exact_joints(self, state):
        """The passive joints (:data:`ANGLES`: stance hip tilt and swivel, the leg's five) simulated
        exactly this control step, (..., 7) bool (a list for one env):
        all with ``passive_substeps``, else those that could reach a hard limit's blend within the
        step (within twice their travel at the current rate plus ``LIMIT_MARGIN`` of a bound) and
        those fast enough for the linearization to miss by more than ``LINEARIZATION_TOLERANCE``."""
        q = state["qpos"]
        exact = np.empty(q.shape[:-1] + (NP,), dtype=bool)
        _exact_joints(as_rows(q), as_rows(state["qvel"]), self._k, self._p, as_rows(exact))
        return exact.tolist() if q.ndim == 1 else exact

    def needs_substeps(self, state):
        """Whether :meth:`actuate` left a passive joint to be simulated exactly this control step (a
        joint without a linearized spring: zero stiffness; :meth:`exact_joints`)."""
        stiffness = state["jnt_stiffness"][..., self._passive_joints]
        return 0.0 in stiffness.tolist() if stiffness.ndim == 1 else np.logical_or.reduce(stiffness == 0.0, -1)

    def substep(self, state, time, rows=None):
        """The exact passive moments (polynomials and hard limits) at this physics step of the
        joints without a linearized spring this control step (zero stiffness), in the simulations
        ``rows`` (a mask over a batch; default all)."""
        if rows is None and self._substep_rows is not None and self._substep_rows[0] is state:  # one env's, every physics step
            _substep(*self._substep_rows[1], self._k, self._p)
            return
        q = state["qpos"]
        mask = np.ones(q.shape[:-1], dtype=bool) if rows is None else np.asarray(rows, dtype=bool)
        views = (as_rows(q), as_rows(state["jnt_stiffness"]), as_rows(state["qfrc_applied"]), as_rows(state["dof_damping"]))
        args = (*views, mask.reshape(-1))
        if rows is None and q.ndim == 1:  # the single env's views stay the same: kept (with the state they view) for its next calls
            self._substep_rows = (state, args)
        _substep(*args, self._k, self._p)

    def sole_clearance(self, sensordata) -> np.ndarray:
        """Heights (m) of the heel and toe spheres' lowest points above the belt surface, (2,), from
        one env's ``sensordata`` (the kernel the observation's foot clearance uses)."""
        s = np.asarray(sensordata, dtype=float)
        return np.array([_clearance(s, self._k, self._p[0], 0), _clearance(s, self._k, self._p[0], 1)])

    def observe(self, state, signals, previous_action):
        q = state["qpos"]
        obs = np.empty(q.shape[:-1] + (self.observation_layout.size,))
        _observe(as_rows(q), as_rows(state["qvel"]), as_rows(state["sensordata"]), as_rows(signals), as_rows(previous_action),
                 self._k, self._p, as_rows(obs))  # fmt: skip
        return obs

    def terminal_error(self, obs):
        """Heel-strike error of ``obs``: mean squared angle error over ``terminal_angle_scale`` plus
        squared heel position error over ``terminal_position_scale`` (dimensionless)."""
        error = np.empty(obs.shape[:-1])
        _terminal_errors(as_rows(obs), self._p, error.reshape(-1))
        return error if obs.ndim > 1 else float(error)

    def reward(self, obs, action, previous_action, signals, state):
        terms = np.empty(obs.shape[:-1] + (len(self.reward_terms),))
        _reward(as_rows(obs), as_rows(action), as_rows(previous_action), as_rows(signals), as_rows(state["physics_sensordata"], 2),
                self._k, self._p, as_rows(terms))  # fmt: skip
        return terms

    def metrics(self, obs, state):
        values = np.empty(obs.shape[:-1] + (len(METRICS),))
        _metrics(as_rows(obs), as_rows(state["sensordata"]), as_rows(state["physics_sensordata"], 2), as_rows(state["actuator_force"]),
                 self._k, self._p, as_rows(values))  # fmt: skip
        return named(METRICS, values)

    def outcome(self, state, signals, action, previous_action):
        q = state["qpos"]
        lead = q.shape[:-1]
        obs, terms, values = self.step_outputs(lead, len(METRICS))
        _step(as_rows(q), as_rows(state["qvel"]), as_rows(state["sensordata"]), as_rows(state["physics_sensordata"], 2),
              as_rows(state["actuator_force"]), as_rows(signals), as_rows(action), as_rows(previous_action), self._k, self._p,
              as_rows(obs), as_rows(terms), as_rows(values))  # fmt: skip
        return obs, terms, named(METRICS, values), not_terminated(lead)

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


# -- compiled per-step kernels (envs/core/kernels.py): one env's row, looped over a batch's --------
METRICS = (
    "swing_progress", "tilt_moment", "swivel_moment", "effort", "pelvis_tilt", "pelvis_swivel", "position_error", "joint_error",
    "foot_clearance", "heel_slip", "stance_hip_force", "belt_force", "scuff_force", "scuff_time", "foot_slip", "scuff_impulse",
    "window_clearance",
)  # fmt: skip
NL = len(LEG_JOINTS)
NP = len(ANGLES)  # the passive joints: the stance hip's tilt and swivel (tau_msd4, tau_msd5), then the leg's
_PROPERTY = np.array([STANCE_HIP[a] for a in PELVIS_JOINTS] + list(range(NL)))  # each one's row in envs/pelvis/passive.py
_LOW, _HIGH = RANGES[:, 0].copy(), RANGES[:, 1].copy()
# the observation's layout (SwingTask.observation_layout; checked at construction)
_PROGRESS_OBS, _REMAINING_OBS, _REF_OBS, _TARGET_OBS, _HEEL_OBS, _CLEARANCE_OBS, _PREVIOUS_OBS = 17, 18, 19, 33, 40, 43, 44
# SwingTask._k: the moments' actuators, the belt drive, the servos (3) and their activations (3); the passive joints' (the
# angles') joint start; the angles' qpos and dof and the slides' qpos starts; sensordata starts; the belt; passive_substeps;
# the belt velocity sensor
_TILT_CTRL, _SWIVEL_CTRL, _DRIVE, _SERVO, _SERVO_ACT = 0, 1, 2, 3, 6
_PASSIVE_JOINT, _ANGLE_Q, _ANGLE_V, _SLIDE_Q, _HEEL, _TOE, _HEEL_VEL, _TOE_VEL, _TOUCH, _BELT_V, _EVERY, _BELT_VEL = range(9, 21)
# SwingTask._p, one row: moment centre (2), half range (2); the passive joints' base damping (7); target angles (7), heel (3);
# sole radii (2); effort weights (2) and their roots (2); pelvis bounds (2); belt speed, dt, belt height, scales (3), leg weight,
# swing duration
_CENTRE, _HALF, _BASE_DAMPING, _TARGET, _HEEL_TARGET, _RADIUS, _EFFORT_W, _EFFORT_ROOT, _BOUNDS = 0, 2, 4, 11, 18, 21, 23, 25, 27
_BELT_SPEED, _DT, _BELT_HEIGHT, _TRACKING_SCALE, _ANGLE_SCALE, _POSITION_SCALE, _LEG_WEIGHT, _SWING = range(29, 37)


@kernel(inner=True)
def _exact_row(q, v, k, p, i):
    """Whether passive joint ``i`` (of :data:`ANGLES`) is simulated exactly this step
    (SwingTask.exact_joints): it could reach a bound's blend, or move so fast that its linearized
    spring could miss the polynomial by more than ``LINEARIZATION_TOLERANCE`` (half the curvature
    times the squared travel)."""
    j = _PROPERTY[i]
    x, w = q[k[_ANGLE_Q] + i], v[k[_ANGLE_V] + i]
    reach = abs(w) * (2.0 * p[_DT]) + LIMIT_MARGIN
    travel = RATE_MARGIN * abs(w) * p[_DT]
    fast = 0.5 * abs(joint_curvature(j, x)) * travel * travel > LINEARIZATION_TOLERANCE
    return k[_EVERY] != 0 or x - _LOW[j] < reach or _HIGH[j] - x < reach or fast


@kernel(inner=True)
def _actuate_row(ctrl, act, q, v, applied, stiffness, spring, damping, signals, action, k, p):
    ctrl[k[_TILT_CTRL]] = p[_CENTRE] + p[_HALF] * action[0]
    ctrl[k[_SWIVEL_CTRL]] = p[_CENTRE + 1] + p[_HALF + 1] * action[1]
    ctrl[k[_DRIVE]] = -p[_BELT_SPEED]
    for i in range(3):
        act[k[_SERVO_ACT + i]] = signals[_SERVO_TARGET.start + i]
        ctrl[k[_SERVO + i]] = signals[_SERVO_RATE.start + i]
    for i in range(NP):
        x = q[k[_ANGLE_Q] + i]
        moment, spring_k = joint_linearization(_PROPERTY[i], x)
        applied[k[_ANGLE_V] + i] = moment
        stiffness[k[_PASSIVE_JOINT] + i] = 0.0 if _exact_row(q, v, k, p, i) else spring_k
        spring[k[_ANGLE_Q] + i] = x
        damping[k[_ANGLE_V] + i] = p[_BASE_DAMPING + i]


@kernel(inner=True)
def _substep_row(q, stiffness, applied, damping, k, p):
    for i in range(NP):
        if stiffness[k[_PASSIVE_JOINT] + i] == 0.0:
            moment, limit_damping = joint_passive(_PROPERTY[i], q[k[_ANGLE_Q] + i])
            applied[k[_ANGLE_V] + i] = moment
            damping[k[_ANGLE_V] + i] = p[_BASE_DAMPING + i] + limit_damping


@kernel(inline=True)
def _clearance(s, k, p, i):
    """Height (m) of the heel's (i = 0) or toe's (1) sphere's lowest point above the belt surface."""
    return s[(k[_HEEL] if i == 0 else k[_TOE]) + 2] - p[_RADIUS + i] - p[_BELT_HEIGHT]


@kernel(inner=True)
def _observe_row(q, v, s, signals, previous_action, k, p, obs):
    """Angles, rates, stance hip, progress .. reference rates, target, heel error, clearance, previous action."""
    put(obs, 0, q, k[_ANGLE_Q], 7)
    put(obs, 7, v, k[_ANGLE_V], 7)
    put(obs, 14, q, k[_SLIDE_Q], 3)
    put(obs, _PROGRESS_OBS, signals, 0, _OBSERVED_SIGNALS)
    put(obs, _TARGET_OBS, p, _TARGET, 7)
    for i in range(3):
        obs[_HEEL_OBS + i] = s[k[_HEEL] + i] - p[_HEEL_TARGET + i]
    obs[_CLEARANCE_OBS] = min(_clearance(s, k, p, 0), _clearance(s, k, p, 1))
    put(obs, _PREVIOUS_OBS, previous_action, 0, previous_action.size)


@kernel(inner=True)
def _terminal_error(obs, p):
    angles = position = 0.0
    for i in range(7):
        e = (obs[i] - p[_TARGET + i]) / p[_ANGLE_SCALE]
        angles += e * e
    for i in range(3):
        e = obs[_HEEL_OBS + i] / p[_POSITION_SCALE]
        position += e * e
    return angles / 7 + position


@kernel(inner=True)
def _events(rec, obs, k, p):
    """The contacts of the control step that ended at ``obs``, from its physics steps' sensor
    records ``rec`` (frame_skip, n_sensordata): record i is the state at progress
    ``p_end - (frame_skip - i) / frame_skip * dt / swing_duration``.

    Returns the scuff force's peak (N), the scuff's duration (s) and impulse (N s) -- belt contact
    from ``SCUFF_START`` on, in every step but the heel-strike one --, the lowest clearance inside
    ``CLEARANCE_WINDOW`` (m; +inf where no record is in it), the lowest clearance and the highest
    belt force of the step, and the fastest sole slip against the belt (m/s)."""
    n = rec.shape[0]
    h = p[_DT] / n
    end = obs[_PROGRESS_OBS]
    landing = obs[_REMAINING_OBS] <= 0.5 * p[_DT]  # the heel-strike step: the foot arriving is the goal
    peak = duration = impulse = belt = slip = 0.0
    window = lowest = np.inf
    for i in range(n):
        s = rec[i]
        progress = end - (n - i) * h / p[_SWING]
        force = s[k[_TOUCH]]
        clearance = min(_clearance(s, k, p, 0), _clearance(s, k, p, 1))
        lowest = min(lowest, clearance)
        belt = max(belt, force)
        slip = max(slip, _foot_slip(s, k, p))
        if CLEARANCE_WINDOW[0] <= progress <= CLEARANCE_WINDOW[1]:
            window = min(window, clearance)
        if progress >= SCUFF_START and not landing:
            peak = max(peak, force)
            impulse += force * h
            if force >= TOUCH_FORCE:
                duration += h
    return peak, duration, impulse, window, lowest, belt, slip


@kernel(inner=True)
def _reward_row(obs, action, previous_action, signals, impulse, k, p, terms):
    """Leg tracking exp(-mean((error / scale)^2)), the heel-strike error at the last step, effort (w tau^2),
    squared excursion past the pelvis bounds, scuffing (the step's mean scuff force, from its scuff
    ``impulse`` over every physics step (:func:`_events`), in leg weights), action rate."""
    tracking = 0.0
    for i in range(2, 7):
        e = (obs[i] - obs[_REF_OBS + i]) / p[_TRACKING_SCALE]
        tracking += e * e
    final = signals[_OBSERVED_SIGNALS]
    effort = rate = bound = 0.0
    for j in range(2):
        z = action[j] * p[_EFFORT_ROOT + j]
        d = action[j] - previous_action[j]
        high = p[_BOUNDS + j]
        excess = max(obs[j] - high, 0.0) + max(-high - obs[j], 0.0)
        effort += z * z
        rate += d * d
        bound += excess * excess
    terms[0] = np.exp(-tracking / NL)
    terms[1] = 0.0 if final == 0.0 else final * _terminal_error(obs, p)
    terms[2], terms[3] = effort / 2, bound
    terms[4] = impulse / (p[_DT] * p[_LEG_WEIGHT])
    terms[5] = rate / 2


@kernel(inner=True)
def _foot_slip(s, k, p):
    """Horizontal speed of the sole against the belt (m/s) where it touches (heel, toe: the faster), else 0."""
    if s[k[_TOUCH]] < TOUCH_FORCE:
        return 0.0
    slip = 0.0
    for i in range(2):
        if _clearance(s, k, p, i) <= 1e-3:
            vel = k[_HEEL_VEL] if i == 0 else k[_TOE_VEL]
            slip = max(slip, np.hypot(s[vel] - s[k[_BELT_VEL]], s[vel + 1]))
    return slip


@kernel(inner=True)
def _metrics_row(obs, s, events, force, k, p, m):
    """The step's metrics; its ``events`` (belt force, scuffs, clearances, slip) over every physics step (:func:`_events`)."""
    tilt = p[_CENTRE] + p[_HALF] * obs[_PREVIOUS_OBS]
    swivel = p[_CENTRE + 1] + p[_HALF + 1] * obs[_PREVIOUS_OBS + 1]
    heel = joint = servo = 0.0
    for i in range(3):
        heel += obs[_HEEL_OBS + i] * obs[_HEEL_OBS + i]
        f = force[k[_SERVO + i]]
        servo += f * f
    for i in range(7):
        e = obs[i] - p[_TARGET + i]
        joint += e * e
    peak, duration, impulse, window, lowest, belt, slip = events
    m[0], m[1], m[2] = obs[_PROGRESS_OBS], tilt, swivel
    m[3] = (p[_EFFORT_W] * tilt * tilt + p[_EFFORT_W + 1] * swivel * swivel) * p[_DT]  # N^2 m^2 s this step
    m[4], m[5], m[6], m[7] = obs[0], obs[1], np.sqrt(heel), np.sqrt(joint / 7)
    m[8], m[9], m[10], m[11] = lowest, s[k[_HEEL_VEL]] - s[k[_BELT_VEL]], np.sqrt(servo), belt
    m[12], m[13], m[14], m[15], m[16] = peak, duration, slip, impulse, window


@kernel
def _actuate(ctrl, act, q, v, applied, stiffness, spring, damping, signals, action, k, p):
    for r in range(ctrl.shape[0]):
        pr = p[r % p.shape[0]]
        _actuate_row(ctrl[r], act[r], q[r], v[r], applied[r], stiffness[r], spring[r], damping[r], signals[r], action[r], k, pr)


@kernel
def _exact_joints(q, v, k, p, exact):
    for r in range(q.shape[0]):
        pr = p[r % p.shape[0]]
        for i in range(NP):
            exact[r, i] = _exact_row(q[r], v[r], k, pr, i)


@kernel
def _substep(q, stiffness, applied, damping, mask, k, p):
    for r in range(q.shape[0]):
        pr = p[r % p.shape[0]]
        if mask[r]:
            _substep_row(q[r], stiffness[r], applied[r], damping[r], k, pr)


@kernel
def _observe(q, v, s, signals, previous_action, k, p, obs):
    for r in range(obs.shape[0]):
        pr = p[r % p.shape[0]]
        _observe_row(q[r], v[r], s[r], signals[r], previous_action[r], k, pr, obs[r])


@kernel
def _terminal_errors(obs, p, error):
    for r in range(obs.shape[0]):
        pr = p[r % p.shape[0]]
        error[r] = _terminal_error(obs[r], pr)


@kernel
def _reward(obs, action, previous_action, signals, rec, k, p, terms):
    for r in range(obs.shape[0]):
        pr = p[r % p.shape[0]]
        _reward_row(obs[r], action[r], previous_action[r], signals[r], _events(rec[r], obs[r], k, pr)[2], k, pr, terms[r])


@kernel
def _metrics(obs, s, rec, force, k, p, m):
    for r in range(obs.shape[0]):
        pr = p[r % p.shape[0]]
        _metrics_row(obs[r], s[r], _events(rec[r], obs[r], k, pr), force[r], k, pr, m[r])


@kernel
def _step(q, v, s, rec, force, signals, action, previous_action, k, p, obs, terms, m):
    for r in range(obs.shape[0]):
        pr = p[r % p.shape[0]]
        _observe_row(q[r], v[r], s[r], signals[r], action[r], k, pr, obs[r])
        events = _events(rec[r], obs[r], k, pr)  # once per step: the reward's scuff term and the metrics
        _reward_row(obs[r], action[r], previous_action[r], signals[r], events[2], k, pr, terms[r])
        _metrics_row(obs[r], s[r], events, force[r], k, pr, m[r])
