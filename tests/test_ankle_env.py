"""gaitgym/BionicAnkle-v0: load, reference, observations and the baselines' tracking under load."""

import gymnasium as gym
import mujoco
import numpy as np
import pytest

from gaitgym.envs.ankle.reference import PHASE_SHIFT, ankle_reference
from gaitgym.envs.core.normative import normative_gait
from gaitgym.policies import make_policy
from gaitgym.training.evaluate import run_episode

ID = "gaitgym/BionicAnkle-v0"
G = 9.81


@pytest.fixture(scope="module")
def baseline_metrics():
    env = gym.make(ID)
    return {name: run_episode(env, make_policy(name, env), seed=0)[0] for name in ("zero", "ik_playback", "pd", "smc", "computed_torque")}


@pytest.mark.parametrize("name", ["ik_playback", "pd", "smc", "computed_torque"])
def test_baseline_tracks_under_load_below_one_degree(baseline_metrics, name):
    m = baseline_metrics[name]
    assert m["rmse_theta_x"] < 1.0 and m["rmse_theta_y"] < 1.0, m
    assert m["peak_arc_torque"] < 40 and m["peak_slider_force"] < 2500, "actuator saturated"
    # the stance load makes the slider carry the ankle moment: ~ (COP lever / r) x peak GRF
    assert 600 < m["peak_slider_force"] < 1500
    assert m["unstable"] == 0


@pytest.mark.parametrize("name", ["smc", "computed_torque"])
def test_model_based_control_beats_zero_action_widely(baseline_metrics, name):
    zero, m = baseline_metrics["zero"], baseline_metrics[name]
    assert zero["rmse_theta_x"] > 10 and zero["rmse_theta_y"] > 10  # the loaded plate collapses to its stops
    assert m["rmse_theta_x"] < zero["rmse_theta_x"] / 100 and m["rmse_theta_y"] < zero["rmse_theta_y"] / 100


def test_loop_stays_closed_under_load(baseline_metrics):
    for name in ("ik_playback", "pd", "smc", "computed_torque"):
        assert baseline_metrics[name]["max_loop_residual"] < 0.2  # mm, with ~900 N in the rod


def test_stance_load_follows_the_normative_grf():
    env = gym.make(ID, robot_mass=60.0).unwrapped
    phase = np.linspace(0, 1, 1000, endpoint=False)
    force, cop = env.foot_load(phase)
    stance = phase < normative_gait().stance_fraction
    assert force.max() == pytest.approx(1.03 * 60 * G, rel=0.01)  # double-hump peak ~1.03 body weights
    assert np.all(force[~stance] == 0) and np.all(force >= 0)
    heel, toe = env.foot_load.heel_x, env.foot_load.toe_x
    x = cop[stance, 0]
    assert x[0] == pytest.approx(heel) and np.all(np.diff(x) < 0) and x[-1] > toe  # heel -> toe
    assert np.all(cop[:, 2] == env.foot_load.sole_z)
    no_load = gym.make(ID, robot_mass=0.0).unwrapped
    assert np.all(no_load.foot_load(phase)[0] == 0)


def test_applied_wrench_is_the_grf_at_the_centre_of_pressure():
    env = gym.make(ID, reset_noise_scale=0.05).unwrapped
    env.reset(seed=1)
    m, d = env.model, env.data
    plate = m.body("foot_plate").id
    for _ in range(60):  # into stance, plate tilted
        env.step(np.zeros(2))
    force, cop = env.foot_load(env.phase)
    env.task.actuate(env._state, np.zeros(2), env._signals(env._step_index))
    mujoco.mj_kinematics(m, d)
    world = d.xmat[plate].reshape(3, 3) @ cop + d.xpos[plate]  # COP on the sole, by MuJoCo's kinematics
    np.testing.assert_allclose(d.xfrc_applied[plate, :3], [0, 0, force])
    np.testing.assert_allclose(d.xfrc_applied[plate, 3:], np.cross(world - d.xipos[plate], [0, 0, force]), atol=1e-9)
    assert force > 100


def test_reference_observation_and_preview():
    env = gym.make(ID, reset_noise_scale=0.0, preview_times=(0.05, 0.2))
    u = env.unwrapped
    obs, _ = env.reset(seed=0)
    ref = ankle_reference()
    for _ in range(37):
        obs, *_ = env.step(np.zeros(2))
    o = {k: obs[s] for k, s in u.observation_structure.items()}
    phase = 37 * u.dt * u.stride_frequency
    np.testing.assert_allclose(o["reference"], ref(phase), atol=1e-12)
    np.testing.assert_allclose(o["reference_rate"], ref.evaluate(phase, 1) * u.stride_frequency, atol=1e-10)
    np.testing.assert_allclose(
        o["reference_preview"], np.concatenate([ref(phase + 0.05 * u.stride_frequency), ref(phase + 0.2 * u.stride_frequency)])
    )
    np.testing.assert_allclose(o["phase"], [np.sin(2 * np.pi * phase), np.cos(2 * np.pi * phase)], atol=1e-12)
    np.testing.assert_allclose(o["theta"], u.data.qpos[:2])


def test_noise_free_start_is_on_the_reference_with_closed_loop():
    env = gym.make(ID, reset_noise_scale=0.0)
    obs, info = env.reset(seed=0)
    u = env.unwrapped
    np.testing.assert_allclose(obs[u.observation_structure["theta"]], ankle_reference()(0.0), atol=1e-15)
    assert info["loop_residual"] < 1e-12
    _, _, _, _, info = env.step(env.action_space.sample() * 0)
    assert info["reward/tracking"] > 0.99


def test_walking_speed_sets_cadence_and_episode_length():
    env = gym.make(ID, walking_speed=1.4, n_cycles=2).unwrapped
    f = normative_gait().stride_frequency(1.4)
    assert env.stride_frequency == pytest.approx(f)
    assert env.episode_duration == pytest.approx(2 / f)
    env.reset(seed=0)
    steps, done = 0, False
    while not done:
        _, _, terminated, truncated, _ = env.step(np.zeros(2))
        done, steps = terminated or truncated, steps + 1
    assert steps == round(2 / f / env.dt)


def test_reference_phase_aligns_with_normative_ankle():
    """The source's series has no time origin: PHASE_SHIFT maximizes its correlation with the
    normative dorsiflexion curve, and that correlation is high with positive sign."""
    phase = np.linspace(0, 1, 500, endpoint=False)
    normative = normative_gait().angles(phase)[:, normative_gait().angles.index("ankle_dorsiflexion")]
    ref = ankle_reference().select(["theta_y"])
    shifts = np.linspace(-0.5, 0.5, 1001)
    corr = [np.corrcoef(ref(phase + s)[:, 0], normative)[0, 1] for s in shifts]
    assert abs(shifts[int(np.argmax(corr))]) < 0.01
    assert max(corr) > 0.8
    assert 0 <= PHASE_SHIFT < 1
