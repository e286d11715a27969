"""Batched vector envs (mujoco.batch) reproduce single envs, through both interfaces: step for
step within tests/agreement.py's trajectory tolerance (other code paths: their last bits may differ
by CPU), episode ends and flags exactly."""

import gymnasium as gym
import numpy as np
import pytest
from agreement import TRAJECTORY, assert_agree, assert_infos_agree
from gymnasium.envs.registration import load_env_creator

from gaitgym.envs import ALL_ENV_IDS
from gaitgym.envs.core.batch import BatchedSimulation, BatchVectorEnv
from gaitgym.training.vec_env import BatchVecEnv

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
    assert_agree(vec.reset(), [s.reset(seed=10 + i)[0] for i, s in enumerate(singles)])
    rng = np.random.default_rng(0)
    episodes = 0
    for _ in range(3 * singles[0].unwrapped._episode_steps // 2):
        actions = rng.uniform(-1, 1, (n,) + vec.action_space.shape)
        obs, reward, done, infos = vec.step(actions)
        for i, single in enumerate(singles):
            o, r, terminated, truncated, info = single.step(actions[i])
            assert done[i] == (terminated or truncated)
            assert_agree(reward[i], r, rel=1e-6)  # SB3's float32 rewards: within a float32 ulp
            assert_infos_agree(infos[i], info, TRAJECTORY, keys=info.keys())  # reward terms, metrics, flags
            if done[i]:
                episodes += 1
                assert_agree(infos[i]["terminal_observation"], o, TRAJECTORY)
                assert infos[i]["TimeLimit.truncated"] == (truncated and not terminated)
                o, _ = single.reset()
            assert_agree(obs[i], o, TRAJECTORY)
    assert episodes >= n  # every env went through at least one reset


@pytest.mark.parametrize("env_id", BATCHABLE)
def test_gymnasium_make_vec_equals_sync_vector_env_through_resets(env_id):
    """``make_vec`` gives the batched env with Gymnasium's next-step autoreset: step for step equal
    to ``vectorization_mode="sync"`` (single envs in Gymnasium's loop), across episode ends."""
    n, kw = 2, short(env_id)
    vec = gym.make_vec(env_id, num_envs=n, **kw)
    assert isinstance(vec.unwrapped, BatchVectorEnv)
    assert vec.metadata["autoreset_mode"] == gym.vector.AutoresetMode.NEXT_STEP
    sync = gym.make_vec(env_id, num_envs=n, vectorization_mode="sync", **kw)
    obs, info = vec.reset(seed=5)
    sync_obs, sync_info = sync.reset(seed=5)
    assert_agree(obs, sync_obs)
    np.testing.assert_array_equal(info["sim_unstable"], sync_info["sim_unstable"])
    rng = np.random.default_rng(1)
    episode_ends = 0
    for _ in range(vec.unwrapped.sim.env._episode_steps + 5):
        actions = rng.uniform(-0.3, 0.3, vec.action_space.shape)
        out, expected = vec.step(actions), sync.step(actions)
        for got, want in zip(out[:2], expected[:2]):  # observations, rewards
            assert_agree(got, want, TRAJECTORY)
        for got, want in zip(out[2:4], expected[2:4]):  # terminated, truncated
            np.testing.assert_array_equal(got, want)
        for key, want in expected[4].items():  # reward terms, metrics, flags, where sync has them
            if not key.startswith("_"):
                mask = expected[4][f"_{key}"]
                assert_agree(out[4][key][mask], want[mask], TRAJECTORY, err_msg=key)
        episode_ends += int(np.sum(expected[2] | expected[3]))
    assert episode_ends >= n  # every env ended an episode and went on with the next one
    assert set(out[4]) >= {f"reward/{t}" for t in vec.unwrapped.sim.task.reward_terms}


def test_next_step_autoreset_ends_then_restarts():
    env_id = BATCHABLE[0]
    vec = gym.make_vec(env_id, num_envs=2, **short(env_id))
    first, _ = vec.reset(seed=0)
    steps = vec.unwrapped.sim.env._episode_steps
    for _ in range(steps):
        obs, _, terminated, truncated, _ = vec.step(np.zeros(vec.action_space.shape))
    assert np.all(truncated) and not np.any(terminated)
    assert not np.array_equal(obs, first)  # the episode's last observation, not a new start
    restart, reward, terminated, truncated, info = vec.step(np.ones(vec.action_space.shape))  # action ignored
    assert not np.any(truncated | terminated) and np.all(reward == 0)
    single = gym.make(env_id, **short(env_id))
    single.reset(seed=0)
    assert_agree(restart[0], single.reset()[0])  # the next start from the seeded stream


def test_gymnasium_vector_wrappers_accept_the_batched_env():
    from gymnasium.wrappers.vector import NormalizeObservation, TransformObservation

    vec = NormalizeObservation(gym.make_vec("gaitgym/BionicAnkle-v0", num_envs=4, n_cycles=1))
    obs, _ = vec.reset(seed=0)
    for _ in range(300):  # past the episode end (237 steps)
        obs, *_ = vec.step(vec.action_space.sample())
    assert np.isfinite(obs).all() and obs.shape == (4, vec.single_observation_space.shape[0])
    vec = TransformObservation(gym.make_vec("gaitgym/BionicAnkle-v0", num_envs=2), lambda o: 2 * o)
    assert vec.reset(seed=0)[0].shape == (2, 22)


@pytest.mark.parametrize("env_id", ALL_ENV_IDS)
def test_make_vec_resets_and_steps_every_id(env_id):
    vec = gym.make_vec(env_id, num_envs=2)
    obs, _ = vec.reset(seed=0)
    assert obs.shape == (2,) + vec.single_observation_space.shape
    obs, reward, *_ = vec.step(np.zeros(vec.action_space.shape))
    assert np.isfinite(obs).all() and reward.shape == (2,)
    vec.close()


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
    with pytest.raises(ValueError, match="real numbers, got dtype complex128"):
        sim.step(np.full((2, sim.nu), 0.1 + 1j))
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

    from gaitgym.training.run_config import resolve
    from gaitgym.training.train import make_venv

    venv = make_venv(resolve("gaitgym/CompassGait-v0", "ppo", vec_env="batch"), 2, seed=0)
    assert isinstance(venv.unwrapped, DummyVecEnv)  # (under the YAML's residual wrapper)
    assert "no batch-ready task" in capsys.readouterr().err


@pytest.mark.parametrize("env_id", BATCHABLE)
def test_one_signals_call_gives_every_envs_table(env_id):
    """A reset's tables come from one ``signals`` call over all reset simulations: each row is the
    table the single env computes for its own start phase (NumPy on (16, steps) and on (steps,)
    arrays: within tests/agreement.py's tolerance)."""
    sim = BatchedSimulation(env_class(env_id), 16, short(env_id))
    sim.phase0[:] = np.random.default_rng(3).uniform(0.0, 1.0, 16)
    length = len(sim._table)
    tables = sim._shared_tables(sim.phase0, length)
    for i in range(16):
        assert_agree(tables[i], sim._episode_table(i, length), err_msg=f"simulation {i}")


def test_simulations_that_start_at_one_phase_share_its_table():
    """A reset computes each distinct start phase's table once, or reuses a row that holds it; every
    row stays the table the single env computes for the simulation's start phase."""
    env_id = "gaitgym/BionicAnkle-v0"
    sim = BatchedSimulation(env_class(env_id), 6, {"random_start_phase": True, "n_cycles": 1})
    sim.reset(seeds=[1, 1, 2, 2, 3, 3])
    length = len(sim._table)
    assert sim.phase0[0] == sim.phase0[1] != sim.phase0[2] == sim.phase0[3]
    calls = []
    signals = sim.task.signals
    sim.task.signals = lambda phase: calls.append(np.shape(phase)) or signals(phase)
    sim.reset([0, 5], seeds=[3, 1])  # swapped start phases: both tables are held by other rows
    sim.reset([2, 3], seeds=[2, 7])  # env 2: its own row holds its table; env 3: a new phase
    assert calls == [(1, length)], "only the one new start phase is computed"
    for i in range(6):
        assert_agree(sim._table[:, i], sim._episode_table(i, length), err_msg=f"simulation {i}")


def test_stepping_past_the_episode_end_extends_the_tables_as_single_envs_do():
    """Without a reset the batch's step-major tables are extended past the episode's end, and every
    step stays what single envs give that are stepped past their truncation the same way (their
    ended flag cleared: as Gymnasium envs they refuse it; the batch is the physics layer below)."""
    env_id = "gaitgym/BionicAnkle-v0"
    kw = {"n_cycles": 1, "random_start_phase": True}
    sim = BatchedSimulation(env_class(env_id), 2, kw)
    obs = sim.reset(seeds=[0, 1])
    singles = [env_class(env_id)(**kw) for _ in range(2)]
    assert_agree(obs, [env.reset(seed=i)[0] for i, env in enumerate(singles)])
    rng = np.random.default_rng(0)
    length = len(sim._table)
    for _ in range(int(1.5 * sim.env._episode_steps)):
        actions = rng.uniform(-1, 1, (2, sim.nu))
        obs, reward, *_ = sim.step(actions)
        for i, env in enumerate(singles):
            env._ended = False
            single_obs, single_reward, *_ = env.step(actions[i])
            assert_agree(obs[i], single_obs, TRAJECTORY)
            assert_agree(reward[i], single_reward, TRAJECTORY)
    assert len(sim._table) > length


def test_only_tasks_with_the_same_kernel_addresses_stack():
    """``Task.stacked`` runs per-simulation tasks in one call only where their kernels agree on the
    addresses: one row of constants per task; another layout (here a longer preview) or a task
    without kernels gives None, and the batch then runs each task on its row."""
    from gaitgym.envs.core.task import Task

    ankle = env_class("gaitgym/BionicAnkle-v0")
    sharp, broad, longer = (
        ankle(**kw).task for kw in ({"tracking_scale": 0.05}, {"tracking_scale": 0.2}, {"preview_times": (0.05, 0.1, 0.2)})
    )
    stacked = sharp.stacked([sharp, broad, sharp])
    assert stacked is not sharp and stacked._p.shape == (3, sharp._p.shape[1]) and sharp._p.shape[0] == 1
    np.testing.assert_array_equal(stacked._p, [sharp._p[0], broad._p[0], sharp._p[0]])
    assert not np.array_equal(sharp._p, broad._p)
    assert sharp.stacked([sharp, longer]) is None
    assert Task.stacked(Task.__new__(Task), [sharp]) is None


def test_the_per_step_methods_of_compiled_tasks_read_their_constants_only_from_k_and_p():
    """What lets ``Task.stacked`` run per-simulation tasks as one: every episode-config value the
    per-step methods use reaches the kernels through ``_p`` (one row per simulation); the rest is
    the model's structure, which equal ``_k`` implies.  A new ``self.<value>`` read in a per-step
    method would give every simulation of a randomized batch the first one's value."""
    import ast
    import inspect

    per_step = {"actuate", "observe", "reward", "metrics", "outcome", "terminated", "needs_substeps", "substep", "exact_joints",
                "terminal_error"}  # fmt: skip
    # the model's structure, and the single env's cached row views (of its own state, checked by identity)
    structure = {"_k", "_p", "observation_layout", "reward_terms", "step_outputs", "_leg_joints", "_passive_joints", "_substep_rows"}
    for env_id in BATCHABLE:
        task_class = env_class(env_id).task_class
        tree = ast.parse(inspect.getsource(inspect.getmodule(task_class)))
        (cls,) = [n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == task_class.__name__]
        for method in (f for f in cls.body if isinstance(f, ast.FunctionDef) and f.name in per_step):
            read = {
                n.attr for n in ast.walk(method) if isinstance(n, ast.Attribute) and isinstance(n.value, ast.Name) and n.value.id == "self"
            }
            assert read <= structure, f"{task_class.__name__}.{method.name} reads {sorted(read - structure)} outside _p"
