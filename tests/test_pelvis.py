"""gaitgym/PelvisSwingAssist-v0: passive leg moments, model geometry, prescribed stance hip, baselines."""

import gymnasium as gym
import mujoco
import numpy as np
import pytest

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
    # stepping applies them at every physics step: after a step the applied moments are those of
    # the last physics step's angles, within the angle change of one 1 ms step (< 1 N m here)
    env.reset(seed=0)
    env.step(np.zeros(2))
    q = u.data.qpos[leg_q]
    assert np.all(u.data.qfrc_applied[u.task.leg_v] != 0)
    np.testing.assert_allclose(u.data.qfrc_applied[u.task.leg_v], passive.elastic_moment(q) + passive.limit_moment(q)[0], atol=1.0)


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
    np.testing.assert_allclose(pos("thigh") - pos("stance_hip"), [0, -0.3, 0], atol=1e-12)
    assert pos("shank", hip_flexion=0.3)[0] > base[0] + 0.1
    assert pos("shank", hip_adduction=0.3)[1] > base[1] + 0.1
    assert pos("foot", knee_flexion=0.5)[0] < pos("foot")[0] - 0.2
    assert pos("toe", ankle_dorsiflexion=0.3)[2] > pos("toe")[2] + 0.04
    assert pos("thigh", pelvis_tilt=0.1)[2] < pos("thigh")[2] - 0.02
    assert pos("thigh", pelvis_swivel=0.1)[0] > pos("thigh")[0] + 0.02
    np.testing.assert_allclose(m.body_mass[1:].sum(), 46.05 + 9.54 + 3.56 + 1.44)
    trunk = m.body("upper_trunk")
    np.testing.assert_allclose(m.body_ipos[trunk.id], [-0.001, -0.15, 0.36])  # 0.36 m above the pelvis centre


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
    # the belt is under the lower of the toe at toe-off and the heel at heel strike
    toe_clearance = obs[s["foot_clearance"]][0]
    heel_clearance = t.heel_target[2] - t.belt_height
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
    weight = u.model.body_mass.sum() * 9.81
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
def run(env, policy):
    obs, _ = env.reset(seed=0)
    peak = 0.0
    while True:
        a, _ = policy.predict(obs)
        obs, _, term, trunc, info = env.step(a)
        s = env.unwrapped.observation_structure
        peak = max(peak, np.abs(obs[s["q"]][:2] - obs[s["reference"]][:2]).max())
        if term or trunc:
            return info, peak


def test_pd_tracks_the_pelvis_references(env):
    from gaitgym.policies.pelvis import PelvisPD

    info, peak = run(env, PelvisPD(env))
    assert peak < np.radians(2.0)
    assert not info["sim_unstable"]


def test_optimal_swing_reaches_heel_strike_within_the_bounds(env):
    from gaitgym.policies.swing_optimization import optimize_swing

    plan = optimize_swing(env.unwrapped.config)
    assert plan.final_position_error < 0.02  # m
    assert np.degrees(plan.final_joint_error) < 5.0
    assert plan.peak_swivel <= np.radians(30.0) + 1e-3
    assert plan.min_clearance > 0.0  # no mid-swing collision with the ground constraint
    # replayed through the env with light feedback it does as well
    from gaitgym.policies.pelvis import OptimalSwing

    info, _ = run(env, OptimalSwing(env))
    assert info["position_error"] < 0.03


@pytest.mark.slow
def test_optimal_swing_reproduces_the_source_findings():
    """At the source's 0.60 s swing: effort dominated by the stance-hip tilt (abduction against
    gravity), a mid-swing collision only when the ground is neglected; a binding swivel bound
    raises the final position error (ours binds at 10 deg: the unbounded optimum peaks near 23)."""
    from gaitgym.policies.swing_optimization import optimize_swing

    slow = SwingConfig(swing_duration=0.6)
    plan = optimize_swing(slow)
    assert plan.tilt_effort / plan.effort > 0.7
    assert plan.min_clearance > -1e-3
    assert optimize_swing(slow, ground=False).min_clearance < -0.02
    tight = SwingConfig(swivel_bound=10.0)
    bounded, free = optimize_swing(tight), optimize_swing(tight, swivel_bounded=False)
    assert bounded.peak_swivel <= np.radians(10.0) + 1e-3 < free.peak_swivel
    assert bounded.final_position_error > free.final_position_error + 0.01
