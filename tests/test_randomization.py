"""Per-episode randomization and the shared sensing/actuation imperfections.

Draws are seeded and bit-for-bit reproducible, in single and batched envs alike; controllers keep
reading the nominal model; the imperfections change what the policy sees or what the actuators
do, never the reward's view of the true state.
"""

import pickle

import gymnasium as gym
import numpy as np
import pytest
from agreement import TRAJECTORY, assert_agree
from gymnasium.envs.registration import load_env_creator

from gaitgym.envs.core.batch import BatchedSimulation
from gaitgym.policies import make_policy

ANKLE, RIG, PELVIS, BIPED = "gaitgym/BionicAnkle-v0", "gaitgym/ProsthesisRig-v0", "gaitgym/PelvisSwingAssist-v0", "gaitgym/Biped-v0"

# one draw of every kind of field per env: task-level, model-level, shared imperfections
SUITES = {
    ANKLE: ({"n_cycles": 1}, {"robot_mass": [40, 100], "walking_speed": [0.8, 1.6], "slider_drive_mass": {"loguniform": [50, 150]},
                              "actuator_strength": {"normal": [1.0, 0.1]}, "action_latency": [0, 2],
                              "observation_noise.theta": [0, 0.01], "sensor_bias.foot_load": {"choice": [0, 5.0]}}),
    RIG: ({"n_cycles": 1}, {"belt_stiffness": [1.5e4, 3e4], "knee_extension_damping": [2000, 2776.6], "knee_extension_spring": [5, 15],
                            "walking_speed": [1.0, 1.4]}),
    PELVIS: ({}, {"swing_duration": {"choice": [0.45, 0.6]}, "treadmill_speed": [0.75, 1.75], "leg_mass_scale": [0.8, 1.2]}),
    BIPED: ({"n_steps": 4}, {"link_mass_scale": [0.9, 1.1], "friction": [0.6, 1.2], "observation_noise.joint_angles": [0, 0.005]}),
}  # fmt: skip


def draws(info) -> dict:
    return {k.split("/", 1)[1]: v for k, v in info.items() if k.startswith("randomized/")}


@pytest.mark.parametrize("env_id, field, low, high", [(ANKLE, "robot_mass", 40, 100), (RIG, "belt_stiffness", 1.5e4, 3e4)])
def test_draws_are_in_range_differ_and_follow_the_seed(env_id, field, low, high):
    env = gym.make(env_id, randomize={field: [low, high]})
    values = [env.reset(seed=s)[1][f"randomized/{field}"] for s in range(8)]
    assert all(low <= v <= high for v in values) and len(set(values)) == 8
    assert env.reset(seed=3)[1][f"randomized/{field}"] == values[3]
    assert getattr(env.unwrapped._episode_config, field) == values[3]  # the episode simulates the draw
    vec = gym.make_vec(env_id, num_envs=4, randomize={field: [low, high]})
    _, info = vec.reset(seed=0)
    assert len(set(info[f"randomized/{field}"].tolist())) == 4
    np.testing.assert_array_equal(info[f"randomized/{field}"], values[:4])  # env i of the vector is seed 0 + i


def test_the_draw_reaches_the_physics():
    """A heavier humanoid loads the ankle more; a scaled ballscrew inertia is the model's armature."""
    env = gym.make(ANKLE, randomize={"robot_mass": {"choice": [30, 120]}, "slider_drive_mass": [20, 30]})
    loads = {}
    for seed in range(6):
        _, info = env.reset(seed=seed)
        u = env.unwrapped
        assert u.model.dof_armature[u.model.joint("slider").dofadr[0]] == pytest.approx(info["randomized/slider_drive_mass"])
        peak = max(env.step(np.zeros(2))[4]["foot_load"] for _ in range(120))
        loads.setdefault(info["randomized/robot_mass"], []).append(peak)
    assert set(loads) == {30.0, 120.0}
    assert min(loads[120.0]) > 3 * max(loads[30.0])  # 4x the mass, 4x the stance load


def test_controllers_read_the_nominal_model():
    """Built before or after randomized resets, a classical controller's model is the nominal one."""
    env = gym.make(PELVIS, randomize={"leg_mass_scale": [1.5, 2.0]})
    before = make_policy("pd", env)
    inertia_before = before.dynamics({k: np.zeros((1, s.stop - s.start)) for k, s in env.unwrapped.observation_structure.items()})[0]
    for seed in range(3):
        env.reset(seed=seed)
    u = env.unwrapped
    thigh = u.model.body("thigh").id
    assert u.model.body_mass[thigh] > 1.4 * u.nominal_model.body_mass[thigh]  # the simulation's leg is heavier
    after = make_policy("pd", env)
    zero = {k: np.zeros((1, s.stop - s.start)) for k, s in u.observation_structure.items()}
    np.testing.assert_array_equal(after.dynamics(zero)[0], inertia_before)
    assert after.model.body_mass[thigh] == pytest.approx(9.54)
    ankle = gym.make(ANKLE, randomize={"slider_drive_mass": [10, 20]})
    smc = make_policy("smc", ankle)
    ankle.reset(seed=0)
    assert smc.dynamics.armature[3] == 100.0 and make_policy("smc", ankle).dynamics.armature[3] == 100.0


@pytest.mark.parametrize("stacked", [True, False], ids=["stacked", "per-simulation"])
@pytest.mark.parametrize("env_id", list(SUITES))
def test_batched_envs_equal_single_envs_under_randomization(env_id, stacked, monkeypatch):
    """Per-simulation draws, model fields and episode lengths: N batched = N single (within
    tests/agreement.py's trajectory tolerance; draws, episode ends and flags exactly), whether one
    stacked task runs every simulation (its kernels reading each one's constants) or each
    simulation's own task runs on its row (as for a task in NumPy)."""
    kwargs, randomize = SUITES[env_id]
    kw = {**kwargs, "randomize": randomize}
    n = 3
    env_class = load_env_creator(gym.spec(env_id).entry_point)
    if not stacked:
        monkeypatch.setattr(env_class.task_class, "stacked", lambda self, tasks: None)
    sim = BatchedSimulation(env_class, n, kw)
    singles = [gym.make(env_id, **kw) for _ in range(n)]
    obs = sim.reset(seeds=[5, 6, 7])
    for i, single in enumerate(singles):
        o, info = single.reset(seed=5 + i)
        assert_agree(obs[i], o)
        assert draws(info) == sim.draws[i]
    assert (sim._batched is not None) == stacked
    rng = np.random.default_rng(0)
    resets = 0
    for _ in range(max(s.unwrapped._episode_steps for s in singles) + 3):
        a = rng.uniform(-1, 1, (n,) + singles[0].action_space.shape)
        b_obs, b_reward, b_term, b_trunc, _, b_metrics, _ = sim.step(a)
        for i, single in enumerate(singles):
            o, r, term, trunc, info = single.step(a[i])
            assert_agree(b_obs[i], o, TRAJECTORY)
            assert_agree(b_reward[i], r, TRAJECTORY)
            assert (term, trunc) == (b_term[i], b_trunc[i])
            if term or trunc:
                resets += 1
                assert_agree(sim.reset([i])[0], single.reset()[0])
    assert resets >= n


def test_geometry_and_bad_forms_are_refused_with_what_is_allowed():
    with pytest.raises(ValueError, match="'platform_radius' cannot be drawn per episode.*randomizable: .*'robot_mass'"):
        gym.make(ANKLE, randomize={"platform_radius": [0.05, 0.07]})
    with pytest.raises(ValueError, match="'nonsense' is not a parameter"):
        gym.make(ANKLE, randomize={"nonsense": [0, 1]})
    with pytest.raises(ValueError, match=r"randomize\['robot_mass'\]: 400 is not a valid value.*out of range"):
        gym.make(ANKLE, randomize={"robot_mass": [40, 400]})
    with pytest.raises(ValueError, match="low 2 exceeds high 1"):
        gym.make(ANKLE, randomize={"robot_mass": [2, 1]})
    with pytest.raises(ValueError, match="must be \\[low, high\\] or one of"):
        gym.make(ANKLE, randomize={"robot_mass": {"beta": [1, 2]}})
    with pytest.raises(ValueError, match="swing_duration.*control_dt = 0.01 s must divide"):
        gym.make(PELVIS, randomize={"swing_duration": [0.45, 0.6]})  # uniform: not a multiple of the control period
    with pytest.raises(ValueError, match="no observation group 'angle'"):
        gym.make(ANKLE, observation_noise={"angle": 0.01})


def test_observation_noise_and_bias_change_what_the_policy_sees_not_the_reward():
    plain = gym.make(ANKLE, n_cycles=1)
    noisy = gym.make(ANKLE, n_cycles=1, observation_noise={"theta": 0.01}, sensor_bias={"foot_load": 3.0})
    o1, _ = plain.reset(seed=0)
    o2, _ = noisy.reset(seed=0)
    s = plain.unwrapped.observation_structure
    errors = []
    for _ in range(200):
        a = np.full(2, 0.1)
        p, r1, *_ = plain.step(a)
        q, r2, *_ = noisy.step(a)
        assert r1 == r2  # the reward reads the true state
        errors.append(q[s["theta"]] - p[s["theta"]])
        np.testing.assert_allclose(q[s["foot_load"]] - p[s["foot_load"]], 3.0, atol=1e-9)
        np.testing.assert_array_equal(q[s["theta_rate"]], p[s["theta_rate"]])
    assert np.std(errors) == pytest.approx(0.01, rel=0.15)


def test_action_latency_delays_the_actuators_by_whole_control_periods():
    env = gym.make(ANKLE, action_latency=2)
    env.reset(seed=0)
    u = env.unwrapped
    actions = [np.array([0.1 * k, -0.05 * k]) for k in range(1, 6)]
    applied = []
    for a in actions:
        env.step(a)
        applied.append(u.data.ctrl[u.task.ctrl_index].copy())
    np.testing.assert_array_equal(applied[0], 0.0)
    np.testing.assert_array_equal(applied[1], 0.0)
    np.testing.assert_allclose(applied[4], u.action_scale.to_physical(actions[2]))


def test_actuator_strength_scales_the_force():
    forces = {}
    for strength in (1.0, 0.5):
        env = gym.make(ANKLE, actuator_strength=strength)
        env.reset(seed=0)
        forces[strength] = env.step(np.array([0.4, 0.3]))[4]["arc_torque"]
    assert forces[0.5] == pytest.approx(0.5 * forces[1.0], rel=1e-9)


def test_a_randomized_env_pickles_mid_episode():
    env = gym.make(RIG, n_cycles=1, randomize={"belt_stiffness": [1.5e4, 3e4]}, observation_noise={"q": 1e-3}, action_latency=1)
    env.reset(seed=4)
    for _ in range(20):
        env.step(np.full(2, 0.2))
    copy = pickle.loads(pickle.dumps(env))
    for _ in range(20):
        a = np.full(2, -0.1)
        np.testing.assert_array_equal(env.step(a)[0], copy.step(a)[0])


def test_compass_walker_randomizes_its_slope():
    env = gym.make("gaitgym/CompassGait-v0", model="passive_slope", randomize={"gamma": [0.007, 0.011]})
    slopes = {env.reset(seed=s)[1]["randomized/gamma"] for s in range(4)}
    assert len(slopes) == 4 and env.unwrapped.params.gamma == pytest.approx(0.009)  # the published params stay nominal
    env.reset(seed=0)
    assert env.unwrapped.walker.p.gamma == pytest.approx(min(slopes, key=lambda g: abs(g - env.unwrapped.walker.p.gamma)))


def test_training_records_randomize_and_evaluation_accepts_it(tmp_path):
    from gaitgym.training.run_config import RunConfig, resolve

    cfg = resolve(ANKLE, "ppo", env_kwargs={"randomize": {"robot_mass": [40, 100]}, "action_latency": 1})
    assert cfg.env_config["randomize"] == {"robot_mass": [40.0, 100.0]} and cfg.env_config["action_latency"] == 1
    cfg.save(tmp_path / "config.yaml")
    back = RunConfig.load(tmp_path / "config.yaml")
    assert back.env_config == cfg.env_config
    env = gym.make(ANKLE, **back.env_kwargs)  # the recorded kwargs rebuild the env
    assert env.unwrapped.config.randomize == ((("robot_mass", "uniform", (40.0, 100.0))),)


def test_training_evaluations_score_the_same_randomized_episodes_each_time():
    """The best model is chosen by periodic evaluations; on randomized episodes each must score
    the same draws, or the best model is the luckiest draw (MetricEvalCallback reseeds)."""
    from stable_baselines3 import PPO
    from stable_baselines3.common.env_util import make_vec_env

    from gaitgym.training.callbacks import MetricEvalCallback

    kw = {"n_cycles": 1, "randomize": {"robot_mass": [40, 100], "walking_speed": [0.8, 1.6]}}
    from stable_baselines3.common.logger import configure

    model = PPO("MlpPolicy", make_vec_env(ANKLE, 1, env_kwargs=kw), n_steps=64, device="cpu", seed=0)
    model.set_logger(configure(None, []))
    for seed, same in ((100, True), (None, False)):
        callback = MetricEvalCallback(make_vec_env(ANKLE, 1, seed=100, env_kwargs=kw), eval_seed=seed, eval_freq=1, n_eval_episodes=2)
        callback.init_callback(model)
        scores = []
        for _ in range(2):
            callback.on_step()
            scores.append(callback.last_mean_reward)
        assert (scores[0] == scores[1]) is same, (seed, scores)


def test_huge_integers_and_non_string_keys_are_named_errors():
    """10**400 overflowed float() with a traceback in a config field and a randomize range; a
    randomize key that is not a field name raised AttributeError."""
    with pytest.raises(ValueError, match=r"AnkleConfig.robot_mass = 1000+ is out of range"):
        gym.make(ANKLE, robot_mass=10**400)
    with pytest.raises(ValueError, match=r"randomize\['robot_mass'\] must be finite numbers"):
        gym.make(ANKLE, randomize={"robot_mass": [40, 10**400]})
    with pytest.raises(ValueError, match="randomize: keys are field names \\(strings\\), got 1"):
        gym.make(ANKLE, randomize={1: [0, 1], "robot_mass": [40, 50]})


@pytest.mark.parametrize("env_id", [ANKLE, RIG, PELVIS, BIPED, "gaitgym/CompassGait-v0"])
def test_a_drawn_observation_group_that_does_not_exist_is_refused_at_construction(env_id):
    """``observation_noise.nogroup`` passed construction on all five envs and failed at the first
    reset, after a training run had made its folder."""
    for field in ("observation_noise", "sensor_bias"):
        with pytest.raises(ValueError, match=rf"randomize: '{field}.nogroup' names no observation group; groups: \["):
            gym.make(env_id, randomize={f"{field}.nogroup": [0, 0.1]})


@pytest.mark.parametrize("form", [{"normal": [0.5, 0.05]}, [0.4, 0.6], {"loguniform": [0.4, 0.6]}])
def test_a_continuous_draw_of_a_gridded_field_is_refused_at_construction(form):
    """A swing lasts whole control periods: a normal draw, or a uniform one whose ends and middle
    happen to be multiples of 0.01 s, passed construction and failed at a reset."""
    with pytest.raises(ValueError, match=r"randomize\['swing_duration'\]: .* is not a valid value.*must divide"):
        gym.make(PELVIS, randomize={"swing_duration": form})
    gym.make(PELVIS, randomize={"swing_duration": {"choice": [0.4, 0.6]}}).reset(seed=0)  # a grid of choices is fine
