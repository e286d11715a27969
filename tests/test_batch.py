"""Batched vector envs (mujoco.batch) reproduce single envs exactly, through both interfaces."""

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.envs.registration import load_env_creator

from envs import ALL_ENV_IDS
from envs.core.batch import BatchedSimulation, BatchVecEnv, BatchVectorEnv

BATCHABLE = [i for i in ALL_ENV_IDS if getattr(load_env_creator(gym.spec(i).entry_point), "task_class", None)]
KW = {"n_cycles": 1, "random_start_phase": True, "reset_noise_scale": 0.05}


def env_class(env_id):
    return load_env_creator(gym.spec(env_id).entry_point)


def short(env_id):
    """Config with short episodes and random starts where the env has them."""
    fields = env_class(env_id).config_class.__dataclass_fields__
    return {k: v for k, v in KW.items() if k in fields}


@pytest.mark.parametrize("env_id", BATCHABLE)
def test_sb3_batch_vec_env_equals_single_envs(env_id):
    n, kw = 3, short(env_id)
    vec = BatchVecEnv(env_class(env_id), n, kw, seed=10)
    singles = [gym.make(env_id, **kw) for _ in range(n)]
    np.testing.assert_array_equal(vec.reset(), [s.reset(seed=10 + i)[0] for i, s in enumerate(singles)])
    rng = np.random.default_rng(0)
    episodes = 0
    for _ in range(3 * singles[0].unwrapped._episode_steps // 2):
        actions = rng.uniform(-1, 1, (n,) + vec.action_space.shape)
        obs, reward, done, infos = vec.step(actions)
        for i, single in enumerate(singles):
            o, r, terminated, truncated, info = single.step(actions[i])
            assert done[i] == (terminated or truncated)
            assert reward[i] == np.float32(r)
            assert {k: info[k] for k in info} == {k: infos[i][k] for k in info}  # reward terms, metrics, flags
            if done[i]:
                episodes += 1
                np.testing.assert_array_equal(infos[i]["terminal_observation"], o)
                assert infos[i]["TimeLimit.truncated"] == (truncated and not terminated)
                o, _ = single.reset()
            np.testing.assert_array_equal(obs[i], o)
    assert episodes >= n  # every env went through at least one reset


@pytest.mark.parametrize("env_id", BATCHABLE)
def test_gymnasium_make_vec_gives_the_batched_env(env_id):
    n, kw = 2, short(env_id)
    vec = gym.make_vec(env_id, num_envs=n, **kw)
    assert isinstance(vec.unwrapped, BatchVectorEnv)
    sync = gym.make_vec(env_id, num_envs=n, vectorization_mode="sync", **kw)
    obs, _ = vec.reset(seed=5)
    sync_obs, _ = sync.reset(seed=5)
    np.testing.assert_array_equal(obs, sync_obs)
    for _ in range(20):
        actions = vec.action_space.sample() * 0.3
        obs, reward, terminated, truncated, info = vec.step(actions)
        sync_obs, sync_reward, *_ = sync.step(actions)
        done = terminated | truncated
        np.testing.assert_array_equal(obs[~done], sync_obs[~done])  # a done env shows its next start (same-step autoreset)
        np.testing.assert_array_equal(reward, sync_reward)
        if np.any(done):
            np.testing.assert_array_equal(np.stack(info["final_obs"][done]), sync_obs[done])
            break  # Gymnasium's sync env resets on the next step, the batched env at once
    assert set(info) >= {f"reward/{t}" for t in vec.unwrapped.sim.task.reward_terms}


def test_same_step_autoreset_reports_final_observation():
    env_id = BATCHABLE[0]
    vec = gym.make_vec(env_id, num_envs=2, **short(env_id))
    vec.reset(seed=0)
    steps = vec.unwrapped.sim.env._episode_steps
    for _ in range(steps):
        obs, _, terminated, truncated, info = vec.step(np.zeros(vec.action_space.shape))
    assert np.all(truncated) and "final_obs" in info and info["_final_obs"].all()
    assert info["final_obs"][0].shape == vec.single_observation_space.shape
    assert not np.array_equal(info["final_obs"][0], obs[0])  # obs is already the next episode's start


def test_divergence_in_one_simulation_is_flagged_and_contained():
    env_id = BATCHABLE[0]
    sim = BatchedSimulation(env_class(env_id), 3, short(env_id))
    sim.reset(seeds=[0, 1, 2])
    sim.batch.qvel[1] = 1e12
    obs, reward, terminated, truncated, _, _, unstable = sim.step(np.zeros((3, sim.nu)))
    assert unstable.tolist() == [False, True, False] and truncated[1] and not terminated[1] and reward[1] == 0
    assert np.isfinite(obs).all()


def test_per_simulation_model_parameters():
    env_id = "gaitgym/BionicAnkle-v0"
    sim = BatchedSimulation(env_class(env_id), 2, {"reset_noise_scale": 0.0})
    sim.reset(seeds=[0, 0])
    damping = sim.batch.expand("dof_damping")
    damping[1, sim.task.slider_v] *= 20.0  # a much stiffer ballscrew in simulation 1
    for _ in range(30):
        obs, *_ = sim.step(np.full((2, 2), 0.3))
    assert not np.allclose(obs[0], obs[1])


def test_bad_actions_are_refused():
    sim = BatchedSimulation(env_class(BATCHABLE[0]), 2, {})
    sim.reset()
    with pytest.raises(ValueError, match="actions must have shape"):
        sim.step(np.zeros((3, sim.nu)))
    bad = np.zeros((2, sim.nu))
    bad[1, 0] = np.nan
    with pytest.raises(ValueError, match=r"non-finite rows for envs \[1\]"):
        sim.step(bad)


def test_sb3_vecnormalize_and_ppo_run_on_the_batch():
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import VecMonitor, VecNormalize

    env_id = BATCHABLE[0]
    venv = VecNormalize(VecMonitor(BatchVecEnv(env_class(env_id), 4, short(env_id), seed=0)))
    model = PPO("MlpPolicy", venv, n_steps=64, batch_size=64, n_epochs=1, seed=0, policy_kwargs={"net_arch": [16]})
    model.learn(256)
    assert model.num_timesteps == 256
    assert venv.get_attr("episode_metrics")[0]


def test_envs_without_a_batch_task_fall_back_to_dummy_vec_env(capsys):
    from stable_baselines3.common.vec_env import DummyVecEnv

    from training.run_config import resolve
    from training.train import make_venv

    venv = make_venv(resolve("gaitgym/CompassGait-v0", "ppo", vec_env="batch"), 2, seed=0)
    assert isinstance(venv, DummyVecEnv)
    assert "no batch-ready task" in capsys.readouterr().err
