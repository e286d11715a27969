"""gaitgym/ProsthesisRig-v0: analytic model vs MuJoCo, the paper's actuator identification
experiments in simulation, the treadmill, and the baselines in the air and landed."""

import gymnasium as gym
import mujoco
import numpy as np
import pytest
from scipy.signal import find_peaks

from gaitgym.assets import asset_path
from gaitgym.envs.prosthesis.model import RigModel, RigParameters
from gaitgym.policies import make_policy
from gaitgym.training.evaluate import run_episode

ID = "gaitgym/ProsthesisRig-v0"
G = 9.81


def rig_model():
    return mujoco.MjModel.from_xml_path(str(asset_path("prosthesis", "prosthesis_rig.xml")))


def test_parameters_are_the_papers_table_1():
    p = RigParameters.from_model(rig_model())
    assert (p.l2, p.l3, p.m1, p.m2, p.m3, p.c2, p.c3, p.i2z, p.i3z) == pytest.approx(
        (0.425, 0.527, 21.29, 8.57, 2.33, -0.339, 0.320, 0.435, 0.062)
    )
    assert (p.k1, p.k2, p.b_rotary, p.o_d, p.r_d) == pytest.approx((482, 15, 9.75, 0.029, 0.190))
    lead = 0.5 * 0.0254  # 0.5 in per revolution
    r = lead / (2 * np.pi)
    assert p.m0 == pytest.approx(2.59e-4 / r**2, rel=1e-3)  # J / r^2 of motor + screw
    assert p.friction == pytest.approx(0.2 / 0.0024, rel=1e-3)  # 0.2 N m static screw friction over gamma
    assert r / 0.84 == pytest.approx(0.0024, rel=0.01)  # the paper's gamma
    assert p.i2jm == pytest.approx(80**2 * 1.82e-4, rel=1e-3)


def test_inertia_bias_and_gravity_equal_mujoco():
    m = rig_model()
    d = mujoco.MjData(m)
    rig = RigModel.from_model(m)
    full = np.zeros((m.nv, m.nv))
    rng = np.random.default_rng(0)
    for _ in range(20):
        q = np.array([rng.uniform(-0.15, 0.15), rng.uniform(-2.4, -0.7), rng.uniform(-2.0, 0.0)])
        qd = rng.normal(size=3) * 3
        d.qpos[:] = 0
        d.qvel[:] = 0
        d.qpos[:3], d.qvel[:3] = q, qd
        mujoco.mj_forward(m, d)
        mujoco.mj_fullM(m, d, full)
        np.testing.assert_allclose(rig.inertia(q), full[:3, :3], rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(rig.bias(q, qd), d.qfrc_bias[:3], rtol=1e-10, atol=1e-10)
        d.qvel[:] = 0
        mujoco.mj_forward(m, d)
        np.testing.assert_allclose(rig.gravity(q), d.qfrc_bias[:3], rtol=1e-12, atol=1e-10)


def test_mujoco_mass_matrix_is_the_appendix_d_plus_the_drives_with_table_1():
    """M(q) = D(q) + diag(m0, i^2 Jm, 0), D from the appendix with Table 1's numbers (the stage
    output J_o counted once, inside I2z = 0.435: Sec. 4.4), against MuJoCo's mj_fullM."""
    m1, m2, m3, l2, a2, c3, i2z, i3z = 21.29, 8.57, 2.33, 0.425, 0.086, 0.320, 0.435, 0.062
    m0, i2jm = 2.59e-4 / (0.5 * 0.0254 / (2 * np.pi)) ** 2, 80**2 * 1.82e-4
    m = rig_model()
    d = mujoco.MjData(m)
    full = np.zeros((m.nv, m.nv))
    for q in ([0.0, -np.pi / 2, 0.0], [0.1, -1.2, -0.6], [-0.1, -2.2, -1.5]):
        q2, q3 = q[1], q[2]
        expected = np.array([
            [m1 + m2 + m3 + m0, m2 * a2 * np.cos(q2) + m3 * (l2 * np.cos(q2) + c3 * np.cos(q2 + q3)), m3 * c3 * np.cos(q2 + q3)],
            [0, i2z + m2 * a2**2 + i3z + m3 * (l2**2 + c3**2 + 2 * l2 * c3 * np.cos(q3)) + i2jm, i3z + m3 * (c3**2 + l2 * c3 * np.cos(q3))],
            [0, 0, i3z + m3 * c3**2],
        ])  # fmt: skip
        expected = np.triu(expected) + np.triu(expected, 1).T
        d.qpos[:] = 0
        d.qpos[:3] = q
        mujoco.mj_forward(m, d)
        mujoco.mj_fullM(m, d, full)
        np.testing.assert_allclose(full[:3, :3], expected, rtol=0.01, atol=1e-9)


def test_printed_d12_would_be_wrong():
    """The appendix's D12 drops m3 from the shank terms; MuJoCo confirms the restored form."""
    m = rig_model()
    rig = RigModel.from_model(m)
    p = rig.p
    q = np.array([0.0, -1.2, -0.6])
    printed = (p.c3 * np.cos(q[1] + q[2]) + p.l2 * np.cos(q[1])) + p.m2 * (p.c2 + p.l2) * np.cos(q[1])
    assert abs(rig.inertia(q)[0, 1] - printed) > 0.1 * abs(rig.inertia(q)[0, 1])


@pytest.mark.parametrize("q3,rate", [(0.0, -2.0), (-0.5, -1.0), (-1.0, 1.5), (-0.2, 3.0)])
def test_knee_damper_torque_equals_the_papers_b3(q3, rate):
    """The tendon damper produces B3 = -b_k o_d^2 r_d^2 cos^2(q3) q3' / l_d^2 with the switched b_k."""
    env = gym.make(ID).unwrapped
    m, d = env.model, env.data
    rig = env.rig
    d.qpos[:] = 0
    d.qvel[:] = 0
    d.qpos[1], d.qpos[2], d.qvel[2] = -np.pi / 2, q3, rate
    env.task.actuate(env._state, np.zeros(2), env._signals(0))
    mujoco.mj_forward(m, d)
    torque = d.qfrc_actuator[m.joint("knee").dofadr[0]]  # the damper is the only actuator on the knee
    assert torque == pytest.approx(rig.damper_torque(q3, rate), rel=1e-9)
    assert d.ten_length[0] == pytest.approx(rig.damper_length(q3), rel=1e-12)
    expected_b = 427.7 if rate < 0 else 2776.6
    assert rig.damper_coefficient(rate) == expected_b


def stage_alone(remove_thigh: bool):
    spec = mujoco.MjSpec.from_file(str(asset_path("prosthesis", "prosthesis_rig.xml")))
    if remove_thigh:
        spec.delete(spec.body("thigh_link"))  # the rotary stage without the prosthesis
    spec.option.gravity = [0, 0, -9.81]
    return spec


def test_rotary_stage_alone_shows_the_identified_g2():
    """G2(s) = omega / V = 1 / (0.1 s + 0.65): gain 1.538 rad/s per V, time constant 0.1538 s."""
    spec = stage_alone(remove_thigh=True)
    m = spec.compile()
    d = mujoco.MjData(m)
    m.jnt_range[m.joint("thigh").id] = [-1e3, 1e3]
    d.qpos[m.joint("thigh").qposadr[0]] = -np.pi / 2
    volts = 2.0
    d.ctrl[m.actuator("thigh_motor").id] = volts
    d.ctrl[m.actuator("hip_motor").id] = (21.29 * G + 83.33 + 1.0) / 482  # hold the carriage up
    dof = m.joint("thigh").dofadr[0]
    t, w = [], []
    for _ in range(int(1.5 / m.opt.timestep)):
        mujoco.mj_step(m, d)
        t.append(d.time)
        w.append(d.qvel[dof])
    t, w = np.array(t), np.array(w)
    gain = w[-1] / volts
    tau = t[np.argmin(abs(w - (1 - np.exp(-1)) * w[-1]))]
    assert gain == pytest.approx(1 / 0.65, rel=0.02)
    assert tau == pytest.approx(0.1 / 0.65, rel=0.02)


def test_vertical_stage_free_fall_follows_the_papers_equation():
    """(m + J/r^2) v' = m g - f with m = 21.3 kg (the stage alone, unpowered)."""
    spec = stage_alone(remove_thigh=True)
    m = spec.compile()
    d = mujoco.MjData(m)
    p = RigParameters.from_model(rig_model())
    slide = m.joint("hip_slide")
    d.qpos[slide.qposadr[0]] = 0.1
    v = []
    for _ in range(int(0.15 / m.opt.timestep)):
        mujoco.mj_step(m, d)
        v.append(d.qvel[slide.dofadr[0]])
    accel = -np.polyfit(np.arange(len(v)) * m.opt.timestep, v, 1)[0]
    mass = float(m.body_subtreemass[m.body("carriage").id])
    assert mass == pytest.approx(21.29, rel=1e-3)
    expected = (mass * G - p.friction) / (mass + p.m0)  # (the 1 N s/m viscous term is negligible)
    assert accel == pytest.approx(expected, rel=0.01)


def test_belt_deck_has_the_configured_stiffness_and_moves_at_belt_speed():
    env = gym.make(ID, belt_stiffness=5e4, belt_speed=1.1, contact=False).unwrapped  # unloaded belt
    m = env.model
    deck = m.joint("belt_deck")
    assert m.jnt_stiffness[deck.id] == 5e4
    env.reset(seed=0)
    for _ in range(100):
        env.step(np.zeros(2))
    assert env.data.qvel[m.joint("belt").dofadr[0]] == pytest.approx(-1.1, rel=1e-3)


@pytest.fixture(scope="module")
def runs():
    out = {}
    for contact in (False, True):
        env = gym.make(ID, contact=contact)
        for name in ("zero", "pd", "ik_playback", "smc"):
            out[contact, name] = run_episode(env, make_policy(name, env), 0, record=True)
    return out


def test_smc_tracks_in_the_air(runs):
    m, trace = runs[False, "smc"]
    assert m["rmse_hip"] < 1.0 and m["rmse_thigh"] < 0.5  # mm, deg
    assert 0 <= m["min_knee_flexion"] + 1 and m["max_knee_flexion"] < 65  # knee within 0-65 deg (1 deg of stop compliance)
    assert m["max_knee_flexion"] > 30  # the passive knee swings
    assert m["peak_grf"] < 1.0  # never touches the belt
    assert np.mean(np.abs(trace["hip_voltage"]) >= 7.99) == 0 and np.mean(np.abs(trace["thigh_voltage"]) >= 9.99) < 0.05
    assert runs[False, "smc"][0]["rmse_hip"] < runs[False, "pd"][0]["rmse_hip"]


def stance_samples(trace, env, cycle):
    """Phase of every step, and the masks of one gait cycle and of its stance (phase < 0.6)."""
    f = env.unwrapped.task.stride_frequency
    t = trace["time"][1:]
    phase = np.mod(t * f, 1.0)
    window = (t > cycle / f) & (t < (cycle + 1) / f)
    return phase, window, window & (phase < 0.6)


def test_landed_smc_loads_the_belt_with_a_double_peak_near_the_target(runs):
    """Sec. 6: landed on the treadmill, SMC keeps tracking within the amplifier limits and the belt
    force shows two peaks near the 450 N target; the foot lands at heel strike and moves with the belt."""
    m, trace = runs[True, "smc"]
    env = gym.make(ID)
    force = trace["vertical_grf"]
    for cycle in (1, 2):  # steady cycles
        phase, window, stance = stance_samples(trace, env, cycle)
        on_belt = phase[stance][force[stance] > 5.0]
        assert on_belt.min() < 0.03 and 0.4 < on_belt.max() < 0.55  # heel strike to push-off
        assert force[window & (phase > 0.6) & (phase < 0.985)].max() < 20  # the foot clears the belt until heel strike
        peaks, _ = find_peaks(force[stance], prominence=20.0)
        assert len(peaks) == 2, peaks  # loading and push-off peaks with a midstance dip
        assert np.all(np.abs(force[stance][peaks] - 450) < 0.1 * 450)
        assert phase[stance][peaks[0]] < 0.25 < phase[stance][peaks[1]] < 0.45
        dip = force[stance][peaks[0] : peaks[1]].min()
        assert dip < 0.9 * force[stance][peaks].min()
    loaded = force > 100
    assert not trace["saturated"][loaded].any()  # no amplifier at its rail while the belt is loaded
    assert m["saturated_share"] < 5 and m["peak_hip_voltage"] < 8  # %: brief thigh rail at the knee's terminal impact
    held = loaded & np.roll(loaded, 1)  # after the touchdown step (its impact may slide the foot briefly)
    assert np.abs(trace["foot_slip"][held]).max() < 0.05  # m/s: the loaded foot moves with the belt
    knee = np.rad2deg(trace["knee_flexion"])
    assert knee.min() > -1 and knee.max() < 65
    assert m["rmse_hip"] < 1.0 and m["rmse_thigh"] < 0.5  # mm, deg


def test_the_foot_belt_contact_force_and_where_the_point_foot_lifts_off():
    """``contact_force`` is the normal force of the foot's contacts on the belt (against
    ``mj_contactForce`` at every step), never negative, while the deck's support force rebounds to
    about -40 N after lift-off.  The foot leaves the belt at ~48 % of the cycle, not the normative
    62 % toe-off: the no-slip stance of a point foot on the prescribed hip height and thigh angle
    leaves it at 50.8 % from the kinematics alone (31 mm above the belt at 55 %, 122 mm at 60 %:
    an able-bodied foot stays down by rolling over its toe), so no controller of this rig moves it."""
    env = gym.make(ID)
    u = env.unwrapped
    policy = make_policy("smc", env)
    policy.reset(0)
    obs, _ = env.reset(seed=0)
    belt, force6 = u.model.geom("belt_surface").id, np.zeros(6)
    contact, deck, phases = [], [], []
    for _ in range(u.task.episode_steps):
        obs, _, _, truncated, info = env.step(policy.predict(obs)[0])
        mujoco.mj_forward(u.model, u.data)  # the contacts of the state the sensors describe
        total = 0.0
        for i in range(u.data.ncon):
            if belt in (u.data.contact[i].geom1, u.data.contact[i].geom2):
                mujoco.mj_contactForce(u.model, u.data, i, force6)
                total += force6[0]
        assert info["contact_force"] >= 0.0
        contact.append((info["contact_force"], u.data.sensordata[u.model.sensor("belt_normal_force").adr[0]], total))
        deck.append(info["vertical_grf"])
        phases.append(info["gait_phase"])
        if truncated:
            break
    contact, deck, phases = np.array(contact), np.array(deck), np.array(phases)
    off = contact[:, 0] < 1.0
    assert deck[off].min() < -20.0  # the deck rebounds below zero; the contact cannot pull
    recomputed = np.abs(contact[:, 1] - contact[:, 2])  # the touch sensor against the contacts at the same state
    assert np.median(recomputed) < 1e-6 * contact[:, 2].max()
    task = u.task
    assert task._path_window[1] == pytest.approx(0.508, abs=0.005)  # the no-slip stance's kinematic exit
    touching = ~off
    leaves = phases[1:][touching[:-1] & ~touching[1:]]
    assert len(leaves) >= 2 and np.all(np.abs(leaves - 0.48) < 0.03)
    assert np.all(leaves < task.stance_fraction - 0.1)  # 62 % toe-off is out of reach of a point foot
    m, _ = run_episode(env, policy, 0)
    assert 45.0 < m["lift_off_phase"] < 51.0 and 430.0 < m["peak_contact_force"] < m["peak_grf"] + 1e-9


def test_stance_knee_follows_the_no_slip_geometry(runs):
    """While the belt is loaded the passive knee takes the angle that the stage and the belt leave
    it (RigModel.no_slip_knee along the reference): a stance flexion wave of about 12 deg."""
    _, trace = runs[True, "smc"]
    env = gym.make(ID)
    task = env.unwrapped.task
    t = trace["time"][1:]
    phase = np.mod(t * task.stride_frequency, 1.0)
    loaded = (trace["vertical_grf"] > 100) & (t > 1 / task.stride_frequency) & (phase < task.stance_fraction)
    path_phase = np.linspace(0.0, task.stance_fraction, 500)
    q2 = task.joint_reference(path_phase)[:, 1]
    flexion, _ = task.stance_path(path_phase, q2, task.belt_speed)
    predicted = np.interp(phase[loaded], path_phase, flexion)
    error = np.rad2deg(trace["knee_flexion"][loaded] - predicted)
    assert np.sqrt(np.mean(error**2)) < 2.5 and np.abs(error).max() < 5  # deg: the 2 cm foot sphere rolls
    early = loaded & (phase < 0.3)  # the loading-response flexion MuJoCo's knee shows (able-bodied: 15-20 deg)
    assert 10 < np.rad2deg(trace["knee_flexion"][early].max()) < 16


def test_belt_slower_than_the_compatible_speed_locks_the_knee_and_fights_the_thigh():
    """Below the default belt speed the no-slip stance would need a hyperextended knee: the knee
    locks at its stop, the belt overpowers the rotary stage and the thigh voltage saturates."""
    env = gym.make(ID)
    slow = gym.make(ID, belt_speed=env.unwrapped.task.belt_speed - 0.15)
    m, trace = run_episode(slow, make_policy("smc", slow), 0, record=True)
    loaded = trace["vertical_grf"] > 100
    assert trace["saturated"][loaded].mean() > 0.3
    assert m["rmse_thigh"] > 1.5  # deg, against < 0.5 at the compatible speed


@pytest.mark.parametrize(
    "knee",
    [dict(knee_flexion_damping=2776.6, knee_extension_damping=427.7), dict(knee_extension_spring=0.0)],
    ids=["stiff_flexion", "no_extension_spring"],
)
def test_other_knee_settings_scuff_the_belt_in_swing(knee):
    """The damper assignment and the extension-assist spring (envs/prosthesis/model.py): with stiff
    flexion or without the spring the knee extends too late and the foot hits the belt in swing."""
    env = gym.make(ID, **knee)
    _, trace = run_episode(env, make_policy("smc", env), 0, record=True)
    swing = [stance_samples(trace, env, c) for c in (1, 2)]
    scuff = max(trace["vertical_grf"][w & (p > 0.6) & (p < 0.95)].max() for p, w, _ in swing)
    assert scuff > 100  # N, against < 20 with the defaults


def test_no_slip_knee_puts_the_mujoco_foot_where_asked():
    env = gym.make(ID).unwrapped
    m, d = env.model, env.data
    q2 = np.array([-1.2, -1.5, -1.8])
    foot_x = np.array([0.25, 0.05, -0.26])
    q3 = env.rig.no_slip_knee(q2, foot_x, env.task.foot_offset)
    assert np.all((q3 <= 0) & (q3 > -2.1))  # flexed, inside the joint range
    hip_x = d.xpos[m.body("carriage").id][0]
    for a, b, x in zip(q2, q3, foot_x):
        d.qpos[:3] = 0.0, a, b
        mujoco.mj_kinematics(m, d)
        tip = d.site("foot_tip").xpos
        assert tip[0] - hip_x == pytest.approx(x, abs=1e-9)
        assert tip[2] < d.xpos[m.body("shank").id][2]  # the branch with the foot below the knee
        sphere = d.geom("foot_blade")
        sole = sphere.xpos[2] - m.geom("foot_blade").size[0]
        assert env.task.sole_height(np.array([0.0, a, b])) + d.xpos[m.body("carriage").id][2] == pytest.approx(sole, abs=1e-9)
    assert np.isnan(env.rig.no_slip_knee(-1.5, 2.0))  # out of reach


def test_zero_voltage_lets_the_robot_sag(runs):
    m, _ = runs[False, "zero"]
    assert m["rmse_hip"] > 50  # the carriage falls through its friction


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_landed_episode_starts_with_the_foot_resting_on_the_belt(seed):
    """The deck starts under the (noisy) foot, carrying it: no start-up impact or bounce."""
    env = gym.make(ID)
    policy = make_policy("smc", env)
    obs, _ = env.reset(seed=seed)
    forces = []
    for _ in range(5):
        obs, *_, info = env.step(policy.predict(obs)[0])
        forces.append(info["vertical_grf"])
    assert 100 < min(forces) and max(forces) < 450  # N: loading towards the stance peak, no spike


def test_a_landing_deeper_than_the_stage_travel_is_refused():
    with pytest.raises(ValueError, match=r"mm of belt deflection .* at most .* mm fits"):
        gym.make(ID, belt_stiffness=1.2e4)
