"""Residual policies: a baseline's action plus a bounded learned correction.

A zero correction must reproduce the baseline exactly (same episode, same return) through both the
training-side vector env and the evaluation-side policy; a correction moves the action by exactly
``scale`` times itself, clipped to the action range.
"""

import gymnasium as gym
import numpy as np
import pytest
from stable_baselines3.common.vec_env import DummyVecEnv

from gaitgym.policies import make_policy
from gaitgym.policies.residual import ResidualPolicy, ResidualVecEnv, augmented_space, make_base
from gaitgym.training.evaluate import run_episode

RIG = "gaitgym/ProsthesisRig-v0"
KW = {"n_cycles": 1}


class Constant:
    """A stand-in learned part: the same correction whatever it sees; records what it saw."""

    def __init__(self, value, size):
        self.value, self.size, self.seen = value, size, []

    def reset(self, seed=None):
        pass

    def predict(self, obs, state=None, episode_start=None, deterministic=True):
        self.seen.append(np.array(obs))
        return np.full(np.shape(obs)[:-1] + (self.size,), self.value, np.float32), state


def test_zero_correction_is_the_baseline():
    env = gym.make(RIG, **KW)
    smc, _ = run_episode(env, make_policy("smc", env), seed=4)
    learned = Constant(0.0, 2)
    residual, _ = run_episode(env, ResidualPolicy(make_policy("smc", env), learned, 0.3), seed=4)
    assert residual["return"] == smc["return"] and residual["rmse_thigh"] == smc["rmse_thigh"]
    obs_dim = env.observation_space.shape[0]
    assert learned.seen[0].shape == (obs_dim + 2,)  # it sees the observation and the base action
    assert np.all(np.abs(learned.seen[5][obs_dim:]) <= 1)


def test_a_correction_moves_the_action_by_scale_times_it_clipped():
    env = gym.make(RIG, **KW)
    obs, _ = env.reset(seed=0)
    base = make_policy("pd", env)
    policy = ResidualPolicy(make_policy("pd", env), Constant(1.0, 2), 0.25)
    want = np.clip(base.predict(obs)[0] + 0.25, -1, 1)
    np.testing.assert_allclose(policy.predict(obs)[0], want, atol=1e-6)


def test_the_training_vec_env_steps_the_baseline_under_a_zero_correction():
    def make():
        return gym.make(RIG, **KW)

    plain, wrapped = DummyVecEnv([make, make]), ResidualVecEnv(DummyVecEnv([make, make]), make_base("smc", make(), RIG), 0.2)
    plain.seed(7), wrapped.seed(7)
    base = make_base("smc", make(), RIG)
    obs, aug = plain.reset(), wrapped.reset()
    assert wrapped.observation_space == augmented_space(plain.observation_space, plain.action_space)
    np.testing.assert_array_equal(aug[:, : obs.shape[1]], obs)
    returns = np.zeros((2, 2))
    for _ in range(300):
        action = base.predict(obs)[0]
        obs, r_plain, *_ = plain.step(action)
        aug, r_wrapped, *_ = wrapped.step(np.zeros((2, 2), np.float32))
        returns += np.stack([r_plain, r_wrapped])
    np.testing.assert_allclose(returns[0], returns[1], rtol=1e-6)


def test_bad_residual_settings_are_named():
    env = gym.make(RIG, **KW)
    with pytest.raises(ValueError, match="not a baseline of gaitgym/ProsthesisRig-v0.*allowed"):
        make_base("nope", env, RIG)
    with pytest.raises(ValueError, match=r"residual scale must be in \(0, 2\]"):
        ResidualVecEnv(DummyVecEnv([lambda: gym.make(RIG, **KW)]), make_base("pd", env, RIG), 0.0)
    from gaitgym.training.run_config import resolve

    with pytest.raises(ValueError, match="residual base 'nope' is not a baseline"):
        resolve(RIG, "ppo", residual="nope")
    with pytest.raises(ValueError, match=r"residual_scale must be a number in \(0, 2\]"):
        resolve(RIG, "ppo", residual="smc", residual_scale=3.0)


def test_the_gymnasium_wrapper_composes_as_the_policy_does():
    """rl-zoo's form, ResidualWrapper on one env: the observation carries the base action, and a
    constant correction gives the same episode as ResidualPolicy with the same learned part."""
    from gaitgym.policies.residual import ResidualWrapper

    env = gym.make(RIG, **KW)
    wrapped = ResidualWrapper(gym.make(RIG, **KW), "smc", 0.25)
    assert wrapped.observation_space == augmented_space(env.observation_space, env.action_space)
    policy = ResidualPolicy(make_policy("smc", env), Constant(0.5, 2), 0.25)
    obs, _ = env.reset(seed=3)
    policy.reset(3)
    aug, _ = wrapped.reset(seed=3)
    np.testing.assert_array_equal(aug[: obs.size], obs.astype(aug.dtype))
    for _ in range(200):
        obs, r, terminated, truncated, _ = env.step(policy.predict(obs)[0])
        aug, r_wrapped, *_ = wrapped.step(np.full(2, 0.5, np.float32))
        assert r_wrapped == r
        if terminated or truncated:
            break
    policy.predict(obs)  # what the learned part sees after the same steps: observation, base action
    np.testing.assert_array_equal(aug, policy.learned.seen[-1].astype(aug.dtype))


def test_the_yaml_says_residual_in_rl_zoos_env_wrapper_form():
    """The shipped YAML names the wrapper the way rl-zoo applies it; gaitgym train reads the same
    entry as --residual/--residual-scale, and any other wrapper is refused by name."""
    from gaitgym.policies.residual import WRAPPER, from_env_wrapper
    from gaitgym.training.run_config import load_hyperparams, resolve

    entry = load_hyperparams("ppo", RIG)
    assert "residual" not in entry and list(entry["env_wrapper"][0]) == [WRAPPER]
    cfg = resolve(RIG, "ppo")
    assert (cfg.residual, cfg.residual_scale) == (entry["env_wrapper"][0][WRAPPER]["base"], entry["env_wrapper"][0][WRAPPER]["scale"])
    assert "env_wrapper" not in cfg.algo_kwargs
    assert resolve(RIG, "ppo", residual="pd", residual_scale=0.1).residual == "pd"  # the command line wins
    assert from_env_wrapper(None) is None and from_env_wrapper({WRAPPER: {"base": "pd"}}) == ("pd", 0.2)
    with pytest.raises(ValueError, match="env_wrapper .*TimeFeatureWrapper.* is not supported"):
        from_env_wrapper("rl_zoo3.wrappers.TimeFeatureWrapper")
    with pytest.raises(ValueError, match="takes base"):
        from_env_wrapper([{WRAPPER: {"scale": 0.1}}])
    with pytest.raises(ValueError, match=r"residual scale must be in \(0, 2\]"):
        from_env_wrapper([{WRAPPER: {"base": "pd", "scale": 5}}])


def test_a_residual_can_correct_a_tuned_baseline():
    """``--residual computed_torque_tuned``: the base is the shipped tuned record's controller (its
    gains, not the defaults): on the record's own tuning seeds it scores the objective the record
    says tuning reached (1e-4: another CPU moves a deterministic episode by last bits, the
    defaults are 2x off)."""
    import yaml

    from gaitgym.policies import tuned_records

    env = gym.make("gaitgym/BionicAnkle-v0")
    base = make_base("computed_torque_tuned", env, "gaitgym/BionicAnkle-v0")
    assert base.name == "computed_torque_tuned"
    record = yaml.safe_load(tuned_records("gaitgym/BionicAnkle-v0")["computed_torque_tuned"].read_text())
    objective = record["objective"]
    scores = [run_episode(env, base, seed)[0][objective["metric"]] for seed in objective["tuning_seeds"]]
    assert np.mean(scores) == pytest.approx(objective["best"], rel=1e-4)
    assert not np.isclose(objective["best"], objective["defaults"], rtol=0.05)  # the tuned gains act
    with pytest.raises(ValueError, match="allowed: .*computed_torque_tuned"):
        make_base("computed_torque_untuned", env, "gaitgym/BionicAnkle-v0")
