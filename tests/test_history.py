"""Observation history (policies/history.py): what a policy saw in training is what it sees when scored.

The training side is SB3's machinery (VecNormalize, VecFrameStack, RecurrentPPO's own state
handling) around gaitgym's past-action wrapper; the scoring side is gaitgym's own
``SB3Policy``/``History``.  Each test drives both through the same episodes and asserts the same
actions, within float32 rounding (1e-5 on actions in [-1, 1]: the two sides normalize and stack in
float32 and float64 in different orders)."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

pytest.importorskip("stable_baselines3")
import gymnasium as gym  # noqa: E402

import gaitgym  # noqa: E402,F401
from gaitgym.policies import make_policy  # noqa: E402
from gaitgym.policies.history import History, PastActionVecEnv, PastActionWrapper  # noqa: E402
from gaitgym.training.run_config import resolve  # noqa: E402
from gaitgym.training.storage import save_model  # noqa: E402
from gaitgym.training.train import make_model, make_venv, model_venv  # noqa: E402

ID = "gaitgym/BionicAnkle-v0"
ENV = {"n_cycles": 1, "action_latency": 1}
TINY = {"n_steps": 64, "batch_size": 64, "n_epochs": 1, "policy_kwargs": {"net_arch": [16], "log_std_init": -1.0}}


def saved_run(tmp_path, algo="ppo", **options):
    """A model of the recipe with non-trivial normalization statistics, saved as a run directory."""
    hp = {**TINY, "n_envs": 1, "normalize": True, "env_kwargs": ENV}  # not the shipped recipe (its randomized draws, its residual)
    if algo == "sac":
        hp = {"n_envs": 1, "normalize": True, "env_kwargs": ENV, "learning_starts": 10, "policy_kwargs": {"net_arch": [16]}}
    if algo == "ppo_lstm":
        hp.update(policy="MlpLstmPolicy", policy_kwargs={"net_arch": [16], "lstm_hidden_size": 8, "log_std_init": -1.0})
    (tmp_path / "hp.yml").write_text(yaml.safe_dump({ID: hp}))
    cfg = resolve(ID, algo, hyperparams=tmp_path / "hp.yml", **options)
    venv = model_venv(cfg, make_venv(cfg, 1, seed=3))
    model = make_model(cfg, venv)
    venv.reset()
    rng = np.random.default_rng(0)
    for _ in range(150):  # the running statistics move off zero mean / unit variance
        venv.step(rng.uniform(-1, 1, (1, *venv.action_space.shape)).astype(np.float32))
    run = tmp_path / "run"
    run.mkdir()
    cfg.save(run / "config.yaml")
    save_model(model, run / "final_model.zip")
    return cfg, model, venv, run


def training_side_actions(model, venv, episodes: int, steps: int):
    """The model acting in its own training pipeline (statistics frozen), as SB3 would roll it out."""
    from stable_baselines3.common.vec_env import VecNormalize

    layer = venv
    while not isinstance(layer, VecNormalize):
        layer = layer.venv
    layer.training = False
    actions = []
    for episode in range(episodes):
        venv.seed(100 + episode)
        obs, state, start = venv.reset(), None, np.ones(1, bool)
        for _ in range(steps):
            action, state = model.predict(obs, state=state, episode_start=start, deterministic=True)
            actions.append(action[0])
            obs, _, done, _ = venv.step(action)
            start = done
    return np.array(actions)


def scoring_side_actions(run, episodes: int, steps: int):
    """The learned network's outputs when the run is scored (a residual policy's correction, not the composed action)."""
    env = gym.make(ID, **ENV)
    policy = make_policy(str(run), env)
    learned = getattr(policy, "learned", policy)
    assert isinstance(learned.history, History)
    actions = []
    for episode in range(episodes):
        policy.reset(100 + episode)
        obs, _ = env.reset(seed=100 + episode)
        for _ in range(steps):
            action, _ = policy.predict(obs)
            actions.append(learned.history.action.copy())
            obs, *_ = env.step(action)
    return np.array(actions)


@pytest.mark.parametrize(
    "algo, options",
    [("ppo", {"frame_stack": 3, "past_action": True}), ("ppo", {"frame_stack": 2, "residual": "computed_torque", "residual_scale": 0.1}),
     ("ppo_lstm", {"past_action": True})],
    ids=["frame-stack-and-past-action", "frame-stack-of-a-residual", "recurrent"],
)  # fmt: skip
def test_a_policy_is_scored_on_the_inputs_it_was_trained_on(tmp_path, algo, options):
    """Two episodes (the second starts from cleared memory: no stale frames, action or LSTM state)."""
    cfg, model, venv, run = saved_run(tmp_path, algo, **options)
    assert yaml.safe_load((run / "config.yaml").read_text())["frame_stack"] == options.get("frame_stack", 1)  # as asked
    trained = training_side_actions(model, venv, episodes=2, steps=40)
    scored = scoring_side_actions(run, episodes=2, steps=40)
    np.testing.assert_allclose(scored, trained, atol=1e-5)
    assert np.ptp(trained, axis=0).max() > 1e-3  # the policy's actions vary: the comparison is not of constants


def test_the_past_action_is_the_one_taken_and_zero_at_an_episodes_start():
    venv = PastActionVecEnv(make_venv(resolve(ID, "ppo", env_kwargs={"n_cycles": 1}), 2, seed=0))
    obs = venv.reset()
    nu = venv.action_space.shape[0]
    assert np.all(obs[:, -nu:] == 0)
    action = np.array([[0.5, -0.25], [2.0, -3.0]], dtype=np.float32)  # the second outside the range: clipped, as the env applies it
    obs, _, _, _ = venv.step(action)
    np.testing.assert_array_equal(obs[:, -nu:], np.clip(action, -1, 1))
    wrapper = PastActionWrapper(gym.make(ID, n_cycles=1))
    first, _ = wrapper.reset(seed=0)
    assert np.all(first[-nu:] == 0)
    second, *_ = wrapper.step(action[1])
    np.testing.assert_array_equal(second[-nu:], np.clip(action[1], -1, 1))


def test_bad_history_settings_are_named():
    with pytest.raises(ValueError, match="frame_stack must be an integer from 1"):
        resolve(ID, "ppo", frame_stack=0)
    with pytest.raises(ValueError, match="past_action must be true or false"):
        resolve(ID, "ppo", past_action="yes")
    from gaitgym.policies.residual import env_wrappers

    with pytest.raises(ValueError, match="either, or both in this order"):
        env_wrappers(["gaitgym.policies.history.PastActionWrapper", {"gaitgym.policies.residual.ResidualWrapper": {"base": "smc"}}])


def test_rl_zoo_form_of_past_action_and_frame_stack_resolves_like_gaitgyms_own_keys(tmp_path):
    from gaitgym.policies.residual import WRAPPER

    zoo = tmp_path / "ppo.yml"
    zoo.write_text(yaml.safe_dump({ID: {"frame_stack": 4, "env_wrapper": [{WRAPPER: {"base": "smc", "scale": 0.1}},
                                                                         "gaitgym.policies.history.PastActionWrapper"]}}))  # fmt: skip
    cfg = resolve(ID, "ppo", hyperparams=zoo)
    assert (cfg.frame_stack, cfg.past_action, cfg.residual, cfg.residual_scale) == (4, True, "smc", 0.1)
    assert "frame_stack" not in cfg.algo_kwargs and "env_wrapper" not in cfg.algo_kwargs


def test_a_residual_on_a_tuned_base_is_refused_once_its_tuned_record_changes(tmp_path, monkeypatch):
    """The run and its models record the tuned parameters of the base they correct; a record tuned
    again since is another base, and scoring the model on it (or resuming the run) is refused, naming both."""
    import gaitgym.policies.residual as residual

    _, _, _, run = saved_run(tmp_path, "ppo", residual="computed_torque_tuned", residual_scale=0.05)
    env = gym.make(ID, **ENV)
    assert make_policy(str(run), env).base.name == "computed_torque_tuned"
    real = residual.base_params
    monkeypatch.setattr(residual, "base_params", lambda name, env_id: {**real(name, env_id), "kp.0": 1.0})
    with pytest.raises(ValueError, match="not the one it learned to correct"):
        make_policy(str(run), env)
    from gaitgym.training.run_config import RunConfig

    cfg = RunConfig.load(run / "config.yaml")  # the run recorded them too: resuming it on the new record is refused alike
    assert cfg.residual_params == real("computed_torque_tuned", ID)
    with pytest.raises(ValueError, match="not the one it learned to correct"):
        make_venv(cfg, 1, seed=0)
