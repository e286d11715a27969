"""gaitgym/PelvisSwingAssist-v0: passive leg moments, model geometry, prescribed stance hip, baselines."""

import os

import gymnasium as gym
import mujoco
import numpy as np
import pytest
from agreement import assert_agree

import gaitgym  # noqa: F401
from gaitgym.envs.pelvis import passive
from gaitgym.envs.pelvis.env import SwingConfig

ID = "gaitgym/PelvisSwingAssist-v0"


@pytest.fixture(scope="module")
def env():
    return gym.make(ID, reset_noise_scale=0.0)


# -- passive moments ---------------------------------------------------------------------------
@pytest.mark.parametrize("j", range(5))
def test_elastic_moment_restores_and_is_monotone_over_the_range(j):
    lo, hi = passive.RANGES[j]
    q = np.zeros((4001, 5))
    q[:, j] = np.linspace(lo, hi, 4001)
    tau = passive.elastic_moment(q)[:, j]
    assert tau[0] > 0 > tau[-1], passive.JOINTS[j]  # pushes back into the range at both bounds
    assert np.all(np.diff(tau) < 0), passive.JOINTS[j]  # strictly decreasing: one equilibrium
    np.testing.assert_allclose(tau, np.polyval(passive.POLYNOMIALS[j][::-1], q[:, j]), rtol=1e-12, atol=1e-12)


def test_printed_magnitudes_are_kept():
    printed = [(1.0863, 1.5721, 6.3488, 23.0405), (0.0542, 0.8266, 6.0205, 29.0271), (0.6837, 0.7621, 0.9772, 2.2620),
               (24.9343, 53.1584, 37.5211, 9.8685), (0.1305, 3.99564, 1.5596, 4.7881, 2.4229, 6.2372, 5.6802, 19.5304)]  # fmt: skip
    for coeffs, mags in zip(passive.POLYNOMIALS, printed):
        np.testing.assert_array_equal(np.abs(coeffs), mags)
        assert all(c < 0 for c in coeffs[1::2])  # odd powers restoring


def test_blend_is_c2_and_reaches_one():
    d = np.linspace(-0.02, 0.12, 14001)
    h = d[1] - d[0]
    b = passive.blend(d)
    db, ddb = np.gradient(b, h), np.gradient(np.gradient(b, h), h)
    for at, value in ((0.0, 0.0), (0.1, 1.0)):
        near = np.abs(d - at) < 2e-3
        assert np.all(np.abs(b[near] - value) < 1e-4)
        assert np.all(np.abs(db[near]) < 0.2) and np.all(np.abs(ddb[near]) < 200)  # beta' and beta'' -> 0
    assert np.all(np.diff(b) >= -1e-15) and b[d < 0].max() == 0 and b[d > 0.1].min() == 1.0
    # the blend's first and second derivatives vanish at both ends (polynomial identities)
    x = 0.1
    assert np.isclose(3e6 * x**4 - 6e5 * x**3 + 3e4 * x**2, 0.0) and np.isclose(1.2e7 * x**3 - 1.8e6 * x**2 + 6e4 * x, 0.0)


@pytest.mark.parametrize("j", range(5))
def test_hard_limit_law(j):
    lo, hi = passive.RANGES[j]
    q = np.tile(passive.RANGES[:, 0] * 0.5 + passive.RANGES[:, 1] * 0.5, (5, 1))
    q[:, j] = [lo + 0.01, hi - 0.01, hi + 0.05, hi + 0.3, lo - 0.3]
    stiff, damping = passive.limit_moment(q)
    assert stiff[0, j] == stiff[1, j] == damping[0, j] == damping[1, j] == 0.0  # inside: nothing
    beta = passive.blend(0.05)
    np.testing.assert_allclose(stiff[2, j], -beta * 1e4 * 0.05)
    np.testing.assert_allclose([stiff[3, j], stiff[4, j]], [-1e4 * 0.3, 1e4 * 0.3])  # beyond the blend: beta = 1
    np.testing.assert_allclose(damping[2:, j], [beta * 500, 500, 500])
    total = passive.passive_moment(q[3], np.full(5, 0.2))
    np.testing.assert_allclose(total[j], passive.elastic_moment(q[3])[j] - 1e4 * 0.3 - 500 * 0.2)


def test_simulation_applies_the_passive_moments(env):
    u = env.unwrapped
    env.reset(seed=0)
    leg_q = u.task.angle_q[2:]
    q = passive.RANGES[:, 1] + np.array([0.02, -0.1, 0.2, 0.05, -0.3])  # some beyond, some inside the bounds
    u.data.qpos[leg_q] = q
    u.task.substep(u._state, u.data.time)
    stiff, damping = passive.limit_moment(q)
    expected = [np.polyval(c[::-1], x) for c, x in zip(passive.POLYNOMIALS, q)] + stiff
    np.testing.assert_allclose(u.data.qfrc_applied[u.task.leg_v], expected, rtol=1e-12)
    np.testing.assert_allclose(u.model.dof_damping[u.task.leg_v], damping)
    mujoco.mj_forward(u.model, u.data)
    np.testing.assert_allclose(u.data.qfrc_damper[u.task.leg_v], -damping * u.data.qvel[u.task.leg_v], atol=1e-9)
    # a slow control step away from the bounds: MuJoCo's joint spring (linearized about the step's
    # start) plus the applied moment give the polynomials at the angles the step ends with
    env.reset(seed=0)
    u.data.qvel[u.task.leg_v] *= 0.2  # (the toe-off knee, 5 rad/s, is fast enough to be simulated exactly)
    env.step(np.zeros(2))
    mujoco.mj_forward(u.model, u.data)
    q = u.data.qpos[leg_q]
    applied = u.data.qfrc_applied[u.task.leg_v] + u.data.qfrc_spring[u.task.leg_v]
    assert np.all(u.model.jnt_stiffness[u.task._leg_joints] > 0)
    np.testing.assert_allclose(applied, passive.elastic_moment(q), atol=0.05)


def test_the_stance_hip_carries_the_hips_passive_moments(env):
    """tau_msd4, tau_msd5: the stance hip's adduction is the pelvis tilt (+ = swing side down) and
    its internal rotation the swivel (the stance femur stands still), so the tilt and swivel joints
    carry the hip's adduction and rotation moments (polynomial and hard limit) at those angles --
    a few N m against the robot's hundreds: 6.3 N m at the 30 deg tilt bound."""
    u = env.unwrapped
    env.reset(seed=0)
    t = u.task
    for tilt, swivel in ((0.3, -0.4), (-0.2, 0.5), (np.radians(31.0), np.radians(-62.0))):  # the last two past the hard limits
        u.data.qpos[t.angle_q[:2]] = tilt, swivel
        u.model.jnt_stiffness[t._passive_joints] = 0.0  # every joint exact (as actuate leaves a joint near a bound)
        t.substep(u._state, u.data.time)
        moments = passive.passive_moment(np.array([0.0, tilt, swivel, 0.5, 0.0]), np.zeros(5))  # hip adduction, rotation
        np.testing.assert_allclose(u.data.qfrc_applied[t.angle_v[:2]], moments[1:3], rtol=1e-12)
    assert passive.elastic_moment(np.array([0.0, np.radians(30.0), 0.0, 0.5, 0.0]))[1] == pytest.approx(-6.3, abs=0.05)
    # the geometry behind the mapping: + tilt lowers the swing (right, -y) hip, i.e. adducts the stance (left) hip
    u.data.qpos[t.angle_q] = 0.0
    u.data.qpos[t.angle_q[0]] = 0.2
    mujoco.mj_kinematics(u.model, u.data)
    assert u.data.xpos[u.model.body("thigh").id, 2] < u.data.site("stance_hip").xpos[2]


def test_the_linearization_is_the_polynomials_value_and_slope():
    rng = np.random.default_rng(1)
    q = rng.uniform(passive.RANGES[:, 0] - 0.1, passive.RANGES[:, 1] + 0.1, (500, 5))
    moment, stiffness = passive.elastic_linearization(q)
    assert_agree(moment, passive.elastic_moment(q))  # Horner with its slope against the plain polynomial
    h = 1e-6
    slope = (passive.elastic_moment(q + h) - passive.elastic_moment(q - h)) / (2 * h)  # central difference, O(h^2) + rounding ~1e-8
    np.testing.assert_allclose(stiffness, -slope, atol=1e-6)
    for row, m, k in zip(q, moment, stiffness):  # the single env's compiled scalar path (tests/agreement.py)
        got_m, got_k = passive.linearization_scalar(row.tolist())
        assert_agree(got_m, m, err_msg="moment")
        assert_agree(got_k, k, err_msg="stiffness")
    # the curvature that decides where the linearization is good enough: central difference of the slope
    h = 1e-4
    second = (passive.elastic_moment(q + h) - 2 * passive.elastic_moment(q) + passive.elastic_moment(q - h)) / h**2  # O(h^2) ~1e-6
    curvature = passive.elastic_curvature(q)
    np.testing.assert_allclose(curvature, second, rtol=1e-5, atol=1e-3)
    for row, c in zip(q[:50], curvature[:50]):
        assert_agree([passive.joint_curvature(j, x) for j, x in enumerate(row.tolist())], c, err_msg="curvature")


def _pd_swing(seed, **config):
    from gaitgym.policies import make_policy

    env = gym.make(ID, **config)
    policy = make_policy("pd", env)
    policy.reset(seed)
    obs, _ = env.reset(seed=seed)
    return env, policy, obs


def _replay_physics_steps(env, policy, obs, at_each):
    """Run one episode of ``policy``, every control step first replayed one 1 ms physics step at a
    time from a saved state (the env's own inputs: ``actuate``, and ``substep`` where it needs it):
    ``at_each(u, q_before)`` after every ``mj_step``, whose derived fields (contacts, sensors,
    passive forces) are those of the state ``q_before`` it started from.  Then the env steps.
    Returns the infos of the env's steps."""
    u, t = env.unwrapped, env.unwrapped.task
    full = mujoco.mjtState.mjSTATE_INTEGRATION
    saved = np.empty(mujoco.mj_stateSize(u.model, full))
    infos = []
    while True:
        action, _ = policy.predict(obs, deterministic=True)
        mujoco.mj_getState(u.model, u.data, saved, full)
        t.actuate(u._state, action, u._signals(u._step_index))
        exact = bool(t.needs_substeps(u._state))
        for _ in range(u.frame_skip):
            q = u.data.qpos.copy()
            if exact:
                t.substep(u._state, u.data.time)
            mujoco.mj_step(u.model, u.data)
            at_each(u, q)
        mujoco.mj_setState(u.model, u.data, saved, full)
        obs, _, terminated, truncated, info = env.step(action)
        infos.append({**info, "exact": exact})
        if terminated or truncated:
            return infos


@pytest.mark.parametrize("name", ["pd", "optimal", "pretrained"])
def test_the_linearized_spring_applies_the_polynomials_at_every_physics_step(name):
    """Along the swings of the baselines and the shipped policy (the optimum's and the learned
    policy's are the fastest: knee and ankle up to 10 rad/s), the passive moment MuJoCo applies
    (joint spring about the step's start + applied moment) at every physics step against the
    source's polynomials at that step's angles.  The linearization misses by about half the
    curvature times the squared angle change over a 10 ms step -- 0.24 N m on the knee at 10 rad/s
    -- so joints that fast are simulated exactly (``LINEARIZATION_TOLERANCE``, 0.03 N m predicted):
    0.05 N m bounds the error (measured 0.028 N m), under 0.5 % of the knee's passive moment range."""
    from gaitgym.policies import make_policy

    env = gym.make(ID)
    policy = make_policy(name, env)
    policy.reset(0)
    obs, _ = env.reset(seed=0)
    leg_q, leg_v, worst = env.unwrapped.task._leg_q_slice, env.unwrapped.task.leg_v, [0.0]

    def check(u, q):
        applied = u.data.qfrc_applied[leg_v] + u.data.qfrc_spring[leg_v]
        worst[0] = max(worst[0], float(np.abs(applied - passive.passive_scalar(q[leg_q].tolist())[0]).max()))

    infos = _replay_physics_steps(env, policy, obs, check)
    assert sum(not i["exact"] for i in infos) > 10  # the linearization is in use
    assert worst[0] < 0.05


@pytest.mark.parametrize("name", ["pd", "zero"])
def test_contacts_between_control_samples_are_seen(name):
    """The contact metrics against a 1 ms replay that reads MuJoCo's contacts itself: the normal
    force of every contact on the belt (``mj_contactForce``) and the sole spheres' lowest points
    (geom positions) at every physics step.  The PD swing's toe brushes the belt for ~3 ms at ~1.1
    kN between two 10 ms samples, which the control samples alone never show."""
    from gaitgym.envs.pelvis.task import CLEARANCE_WINDOW, SCUFF_START, TOUCH_FORCE
    from gaitgym.policies import make_policy

    env = gym.make(ID)
    u = env.unwrapped
    policy = make_policy(name, env)
    policy.reset(0)
    obs, _ = env.reset(seed=0)
    t, m = u.task, u.model
    belt, soles = m.geom("belt_surface").id, [m.geom("heel").id, m.geom("toe").id]
    top = u.data.geom_xpos[belt, 2] + m.geom_size[belt, 2]
    force6 = np.zeros(6)
    steps = []  # (time at the physics step's start, belt normal force, clearance)

    def record(u, q):
        total = 0.0
        for i in range(u.data.ncon):
            c = u.data.contact[i]
            if belt in (c.geom1, c.geom2):
                mujoco.mj_contactForce(m, u.data, i, force6)
                total += force6[0]
        clearance = min(u.data.geom_xpos[g, 2] - m.geom_size[g, 0] for g in soles) - top
        steps.append((u.data.time - m.opt.timestep, total, clearance))

    infos = _replay_physics_steps(env, policy, obs, record)
    time, force, clearance = np.array(steps).T
    progress = time / t.swing_duration
    scuffing = (progress >= SCUFF_START - 1e-9) & (time < t.swing_duration - u.dt - 1e-9)  # not the heel-strike step
    window = (progress >= CLEARANCE_WINDOW[0] - 1e-9) & (progress <= CLEARANCE_WINDOW[1] + 1e-9)
    h = m.opt.timestep
    got = {k: np.array([i[k] for i in infos]) for k in ("scuff_force", "scuff_time", "scuff_impulse", "window_clearance", "belt_force")}
    # contact forces: the touch sensor sums the same contacts' normal forces (to its solver's last bits)
    np.testing.assert_allclose(got["scuff_force"].max(), force[scuffing].max(initial=0.0), rtol=1e-6, atol=1e-6)
    np.testing.assert_allclose(got["belt_force"].max(), force.max(), rtol=1e-6)
    np.testing.assert_allclose(got["scuff_impulse"].sum(), force[scuffing].sum() * h, rtol=1e-6, atol=1e-9)
    assert got["scuff_time"].sum() == pytest.approx(h * np.count_nonzero(force[scuffing] >= TOUCH_FORCE), abs=1e-9)
    assert np.min(got["window_clearance"]) == pytest.approx(clearance[window].min(), abs=1e-9)
    if name == "pd":  # brushes the belt between two samples: invisible in the control samples' clearance
        assert 0.002 <= got["scuff_time"].sum() <= 0.006 and got["scuff_force"].max() > 500.0
        assert clearance[window].min() < 0.0
        sampled = np.array([i["swing_progress"] for i in infos])
        in_window = (sampled >= CLEARANCE_WINDOW[0]) & (sampled <= CLEARANCE_WINDOW[1])
        at_samples = clearance[u.frame_skip :: u.frame_skip]  # the states the control steps end on (but the last)
        assert min(c for c, w in zip(at_samples, in_window[:-1]) if w) > 0.0


def test_the_linearized_swing_follows_the_exact_one_off_the_belt():
    """A PD swing that never touches the belt (0.5 s, hiking 0.4 rad; the default PD swing brushes
    it, at every physics step it is seen to), with the polynomials linearized per control step and
    with them evaluated at every physics step (``passive_substeps``): the same swing within 0.15 deg
    and 0.1 mm.  (A swing that grazes the belt is sensitive to its contact and is not compared.)"""
    from gaitgym.policies.pelvis import PelvisPD

    runs = []
    for exact in (False, True):
        env = gym.make(ID, swing_duration=0.5, passive_substeps=exact)
        policy, (obs, _) = PelvisPD(env, hike=0.4), env.reset(seed=0)
        angles, forces = [], []
        while True:
            obs, _, terminated, truncated, info = env.step(policy.predict(obs)[0])
            angles.append(env.unwrapped.data.qpos[env.unwrapped.task.angle_q].copy())
            forces.append(info["belt_force"])
            if terminated or truncated:
                break
        runs.append((np.array(angles), info["position_error"], max(forces)))
    (linear, linear_error, force), (exact, exact_error, exact_force) = runs
    assert force == exact_force == 0.0
    assert np.degrees(np.abs(linear - exact)).max() < 0.15
    assert abs(linear_error - exact_error) < 1e-4


def test_joints_near_a_bound_are_simulated_exactly(env):
    """A joint within reach of a hard limit's blend gets no linearized spring: its exact moments at
    every physics step; the others keep theirs.  Mid-range no joint does, unless ``passive_substeps``."""
    u = env.unwrapped
    env.reset(seed=0)
    t, state = u.task, u._state
    u.data.qvel[:] = 0.0
    u.data.qpos[t.angle_q[2:]] = passive.RANGES.mean(axis=1)
    t.actuate(state, np.zeros(2), u._signals(0))
    assert not any(t.exact_joints(state)) and not t.needs_substeps(state)
    for j, bound in ((3, 0.0), (4, passive.RANGES[4, 1])):  # the knee near full extension, the ankle near full dorsiflexion
        q = passive.RANGES.mean(axis=1)
        q[j] = bound + (0.01 if j == 3 else -0.01)
        u.data.qpos[t.angle_q[2:]] = q
        assert t.exact_joints(state) == [False, False] + [k == j for k in range(5)]  # (the stance hip's tilt and swivel first)
        t.actuate(state, np.zeros(2), u._signals(0))
        assert t.needs_substeps(state)
        stiffness = u.model.jnt_stiffness[t._leg_joints]
        assert stiffness[j] == 0.0 and np.all(np.delete(stiffness, j) > 0)
        t.substep(state, u.data.time)  # the exact moment for that joint, the others' applied moments as linearized
        moment, damping = passive.passive_scalar(q.tolist())
        assert_agree(u.data.qfrc_applied[t.leg_v[j]], moment[j])
        assert_agree(np.delete(u.data.qfrc_applied[t.leg_v], j), np.delete(passive.elastic_moment(q), j))  # kernel vs NumPy
    u.data.qpos[t.angle_q[0]] = passive.RANGES[1, 1] - 0.01  # the stance hip near full adduction (the tilt: right side down)
    assert t.exact_joints(state)[0]
    exact = gym.make(ID, passive_substeps=True).unwrapped
    exact.reset(seed=0)
    exact.task.actuate(exact._state, np.zeros(2), exact._signals(0))
    assert all(exact.task.exact_joints(exact._state)) and exact.task.needs_substeps(exact._state)


def test_the_stance_hip_follows_the_prescribed_translation():
    """The servos' targets move continuously (their activations integrate the targets' rates over
    each control step): the stance hip stays within 1 mm of the gait model's translation (a stiff
    servo's lag; measured 0.36 mm)."""
    env, policy, obs = _pd_swing(0)
    u = env.unwrapped
    worst = 0.0
    while True:
        obs, _, terminated, truncated, info = env.step(policy.predict(obs)[0])
        worst = max(worst, np.abs(u.data.qpos[u.task.slide_q] - u.task.stance_hip(info["swing_progress"])).max())
        if terminated or truncated:
            break
    assert worst < 1e-3


# -- model --------------------------------------------------------------------------------------
def test_axes_map_the_source_frame_to_z_up(env):
    """x forward, z up, y left: flexion moves the knee forward, adduction toward the midline (+y),
    knee flexion the ankle backward, dorsiflexion lifts the toe, tilt + drops the right side."""
    u = env.unwrapped
    m, d = u.model, mujoco.MjData(u.model)

    def pos(name, **angles):
        d.qpos[:] = 0
        for k, v in angles.items():
            d.qpos[m.joint(k).qposadr[0]] = v
        mujoco.mj_kinematics(m, d)
        return d.body(name).xpos.copy() if name in ("shank", "foot", "thigh") else d.site(name).xpos.copy()

    base = pos("shank")
    np.testing.assert_allclose(pos("thigh") - pos("stance_hip"), [0, -0.15, 0], atol=1e-12)
    assert pos("shank", hip_flexion=0.3)[0] > base[0] + 0.1
    assert pos("shank", hip_adduction=0.3)[1] > base[1] + 0.1
    assert pos("foot", knee_flexion=0.5)[0] < pos("foot")[0] - 0.2
    assert pos("toe", ankle_dorsiflexion=0.3)[2] > pos("toe")[2] + 0.04
    assert pos("thigh", pelvis_tilt=0.1)[2] < pos("thigh")[2] - 0.01  # 0.15 sin(0.1)
    assert pos("thigh", pelvis_swivel=0.1)[0] > pos("thigh")[0] + 0.01
    np.testing.assert_allclose(sum(m.body(b).mass[0] for b in ("upper_trunk", "thigh", "shank", "foot")), 46.05 + 9.54 + 3.56 + 1.44)
    trunk = m.body("upper_trunk")
    np.testing.assert_allclose(m.body_ipos[trunk.id], [-0.001, -0.075, 0.36])  # 0.36 m above the pelvis centre


def test_impossible_inertias_are_refused():
    with pytest.raises(ValueError, match="'thigh'.*physically impossible.*30.16 exceeds"):
        gym.make(ID, thigh_inertia=(30.16, 1.15, 0.035))
    spec = mujoco.MjSpec.from_file(str(__import__("gaitgym.assets", fromlist=["asset_path"]).asset_path("pelvis", "pelvis_swing.xml")))
    spec.body("thigh").inertia = [30.16, 1.15, 0.035]
    with pytest.raises(ValueError):  # MuJoCo itself rejects the printed table
        spec.compile()
    # the replacement: de Leva's thigh radius of gyration (0.329 of 0.47 m) for 9.54 kg
    np.testing.assert_allclose(SwingConfig().thigh_inertia[0], 9.54 * (0.329 * 0.47) ** 2, rtol=5e-3)


def test_start_and_target_follow_the_gait_model(env):
    u = env.unwrapped
    obs, _ = env.reset(seed=0)
    t = u.task
    s = u.observation_structure
    # start = the gait model at toe-off (end of stance), target = at heel strike (phase 0 = 1)
    from gaitgym.envs.core.normative import normative_gait

    gait = normative_gait()
    names = ["pelvis_obliquity", "pelvis_rotation", "hip_flexion", "hip_adduction", "hip_rotation", "knee_flexion", "ankle_dorsiflexion"]
    curves = gait.reference(names)
    np.testing.assert_allclose(obs[s["q"]], curves(gait.stance_fraction), atol=1e-12)
    np.testing.assert_allclose(obs[s["target"]], curves(0.0), atol=1e-12)
    # rates are time derivatives of the references (chain rule through the swing duration)
    h = 1e-6
    numeric = (t.reference(0.5 + h) - t.reference(0.5 - h)) / (2 * h) / t.swing_duration
    np.testing.assert_allclose(t.reference(0.5, 1), numeric, rtol=1e-5, atol=1e-6)
    # the belt is under the lower of the toe at toe-off and the heel at heel strike (sphere bottoms)
    toe_clearance = obs[s["foot_clearance"]][0]
    heel_clearance = t.heel_target[2] - t.sole_radius[0] - t.belt_height
    assert min(toe_clearance, heel_clearance) == pytest.approx(0.0, abs=1e-9)
    assert toe_clearance >= -1e-9 and heel_clearance >= -1e-9


def test_stance_hip_is_prescribed_and_its_force_reported(env):
    from gaitgym.policies.pelvis import PelvisPD

    u = env.unwrapped
    policy = PelvisPD(env)
    obs, _ = env.reset(seed=0)
    forces, errors = [], []
    done = False
    while not done:
        a, _ = policy.predict(obs)
        obs, _, term, trunc, info = env.step(a)
        done = term or trunc
        errors.append(obs[u.observation_structure["stance_hip"]] - u.task.stance_hip(obs[u.observation_structure["progress"]][0]))
        forces.append(u.data.actuator_force[u.task.servo_ctrl])
        assert info["stance_hip_force"] == pytest.approx(np.linalg.norm(forces[-1]))
    assert np.abs(errors).max() < 1e-3  # within 1 mm of the prescribed translation
    weight = sum(u.model.body(b).mass[0] for b in ("upper_trunk", "thigh", "shank", "foot")) * 9.81  # not the belt
    assert np.mean(forces, axis=0)[2] == pytest.approx(weight, rel=0.15)  # on average the servo carries the body


def test_effort_metric_integrates_the_moments(env):
    u = env.unwrapped
    env.reset(seed=0)
    a = np.array([0.5, -0.25])
    _, _, _, _, info = env.step(a)
    tau = a * u.config.moment_limit
    assert info["effort"] == pytest.approx(float(np.sum(tau**2)) * u.config.control_dt)
    assert info["tilt_moment"] == pytest.approx(tau[0])


# -- baselines -----------------------------------------------------------------------------------
def run(env, policy, reference=None):
    """One episode; the peak pelvis error against ``reference(observations) -> (n, 2)`` angles."""
    obs, _ = env.reset(seed=0)
    peak = 0.0
    s = env.unwrapped.observation_structure
    while True:
        a, _ = policy.predict(obs)
        obs, _, term, trunc, info = env.step(a)
        if reference is not None:
            o = {name: obs[None, sl] for name, sl in s.items()}
            peak = max(peak, np.abs(obs[s["q"]][:2] - reference(o)[0]).max())
        if term or trunc:
            return info, peak


def test_pd_tracks_the_pelvis_references_and_hikes_the_hip(env):
    from gaitgym.policies.pelvis import PelvisPD

    plain = PelvisPD(env, hike=0.0)
    info, peak = run(env, plain, lambda o: o["reference"][:, :2])
    assert peak < np.radians(2.0)
    assert not info["sim_unstable"]
    # with hiking the swing side rises: at mid-swing the tilt is ~0.3 rad below the normative one
    # (the PD lags the faster reference: a 15 rad/s loop against pi / 0.45 s = 7 rad/s)
    policy = PelvisPD(env)
    obs, _ = env.reset(seed=0)
    s = env.unwrapped.observation_structure
    lift = []
    for _ in range(env.unwrapped._episode_steps):
        obs, *_ = env.step(policy.predict(obs)[0])
        lift.append(obs[s["reference"]][0] - obs[s["q"]][0])
    assert 0.25 < max(lift) < 0.35


def test_optimal_swing_reaches_heel_strike_within_the_bounds(env):
    """From the plain PD's moments (the start that wins at the default settings; one SLSQP run)."""
    from gaitgym.policies.swing_optimization import optimize_swing

    plan = optimize_swing(env.unwrapped.config, starts=(0.0,))
    assert plan.final_position_error < 0.04  # m (the +-30 deg swivel bound binds: unbounded it gets to ~2 cm)
    assert np.degrees(plan.final_joint_error) < 5.0
    assert plan.peak_swivel <= np.radians(30.0) + 1e-3
    assert plan.min_clearance > 0.0  # the ground constraint keeps the foot off the (simulated) belt
    # replayed through the env with light feedback it does as well, without touching the belt
    from gaitgym.policies.pelvis import OptimalSwing

    info, _ = run(env, OptimalSwing(env, starts=(0.0,)))
    assert info["position_error"] < 0.04


def test_the_baselines_read_the_swing_duration_from_the_observed_clock():
    """A 0.6 s swing drawn in an env whose nominal swing is 0.45 s: the observed clock tells 0.6 s at
    every control sample before heel strike, and PD's re-timed hip-hiking reference has the rates and
    accelerations of its angles along that swing (central differences, O(dt^2): 1e-3 relative)."""
    from gaitgym.policies.pelvis import PelvisPD

    drawn = gym.make(ID, reset_noise_scale=0.0, randomize={"swing_duration": {"choice": [0.6]}})
    policy = PelvisPD(drawn)
    assert policy.task.swing_duration == pytest.approx(0.45)
    obs, _ = drawn.reset(seed=0)
    rows = [obs]
    for _ in range(drawn.unwrapped._episode_steps):
        obs, _, terminated, truncated, _ = drawn.step(policy.predict(obs)[0])
        rows.append(obs)
    o = policy.observe(np.array(rows))
    durations = policy.observed_swing_duration(o)
    np.testing.assert_allclose(durations[:-1], 0.6, rtol=1e-12)
    assert durations[-1] == pytest.approx(0.45) and truncated  # at heel strike the clock says nothing: nominal
    angle, rate, acc = policy.pelvis_reference(o, 0.3)
    dt = drawn.unwrapped.dt
    np.testing.assert_allclose((angle[2:-1] - angle[:-3]) / (2 * dt), rate[1:-2], rtol=1e-3, atol=1e-3 * np.abs(rate).max())
    np.testing.assert_allclose((rate[2:-1] - rate[:-3]) / (2 * dt), acc[1:-2], rtol=1e-2, atol=1e-2 * np.abs(acc).max())


@pytest.mark.slow
@pytest.mark.timeout(300)  # about 3x its time on 2 busy cores: a test that grows past it fails
def test_the_optimum_replans_for_the_observed_swing_duration():
    """On a drawn 0.6 s swing ``optimal_informed`` is the optimum solved for an env whose nominal swing
    is 0.6 s (the same episode to 0.1 mm); ``optimal``, the nominal 0.45 s plan replayed by progress,
    misses by over 3x; at the nominal swing the two are one policy."""
    from gaitgym.policies.pelvis import OptimalSwing, OptimalSwingInformed
    from gaitgym.training.evaluate import run_episode

    drawn = gym.make(ID, randomize={"swing_duration": {"choice": [0.6]}})
    own = gym.make(ID, swing_duration=0.6)
    for seed in (0, 1):
        informed = run_episode(drawn, OptimalSwingInformed(drawn), seed)[0]["final_position_error"]
        planned_for = run_episode(own, OptimalSwing(own), seed)[0]["final_position_error"]
        blind = run_episode(drawn, OptimalSwing(drawn), seed)[0]["final_position_error"]
        assert informed == pytest.approx(planned_for, abs=0.1)  # mm
        assert blind > 3 * informed
    nominal = gym.make(ID)
    assert run_episode(nominal, OptimalSwingInformed(nominal), 0)[0] == run_episode(nominal, OptimalSwing(nominal), 0)[0]


@pytest.mark.slow
@pytest.mark.timeout(600)  # about 3x its time on 2 busy cores: a test that grows past it fails
def test_optimal_swing_reproduces_the_source_findings():
    """The findings that hold over start guesses and seeds (docs/envs/PelvisSwingAssist-v0.md, "What
    reproduces"): at the source's 0.60 s swing most of the effort goes into the tilt (abducting the
    stance hip against gravity); at both durations the +-30 deg swivel bound binds (the unbounded
    optimum swivels further), and at 0.45 s it costs a centimetre of heel accuracy; at 0.60 s the
    optimum without the ground constraint grazes the belt and lands far off (every one of five
    start guesses lands 90 mm or more off), while the constrained one clears it.  (At 0.45 s the
    ground constraint is inactive at the optimum, and that ablation has two optima that another
    CPU's last bits choose between: not asserted.)"""
    from gaitgym.policies.swing_optimization import optimize_swing

    slow, fast = SwingConfig(swing_duration=0.6), SwingConfig()
    plan = optimize_swing(slow)
    assert plan.tilt_effort / plan.effort > 0.7
    for config in (slow, fast):
        bounded, free = optimize_swing(config), optimize_swing(config, swivel_bounded=False)
        assert bounded.peak_swivel <= np.radians(30.0) + 1e-3 and free.peak_swivel > np.radians(35.0)
    assert optimize_swing(fast, swivel_bounded=False).final_position_error < optimize_swing(fast).final_position_error - 0.005
    grounded, ignoring = optimize_swing(slow), optimize_swing(slow, ground=False)
    assert grounded.min_clearance > -1e-4 and ignoring.min_clearance < 0.001
    assert ignoring.final_position_error > grounded.final_position_error + 0.03


def test_a_start_perturbation_is_seeded_checked_and_keyed():
    """``start_perturbation`` (how tools/pelvis_findings.py --sensitivity emulates another CPU's
    last bits) is refused outside [0, 0.1] and enters the plan's options, so the cache keeps a
    perturbed plan apart from the unperturbed one."""
    from gaitgym.policies.swing_optimization import optimize_swing

    with pytest.raises(ValueError, match=r"start_perturbation must be a relative size in \[0, 0.1\], got -1"):
        optimize_swing(SwingConfig(), start_perturbation=-1)


@pytest.mark.slow
@pytest.mark.timeout(400)  # about 3x its time on 2 busy cores: a test that grows past it fails
def test_the_bounded_optimum_does_not_move_with_the_last_bits_of_its_start():
    """The sensitivity table (docs/envs/PelvisSwingAssist-v0.md): the bounded optimum reached from the
    baselines' three start guesses moved by a relative 1e-12 (another CPU's last bits) is the
    unperturbed one within 0.1 mm of heel error, 0.1 % of the objective and 0.5 % of effort -- a
    property of the problem, not of SLSQP's path.  (From one start guess it is not: from hip hiking
    0 alone the moved start ends 470 mm off; the no-ground ablation jumps between two optima 50 mm
    apart even from three.)"""
    from gaitgym.policies.swing_optimization import optimize_swing

    plain = optimize_swing(SwingConfig())
    moved = optimize_swing(SwingConfig(), start_perturbation=1e-12, perturbation_seed=1)
    assert moved.options["start_perturbation"] == 1e-12 and plain.options["start_perturbation"] == 0.0
    assert abs(moved.final_position_error - plain.final_position_error) < 1e-4
    assert moved.objective == pytest.approx(plain.objective, rel=1e-3)
    assert moved.effort == pytest.approx(plain.effort, rel=5e-3)
    assert np.isfinite(plain.objective) and plain.objective > 0


# -- the source's interpretations ------------------------------------------------------------------
def test_hip_segment_joins_the_two_hip_joints_and_sets_the_tilt_lever(env):
    """Table 1's hip segment l_hip = 0.15 m is the distance between the stance and swing hip joint
    centres (human hip joint centres are 0.16-0.20 m apart; 0.30 m would be wider than the pelvis),
    with the trunk's centre of mass on the midline between them.  The gravity moment the robot's
    tilt must hold at rest is then MuJoCo's inverse dynamics of that geometry with Table 2's masses."""
    m = mujoco.MjModel.from_xml_path(str(__import__("gaitgym.assets", fromlist=["asset_path"]).asset_path("pelvis", "pelvis_swing.xml")))
    m.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONTACT  # the straight leg reaches the belt's plane
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    np.testing.assert_allclose(np.linalg.norm(d.site("swing_hip").xpos - d.site("stance_hip").xpos), 0.15, atol=1e-12)
    hip_y = d.site("stance_hip").xpos[1]
    np.testing.assert_allclose(d.body("upper_trunk").xipos[1], hip_y - 0.075, atol=1e-12)
    # static tilt moment about the stance hip (+ tilt drops the swing side): m g times lateral lever
    d.qacc[:] = 0.0  # at rest
    mujoco.mj_inverse(m, d)
    masses = {"upper_trunk": 46.05, "thigh": 9.54, "shank": 3.56, "foot": 1.44}
    lever = sum(mass * (hip_y - d.body(b).xipos[1]) for b, mass in masses.items())
    tilt = env.unwrapped.task.angle_v[0]
    np.testing.assert_allclose(d.qfrc_inverse[tilt], -9.81 * lever, rtol=1e-9)
    # the leg's own share: its weight 0.15 m (plus its centre of mass's small lateral offset) out
    leg = sum(mass * (hip_y - d.body(b).xipos[1]) for b, mass in masses.items() if b != "upper_trunk") / 14.54
    assert 0.15 <= leg < 0.17


def test_printed_hip_flexion_signs_are_not_a_passive_spring():
    """The printed hip-flexion polynomial (+1.0863 +1.5721 q +6.3488 q^2 -23.0405 q^3, rest angle
    31.7 deg) is restoring at the bounds but has negative stiffness around neutral: no passive
    tissue does that, so the linear term's sign is overridden (rest angle 22.9 deg)."""
    q = np.radians(np.linspace(-35.0, 70.0, 20001))
    printed = np.polynomial.Polynomial((1.0863, 1.5721, 6.3488, -23.0405))
    rest = q[np.argmin(np.abs(printed(q)))]
    assert np.degrees(rest) == pytest.approx(31.7, abs=0.05)
    anti = q[printed.deriv()(q) > 0]  # moment rising with the angle: negative stiffness
    assert np.degrees(anti.min()) == pytest.approx(-4.9, abs=0.1) and np.degrees(anti.max()) == pytest.approx(15.4, abs=0.1)
    ours = np.polynomial.Polynomial(passive.POLYNOMIALS[0])
    assert np.all(ours.deriv()(q) < 0)
    assert np.degrees(q[np.argmin(np.abs(ours(q)))]) == pytest.approx(22.9, abs=0.05)


def test_each_printed_polynomial_is_read_in_the_convention_that_makes_it_a_passive_spring():
    """The four sign conventions of a printed polynomial (own moment, holding moment, mirrored
    angle, both).  The ankle's (all "+"): only the holding moment and the mirrored angle are passive
    springs, and only the holding moment is stiffer in dorsiflexion (the Achilles tendon): that is
    the one used.  The hip flexion's: no convention is, and of its single-coefficient sign changes
    only the linear term's makes one."""
    ankle = passive.readings(passive.PRINTED["ankle_dorsiflexion"])
    springs = {name for name, c in ankle.items() if passive.is_passive_spring(c, passive.RANGES[4])}
    assert springs == {"-P(q)", "P(-q)"}
    for name in springs:
        m = np.polynomial.Polynomial(ankle[name])
        stiffer_in_dorsiflexion = abs(m(np.radians(20.0))) > abs(m(np.radians(-20.0)))
        assert stiffer_in_dorsiflexion == (name == "-P(q)")
    np.testing.assert_array_equal(passive.POLYNOMIALS[4], ankle["-P(q)"])
    hip = passive.PRINTED["hip_flexion"]
    assert not any(passive.is_passive_spring(c, passive.RANGES[0]) for c in passive.readings(hip).values())
    flips = [tuple(-c if i == k else c for i, c in enumerate(hip)) for k in range(len(hip))]
    assert [passive.is_passive_spring(c, passive.RANGES[0]) for c in flips] == [False, True, False, False]
    np.testing.assert_array_equal(passive.POLYNOMIALS[0], flips[1])


def test_rest_angles():
    """Each elastic moment's one equilibrium inside its range (deg), from the polynomial's roots:
    hip 22.9 flexion, 6.0 abduction, 24.6 external rotation; knee 53.4 flexion; ankle 1.9
    plantarflexion.  A relaxed leg (lying on its side, gravity-free) rests with the hip and knee
    flexed, the hip slightly abducted and externally rotated, the ankle near neutral."""
    expected = (22.91, -6.04, -24.55, 53.36, -1.89)
    for j, want in enumerate(expected):
        roots = np.polynomial.Polynomial(passive.POLYNOMIALS[j]).roots()
        real = roots[np.abs(roots.imag) < 1e-12].real
        inside = real[(real >= passive.RANGES[j, 0]) & (real <= passive.RANGES[j, 1])]
        assert len(inside) == 1, passive.JOINTS[j]
        assert np.degrees(inside[0]) == pytest.approx(want, abs=0.01), passive.JOINTS[j]


# -- the treadmill ---------------------------------------------------------------------------------
def _settle_on_the_belt(hip_drop=0.06):
    """An env whose straight leg has been lowered onto a still belt (pelvis held level)."""
    env = gym.make(ID, reset_noise_scale=0.0)
    u = env.unwrapped
    env.reset(seed=0)
    u.data.qpos[u.task.angle_q] = 0.0  # the leg straight down, the foot a few cm into the belt's plane
    u.data.qvel[:] = 0.0
    mujoco.mj_forward(u.model, u.data)
    return u, _hold_pelvis(u, hip_drop, 0.0, 2.5)


def _hold_pelvis(u, hip_drop: float, belt_speed: float, seconds: float):
    """Raw physics with the env's passive leg moments: pelvis held level (stiff PD moments), stance
    hip lowered by ``hip_drop`` (m) over 0.5 s, belt at ``belt_speed``; returns per-step records
    (sole clearances, belt force, the foot's forward velocity, the belt's)."""
    m, d, t = u.model, u.data, u.task
    m.jnt_stiffness[t._leg_joints] = 0.0  # the exact moments below, not a step's linearization
    hold = d.qpos[t.slide_q].copy()
    out = []
    for k in range(int(round(seconds / m.opt.timestep))):
        t.substep(u._state, d.time)
        d.act[t.servo_act] = hold - np.array([0.0, 0.0, hip_drop]) * min(1.0, k * m.opt.timestep / 0.5)  # the servo targets
        d.ctrl[t.servo_ctrl] = 0.0  # (their rates)
        t.treadmill.run(d.ctrl, belt_speed)
        d.qfrc_applied[t.angle_v[:2]] = -5e3 * d.qpos[t.angle_q[:2]] - 5e2 * d.qvel[t.angle_v[:2]]
        mujoco.mj_step(m, d)
        foot = np.empty(6)
        mujoco.mj_objectVelocity(m, d, mujoco.mjtObj.mjOBJ_BODY, m.body("foot").id, foot, 0)  # [angular, linear], world
        out.append((t.sole_clearance(d.sensordata).copy(), float(t.treadmill.normal_force(d.sensordata)), foot[3],
                    float(t.treadmill.velocity(d.qvel))))  # fmt: skip
    return out


def test_a_leg_lowered_onto_the_belt_rests_on_it_within_the_contact_softness():
    _, records = _settle_on_the_belt()
    clearance, force = records[-1][0], records[-1][1]
    assert force > 20.0  # the belt carries part of the leg's weight (the hip joint the rest)
    assert -2e-3 < clearance.min() < 1e-3  # resting on the surface, sunk less than 2 mm
    assert max(abs(r[2]) for r in records[-200:]) < 1e-2  # at rest


def test_a_foot_resting_on_the_belt_is_carried_at_the_belt_speed():
    u, _ = _settle_on_the_belt()
    records = _hold_pelvis(u, 0.06, 1.25, 0.3)[200:]  # the belt starts; after 0.2 s the foot rides it
    touching = [r for r in records if r[1] > 1.0]
    assert len(touching) > 0.8 * len(records)
    for _, _, foot_vx, belt in touching:  # the foot rides the belt (its sole pitches as the leg swings back)
        assert belt == pytest.approx(-1.25, rel=1e-3)
        assert foot_vx == pytest.approx(belt, rel=0.05)


@pytest.mark.parametrize("name", ["zero", "pd"])
def test_baseline_feet_stay_on_top_of_the_belt(name):
    """Over 3 seeds at default settings: the foot never sinks more than 5 mm into the belt, and the
    belt is touched."""
    from gaitgym.policies import make_policy

    env = gym.make(ID)
    policy = make_policy(name, env)
    touched = 0.0
    for seed in range(3):
        obs, _ = env.reset(seed=seed)
        done = False
        while not done:
            obs, _, term, trunc, info = env.step(policy.predict(obs)[0])
            done = term or trunc
            assert info["foot_clearance"] > -5e-3, (name, seed, info["foot_clearance"])
            touched = max(touched, info["belt_force"])
    assert touched > 10.0


def test_scuffing_is_penalized_and_reported():
    from gaitgym.policies import make_policy
    from gaitgym.training.evaluate import run_episode

    env = gym.make(ID)
    metrics, _ = run_episode(env, make_policy("zero", env), seed=0)
    assert metrics["scuff_duration"] > 0.02 and metrics["peak_scuff_force"] > 50.0 and metrics["max_foot_slip"] > 0.1
    obs, _ = env.reset(seed=0)
    weights, leg_weight = SwingConfig().reward_weights, env.unwrapped.task.leg_weight
    terms, done, first = [], False, True
    while not done:
        obs, _, term, trunc, info = env.step(np.zeros(2))
        done = term or trunc
        if first:
            assert info["reward/scuff"] == 0.0  # toe-off: the toe leaving the belt is no scuff
            first = False
        dt = env.unwrapped.dt  # the step's mean scuff force, from its impulse over every physics step
        assert info["reward/scuff"] == pytest.approx(weights.scuff * info["scuff_impulse"] / (dt * leg_weight))
        assert info["scuff_impulse"] <= info["scuff_force"] * dt + 1e-12
        terms.append(info["reward/scuff"])
    assert min(terms) < 0 and terms[-1] == 0.0  # scuffs cost; the heel-strike step is not one


def test_the_scalar_passive_moments_agree_with_the_array_ones():
    """The single env's fast path (compiled scalar arithmetic) against the NumPy arrays, over the
    range and past both bounds (inside the blend and beyond it), to a relative 1e-12
    (tests/agreement.py: NumPy's ``power`` and polynomial sums round differently per CPU)."""
    rng = np.random.default_rng(0)
    low, high = passive.RANGES[:, 0], passive.RANGES[:, 1]
    q = rng.uniform(low - 0.15, high + 0.15, (2000, 5))
    stiff, damping = passive.limit_moment(q)
    want = passive.elastic_moment(q) + stiff
    for row, moment, damp in zip(q, want, damping):
        got_moment, got_damping = passive.passive_scalar(row.tolist())
        assert_agree(got_moment, moment, err_msg="moment")
        assert_agree(got_damping, damp, err_msg="damping")
    assert (damping > 0).any() and (damping == passive.LIMIT_DAMPING).any()  # both parts of the blend were exercised


def test_the_ablations_do_not_set_the_bar_for_learned_policies():
    """The source's comparison cases drop a constraint of the task (the swivel bound, the ground):
    they are reported beside the baselines but are not what a shipped policy is measured against."""
    from gaitgym.policies import baseline_names, competing_baselines

    env_id = "gaitgym/PelvisSwingAssist-v0"
    assert {"optimal_unbounded", "optimal_no_ground"} <= set(baseline_names(env_id))
    competing = competing_baselines(env_id)
    assert [n for n in competing if not n.endswith("_tuned")] == ["zero", "ik_playback", "pd", "smc", "optimal", "optimal_informed"]
    assert not {n for n in competing if "unbounded" in n or "no_ground" in n}  # (nor a tuned ablation)
    assert competing_baselines("gaitgym/BionicAnkle-v0") == baseline_names("gaitgym/BionicAnkle-v0")


def test_the_findings_table_calls_a_finding_only_where_every_seed_agrees():
    """tools/pelvis_findings.py --starts: the best optima (lowest objective) compared seed by seed;
    a finding holds (or is reversed) only where every seed's difference has one sign and their mean
    is at least 1 mm, else there is no consistent difference."""
    import importlib.util
    from pathlib import Path

    path = Path(__file__).resolve().parents[1] / "tools" / "pelvis_findings.py"
    spec = importlib.util.spec_from_file_location("pelvis_findings", path)
    tool = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tool)
    base = {"optimal": [[30.0, 31.0], [90.0, 95.0]], "optimal_unbounded": [[20.0, 21.0], [80.0, 85.0]]}
    cases = {"holds": [[40.0, 45.0], [60.0, 70.0]], "reversed": [[25.0, 26.0], [99.0, 99.0]], "no consistent": [[33.0, 29.0], [90.0, 95.0]]}
    for verdict, no_ground in cases.items():
        errors = {**base, "optimal_no_ground": no_ground}
        runs = [{"swing": swing, "model": model, "variant": name, "hike": h, "objective": [1.0, 2.0][k],
                 "heel_error_mm": errors[name][k], "scuff_s": [0.0, 0.0]}
                for swing in (0.45, 0.60) for model, _ in tool.MODELS for name in errors for k, h in enumerate((0.0, 0.3))]  # fmt: skip
        text = tool.starts_table({"hikes": [0.0, 0.3], "seeds": [0, 1], "runs": runs})
        ground = [line for line in text.splitlines() if line.startswith("| 0.45 s | linearized | ground")][0]
        assert ground.rstrip(" |").endswith(verdict if verdict != "no consistent" else "no consistent difference"), ground
        swivel = [line for line in text.splitlines() if line.startswith("| 0.45 s | linearized | swivel")][0]
        assert swivel.endswith("| -10.0 [-10.0, -10.0] | holds |") and "4 of 4" in swivel


def test_a_solved_plan_is_kept_on_disk_as_plain_data_and_a_bad_file_is_solved_again(tmp_path, monkeypatch):
    """optimize_swing's disk cache: a plan goes out as arrays and JSON and comes back equal; a torn
    file, another key's file and a file that would need unpickling all load as no plan (solved
    again), and nothing is cached where the folder cannot be written."""
    import pickle

    from gaitgym.policies import swing_optimization as so

    monkeypatch.setenv("GAITGYM_CACHE_DIR", str(tmp_path))
    rng = np.random.default_rng(0)
    plan = so.SwingPlan(moments=rng.normal(size=(90, 2)), angles=rng.normal(size=(91, 7)), rates=rng.normal(size=(91, 7)), effort=2.3e4,
                        tilt_effort=1.2e4, final_position_error=0.027, final_joint_error=0.01, min_clearance=float("inf"),
                        peak_swivel=0.52, objective=5.19, success=True, message="Optimization terminated successfully",
                        iterations=42, options={"knots": 10, "starts": (0.0, 0.2, 0.4)})  # fmt: skip
    key = (SwingConfig(), (("knots", 10),))
    so._store(key, plan)
    loaded = so._load(key)
    for name in ("moments", "angles", "rates"):
        np.testing.assert_array_equal(getattr(loaded, name), getattr(plan, name))
    assert loaded.options == plan.options and loaded.min_clearance == plan.min_clearance and loaded.message == plan.message
    path = so._path(key)
    assert path.parent == tmp_path / "swing_plans" and so._load((SwingConfig(swing_duration=0.6), (("knots", 10),))) is None
    path.write_bytes(path.read_bytes()[:100])  # torn
    assert so._load(key) is None
    np.savez(path, scalars=np.array([pickle.dumps(plan)], dtype=object))  # would need unpickling
    assert so._load(key) is None
    other = so._path((SwingConfig(swing_duration=0.6), (("knots", 10),)))
    so._store((SwingConfig(swing_duration=0.6), (("knots", 10),)), plan)
    path.write_bytes(other.read_bytes())  # another key's plan under this key's name
    assert so._load(key) is None
    (tmp_path / "swing_plans").chmod(0o500)
    try:
        assert so.plan_cache() is None or os.geteuid() == 0  # (root writes anywhere)
    finally:
        (tmp_path / "swing_plans").chmod(0o700)
