"""Contract tests every registered env must pass (DESIGN.md, "Tests")."""

import pickle

import gymnasium as gym
import mujoco
import numpy as np
import pytest
from agreement import assert_agree
from gymnasium.utils.env_checker import check_env as gym_check_env
from stable_baselines3.common.env_checker import check_env as sb3_check_env

from gaitgym.envs import ALL_ENV_IDS

IDS = pytest.mark.parametrize("env_id", ALL_ENV_IDS)
# MuJoCo-based envs (the compass walker is analytic): model, data and keyframe checks
MUJOCO = pytest.mark.parametrize("env_id", [i for i in ALL_ENV_IDS if hasattr(gym.make(i).unwrapped, "model")])


def rollout(env, seed, steps=60, actions_seed=123):
    rng = np.random.default_rng(actions_seed)
    obs, _ = env.reset(seed=seed)
    out = [obs]
    rewards = []
    for _ in range(steps):
        obs, r, term, trunc, _ = env.step(rng.uniform(-1, 1, env.action_space.shape))
        out.append(obs)
        rewards.append(r)
        if term or trunc:
            obs, _ = env.reset()
    return np.array(out), np.array(rewards)


@IDS
def test_gymnasium_env_checker(env_id):
    env = gym.make(env_id)
    gym_check_env(env.unwrapped, skip_render_check=True)


@IDS
def test_sb3_env_checker(env_id):
    sb3_check_env(gym.make(env_id), warn=True)


@IDS
def test_registered_both_ways(env_id):
    assert gym.make(f"gaitgym:{env_id}").unwrapped.__class__ is gym.make(env_id).unwrapped.__class__


@IDS
def test_seeded_rollouts_are_identical(env_id):
    a, ra = rollout(gym.make(env_id), seed=7)
    b, rb = rollout(gym.make(env_id), seed=7)
    c, _ = rollout(gym.make(env_id), seed=8)
    np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(ra, rb)
    assert not np.array_equal(a, c), "a different seed must give a different start"


def advance(env, actions) -> None:
    """Step through ``actions``, starting a new (seeded) episode where one ends: a biped stepped at
    random falls within a few steps, and an ended episode refuses further steps."""
    for k, a in enumerate(actions):
        _, _, terminated, truncated, _ = env.step(a)
        if terminated or truncated:
            env.reset(seed=1000 + k)


@IDS
def test_pickle_round_trip_continues_identically(env_id):
    env = gym.make(env_id)
    env.reset(seed=3)
    advance(env, [env.action_space.sample() for _ in range(5)])
    clone = pickle.loads(pickle.dumps(env))
    action = np.full(env.action_space.shape, 0.3)
    for k in range(10):
        o1, r1, terminated, truncated, _ = env.step(action)
        o2, r2, *_ = clone.step(action)
        np.testing.assert_array_equal(o1, o2)
        assert r1 == r2
        if terminated or truncated:
            np.testing.assert_array_equal(env.reset(seed=k)[0], clone.reset(seed=k)[0])


@IDS
def test_reward_is_sum_of_reported_terms(env_id):
    env = gym.make(env_id)
    u = env.unwrapped
    env.reset(seed=0)
    for k in range(30):
        _, reward, terminated, truncated, info = env.step(env.action_space.sample())
        terms = {k: v for k, v in info.items() if k.startswith("reward/")}
        assert set(terms) == {f"reward/{t}" for t in u.reward_terms}
        assert reward == pytest.approx(sum(terms.values()), abs=1e-12)
        if terminated or truncated:
            env.reset(seed=k)


@MUJOCO
def test_noise_free_reset_gives_nominal_state(env_id):
    env = gym.make(env_id, reset_noise_scale=0.0)
    u = env.unwrapped
    env.reset(seed=0)
    qpos, qvel = u.nominal_state()
    np.testing.assert_array_equal(u.data.qpos, qpos)
    np.testing.assert_array_equal(u.data.qvel, qvel)
    env.reset(seed=99)
    np.testing.assert_array_equal(u.data.qpos, qpos)


@IDS
def test_observations_finite_and_varying(env_id):
    obs, _ = rollout(gym.make(env_id), seed=0, steps=80)
    assert np.all(np.isfinite(obs))
    assert np.all(obs.std(axis=0) > 0) or _constant_columns_are_documented(gym.make(env_id), obs)


def _constant_columns_are_documented(env, obs):
    constant = np.flatnonzero(obs.std(axis=0) == 0)
    names = {i: n for n, s in env.unwrapped.observation_structure.items() for i in range(*s.indices(obs.shape[1]))}
    pytest.fail(f"observation entries never change over 80 random steps: {[names[i] for i in constant]}")


@IDS
def test_structures_cover_the_vectors(env_id):
    u = gym.make(env_id).unwrapped
    covered = sorted(i for s in u.observation_structure.values() for i in range(*s.indices(u.observation_space.shape[0])))
    assert covered == list(range(u.observation_space.shape[0]))
    covered = sorted(i for s in u.action_structure.values() for i in range(*s.indices(u.action_space.shape[0])))
    assert covered == list(range(u.action_space.shape[0]))
    assert np.all(u.action_space.low == -1) and np.all(u.action_space.high == 1)
    if hasattr(u, "model"):
        ids = [u.model.actuator(n).id for n in u.action_scale.names]
        np.testing.assert_allclose(u.action_scale.to_physical(u.action_space.high), u.model.actuator_ctrlrange[ids, 1])


@MUJOCO
def test_every_model_element_is_named(env_id):
    m = gym.make(env_id).unwrapped.model
    for kind, count in (("body", m.nbody), ("joint", m.njnt), ("geom", m.ngeom), ("actuator", m.nu),
                        ("site", m.nsite), ("sensor", m.nsensor), ("equality", m.neq)):  # fmt: skip
        for i in range(1 if kind == "body" else 0, count):
            assert getattr(m, kind)(i).name, f"{kind} {i} has no name"


@IDS
def test_bad_kwargs_are_refused_clearly(env_id):
    with pytest.raises(ValueError, match="no parameter 'not_a_parameter'.*allowed"):
        gym.make(env_id, not_a_parameter=1)
    with pytest.raises(ValueError, match="control_dt.*out of range|control_dt.*multiple"):
        gym.make(env_id, control_dt=-1.0)
    if hasattr(gym.make(env_id).unwrapped, "model"):
        with pytest.raises(ValueError, match="control_dt.*integer multiple"):
            gym.make(env_id, control_dt=0.0123457)
    with pytest.raises(ValueError, match="reset_noise_scale must be"):
        gym.make(env_id, reset_noise_scale="big")
    with pytest.raises(ValueError, match="no parameter 'bogus'"):
        gym.make(env_id, reward_weights={"bogus": 1.0})


@IDS
def test_bad_actions_are_refused_clearly(env_id):
    env = gym.make(env_id)
    env.reset(seed=0)
    n = env.action_space.shape[0]
    with pytest.raises(ValueError, match=r"action must have shape"):
        env.step(np.zeros(n + 1))
    with pytest.raises(ValueError, match="action must be finite"):
        env.step(np.full(n, np.nan))
    with pytest.raises(ValueError, match="action must be finite"):
        env.step(np.full(n, np.inf))
    # not real numbers: complex (a cast would drop the imaginary part), booleans, strings, objects
    for bad in (np.full(n, 0.1 + 1j), np.ones(n, dtype=bool), ["0.1"] * n, [None] * n):
        with pytest.raises(ValueError, match=f"action must be an array of {n} real numbers"):
            env.step(bad)
    env.step(np.zeros(n, dtype=np.int64))  # integers are numbers


@MUJOCO
def test_divergence_ends_episode_cleanly(env_id):
    env = gym.make(env_id)
    u = env.unwrapped
    obs, _ = env.reset(seed=0)
    u.data.qvel[:] = 1e12  # MuJoCo flags this as a bad state and resets the data
    obs2, reward, terminated, truncated, info = env.step(np.zeros(env.action_space.shape))
    assert info["sim_unstable"] is True and truncated and not terminated
    assert np.all(np.isfinite(obs2)) and np.isfinite(reward)
    assert u.data.warning[mujoco.mjtWarning.mjWARN_BADQVEL].number > 0


@IDS
def test_config_is_frozen_and_pickles(env_id):
    u = gym.make(env_id).unwrapped
    cfg = pickle.loads(pickle.dumps(u.config))
    assert cfg == u.config
    with pytest.raises(AttributeError):
        u.config.control_dt = 1.0


@MUJOCO
def test_evaluate_is_reward_and_metrics(env_id):
    """A task's ``evaluate`` gives what ``reward`` and ``metrics`` give called alone, for one env
    (floats) and for a batch of two (arrays): separate code paths (kernels, or NumPy on rows and on
    arrays), so within tests/agreement.py's tolerance."""
    env = gym.make(env_id).unwrapped
    env.reset(seed=4)
    rng = np.random.default_rng(0)
    advance(env, rng.uniform(-1, 1, (15,) + env.action_space.shape))
    task, state = env._task, env._state
    a, b = rng.uniform(-1, 1, (2,) + env.action_space.shape)
    signals = env._signals(env._step_index)
    obs = task.observe(state, signals, a)
    terms, metrics = task.evaluate(obs, a, b, signals, state)
    assert_agree(terms, task.reward(obs, a, b, signals, state))
    assert metrics.keys() == task.metrics(obs, state).keys()
    for key, value in task.metrics(obs, state).items():
        assert np.shape(metrics[key]) == (), key
        assert_agree(float(metrics[key]), float(value), err_msg=key)
    two = {name: np.stack([np.asarray(v)] * 2) for name, v in state.items()}
    batch_terms, batch_metrics = task.evaluate(np.stack([obs] * 2), np.stack([a] * 2), np.stack([b] * 2), np.stack([signals] * 2), two)
    assert_agree(batch_terms, np.stack([terms] * 2))
    for key, value in metrics.items():
        assert_agree(batch_metrics[key], [value, value], err_msg=key)


@MUJOCO
def test_outcome_is_observe_evaluate_and_terminated(env_id):
    """The one-call ``outcome`` the envs step with (a compiled kernel where a task has one) gives
    what ``observe``, ``evaluate`` and ``terminated`` give called one by one, for one env and for a
    batch of two (within tests/agreement.py's tolerance: other code paths)."""
    env = gym.make(env_id).unwrapped
    env.reset(seed=5)
    rng = np.random.default_rng(1)
    advance(env, rng.uniform(-1, 1, (20,) + env.action_space.shape))
    task, state = env._task, env._state
    a, b = rng.uniform(-1, 1, (2,) + env.action_space.shape)
    signals = env._signals(env._step_index)
    obs, terms, metrics, terminated = task.outcome(state, signals, a, b)
    want_obs = task.observe(state, signals, a)
    want_terms, want_metrics = task.evaluate(want_obs, a, b, signals, state)
    assert_agree(obs, want_obs)
    assert_agree(terms, want_terms)
    assert metrics.keys() == want_metrics.keys() and all(type(v) is float for v in metrics.values())
    for key, value in want_metrics.items():
        assert_agree(metrics[key], float(value), err_msg=key)
    assert bool(terminated) == bool(task.terminated(want_obs, state))
    two = {name: np.stack([np.asarray(v)] * 2) for name, v in state.items()}
    batch = task.outcome(two, np.stack([signals] * 2), np.stack([a] * 2), np.stack([b] * 2))
    assert_agree(batch[0], np.stack([obs] * 2))
    assert_agree(batch[1], np.stack([terms] * 2))
    for key, value in metrics.items():
        assert_agree(batch[2][key], [value, value], err_msg=key)
    np.testing.assert_array_equal(batch[3], [bool(terminated)] * 2)
    grid = task.outcome({name: v[:, None] for name, v in two.items()}, np.stack([signals] * 2)[:, None], np.stack([a] * 2)[:, None],
                        np.stack([b] * 2)[:, None])  # any leading batch shape: (2, 1) here  # fmt: skip
    assert_agree(grid[0], batch[0][:, None])
    assert_agree(grid[1], batch[1][:, None])
    for key in metrics:
        assert_agree(grid[2][key], batch[2][key][:, None], err_msg=key)
    np.testing.assert_array_equal(np.asarray(grid[3]), np.asarray(batch[3])[:, None])


@IDS
def test_a_reset_refuses_what_it_would_ignore(env_id):
    """``seed=True`` was taken as seed 1 and reset ``options`` were ignored without a word: both are
    refused (an empty options dict, as vector envs pass, is fine), in single and vector envs."""
    env = gym.make(env_id)
    with pytest.raises(ValueError, match="seed must be None or a non-negative integer, got True"):
        env.reset(seed=True)
    with pytest.raises(ValueError, match="gaitgym envs take no reset options"):
        env.reset(seed=0, options={"start_phase": 0.5})
    env.reset(seed=0, options={})
    vec = gym.make_vec(env_id, num_envs=2)
    with pytest.raises(ValueError, match="gaitgym envs take no reset options"):
        vec.reset(seed=0, options={"start_phase": 0.5})


@IDS
def test_a_step_after_the_episode_ended_is_refused(env_id):
    """A step past ``terminated`` or ``truncated`` simulated on from a finished episode without a
    word; it is refused (Gymnasium's ResetNeeded), a reset starts the next one, and a divergent
    step's truncation ends the episode alike.  The flag survives pickling."""
    from gymnasium.error import ResetNeeded

    env = gym.make(env_id).unwrapped
    env.reset(seed=0)
    zero = np.zeros(env.action_space.shape, np.float32)
    for _ in range(100_000):
        _, _, terminated, truncated, _ = env.step(zero)
        if terminated or truncated:
            break
    assert terminated or truncated
    with pytest.raises(ResetNeeded, match="the episode has ended .*call reset\\(\\) before stepping again"):
        env.step(zero)
    with pytest.raises(ResetNeeded):
        pickle.loads(pickle.dumps(env)).step(zero)
    env.reset(seed=1)
    env.step(zero)  # a new episode steps
    if hasattr(env, "data"):
        env.data.qvel[:] = 1e12
        assert env.step(zero)[4]["sim_unstable"]
        with pytest.raises(ResetNeeded):
            env.step(zero)
