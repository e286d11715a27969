"""Residual policies: a classical baseline's action plus a learned correction.

``action = clip(base(obs) + scale * correction, -1, 1)`` in the env's normalized action space.
The learned part sees the env's observation with the base controller's action appended (so it
knows what it corrects) and outputs ``correction`` in [-1, 1]; ``scale`` is the share of the
action range the correction may span.  With a zero correction the policy is the baseline, which
is what makes residual learning a fast way to a policy at least as good as the baseline, and a
way to correct the baseline where the device is not its model.

* :class:`ResidualVecEnv` -- the training side: a Stable-Baselines3 ``VecEnvWrapper`` around any
  of the env's vector envs (the base controller acts on all of them at once);
* :class:`ResidualPolicy` -- the evaluation side, behind the one policy interface;
* :class:`ResidualWrapper` -- the same composition as a Gymnasium wrapper of one env, for
  rl-baselines3-zoo: the YAML says ``env_wrapper: [{gaitgym.policies.residual.ResidualWrapper:
  {base: smc, scale: 0.2}}]``, which rl-zoo applies to each env and ``gaitgym train`` reads as
  ``--residual smc --residual-scale 0.2`` (:func:`from_env_wrapper`).

``gaitgym train --residual smc`` (or the YAML's ``env_wrapper``) trains one; its run records the
base, so evaluation rebuilds the same composition, for rl-zoo's runs too.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "WRAPPER",
    "ResidualPolicy",
    "ResidualVecEnv",
    "ResidualWrapper",
    "augmented_space",
    "env_wrappers",
    "from_env_wrapper",
    "make_base",
]

WRAPPER = "gaitgym.policies.residual.ResidualWrapper"  # its name in rl-zoo's env_wrapper


def make_base(name: str, env, env_id: str, trained_with: dict | None = None):
    """The base controller ``name`` for ``env``: a registered baseline of ``env_id``, or its shipped
    tuned version (``<baseline>_tuned``, ``policies/tuned/``).  ``trained_with``: the tuned
    parameters a run or model recorded (:func:`base_params`); a record tuned again since is another
    base, refused rather than trained on or scored with."""
    from gaitgym.policies import BASELINES, baseline_names, canonical_id, plain_value, tuned_baseline, tuned_records

    baselines = BASELINES.get(canonical_id(env_id), {})
    if name in baselines:
        return baselines[name](env)
    tuned = tuned_records(env_id)
    if name not in tuned:
        raise ValueError(f"residual base {name!r} is not a baseline of {canonical_id(env_id)}; allowed: {baseline_names(env_id)}")
    today = base_params(name, env_id)
    if trained_with is not None and plain_value(trained_with) != plain_value(today):
        raise ValueError(f"the residual base {name} was tuned with {trained_with} when this was trained, but {tuned[name]} now says "
                         f"{today}: the base it would correct is not the one it learned to correct; refusing")  # fmt: skip
    return tuned_baseline(tuned[name], env, env_id)


def base_params(name: str | None, env_id: str) -> dict | None:
    """The tuned parameters of the residual base ``name`` (its shipped record's); ``None`` for an
    untuned baseline or no base.  A run records them (``RunConfig.residual_params``), and so does
    every model zip it writes."""
    from gaitgym.policies import tuned_records

    tuned = tuned_records(env_id) if name else {}
    if name not in tuned:
        return None
    from gaitgym.training.tune import load_record

    return dict(load_record(tuned[name], env_id)["params"])


def augmented_space(observation_space, action_space):
    """The learned part's observation space: the env's observation, then the base action."""
    from gymnasium import spaces

    low = np.concatenate([observation_space.low, action_space.low]).astype(observation_space.dtype)
    high = np.concatenate([observation_space.high, action_space.high]).astype(observation_space.dtype)
    return spaces.Box(low, high, dtype=observation_space.dtype)


def compose(base_action, correction, scale: float) -> np.ndarray:
    return np.clip(np.asarray(base_action, dtype=np.float64) + scale * np.asarray(correction, dtype=np.float64), -1.0, 1.0).astype(
        np.float32
    )


class ResidualPolicy:
    """Base controller + learned correction (see the module docstring)."""

    def __init__(self, base, learned, scale: float, name: str = "residual"):
        self.base, self.learned, self.scale, self.name = base, learned, float(scale), name

    def reset(self, seed: int | None = None) -> None:
        self.base.reset(seed)
        self.learned.reset(seed)

    def predict(self, obs, state=None, episode_start=None, deterministic: bool = True):
        obs = np.asarray(obs, dtype=np.float64)
        base, _ = self.base.predict(obs)
        correction, state = self.learned.predict(np.concatenate([obs, base], -1), state, episode_start, deterministic)
        return compose(base, correction, self.scale), state


def check_scale(scale) -> float:
    if isinstance(scale, bool) or not isinstance(scale, (int, float)) or not 0.0 < scale <= 2.0:
        raise ValueError(f"residual scale must be in (0, 2] (the share of the action range a correction spans), got {scale!r}")
    return float(scale)


def env_wrappers(spec) -> tuple[str | None, float, bool]:
    """``(base, scale, past_action)`` of an rl-zoo ``env_wrapper`` value: this module's
    :class:`ResidualWrapper` (``base`` None without one), then optionally
    :class:`~gaitgym.policies.history.PastActionWrapper`, in that order.  Any other wrapper is
    refused: gaitgym could neither train nor evaluate with it faithfully."""
    from gaitgym.policies.history import WRAPPER as PAST_ACTION

    if spec is None or spec == []:
        return None, 0.2, False
    entries = spec if isinstance(spec, list) else [spec]
    names = [next(iter(e)) if isinstance(e, dict) and len(e) == 1 else e for e in entries]
    allowed = f"[{{{WRAPPER}: {{base: ..., scale: ...}}}}, {PAST_ACTION}] (either, or both in this order)"
    if names not in ([WRAPPER], [PAST_ACTION], [WRAPPER, PAST_ACTION]):
        raise ValueError(f"env_wrapper {spec!r} is not supported: gaitgym knows only {allowed}")
    past_action = names[-1] == PAST_ACTION
    if isinstance(entries[-1], dict) and past_action and entries[-1][PAST_ACTION]:
        raise ValueError(f"{PAST_ACTION} takes no arguments, got {entries[-1][PAST_ACTION]!r}")
    if names[0] != WRAPPER:
        return None, 0.2, past_action
    kwargs = (entries[0][WRAPPER] if isinstance(entries[0], dict) else {}) or {}
    unknown = sorted(set(kwargs) - {"base", "scale"})
    if "base" not in kwargs or unknown:
        raise ValueError(f"{WRAPPER} takes base (a baseline name) and scale, got {sorted(kwargs)}")
    return str(kwargs["base"]), check_scale(kwargs.get("scale", 0.2)), past_action


def from_env_wrapper(spec) -> tuple[str, float] | None:
    """``(base, scale)`` of the residual in an rl-zoo ``env_wrapper`` value (:func:`env_wrappers`); ``None`` without one."""
    base, scale, _ = env_wrappers(spec)
    return None if base is None else (base, scale)


def _gym_wrapper():
    import gymnasium as gym

    return gym.Wrapper


class ResidualWrapper(_gym_wrapper()):
    """One env whose actions are corrections to the baseline ``base``'s (module docstring); its
    observation is the env's with the base action appended."""

    def __init__(self, env, base: str, scale: float = 0.2):
        super().__init__(env)
        spec = env.spec
        if spec is None:
            raise ValueError("ResidualWrapper needs an env made by gymnasium.make (its id names the baseline's env)")
        self.scale = check_scale(scale)
        self.base = make_base(base, env, spec.id)
        self.observation_space = augmented_space(env.observation_space, env.action_space)
        self._base_action = None

    def _augment(self, obs):
        self._base_action, _ = self.base.predict(obs)
        return np.concatenate([obs, self._base_action], -1).astype(self.observation_space.dtype)

    def reset(self, *, seed=None, options=None):
        obs, info = self.env.reset(seed=seed, options=options)
        self.base.reset(seed)
        return self._augment(obs), info

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(compose(self._base_action, action, self.scale))
        return self._augment(obs), reward, terminated, truncated, info


def _vec_env_wrapper():
    from stable_baselines3.common.vec_env import VecEnvWrapper

    return VecEnvWrapper


class ResidualVecEnv(_vec_env_wrapper()):
    """SB3 vector env whose actions are corrections to ``base``'s actions (module docstring)."""

    def __init__(self, venv, base, scale: float):
        import copy

        super().__init__(venv, observation_space=augmented_space(venv.observation_space, venv.action_space))
        self.base, self.scale = base, check_scale(scale)
        self._terminal_base = copy.deepcopy(base)  # for episodes' last states: keeps a stateful base's rows intact
        self._base_action = None

    def _augment(self, obs):
        self._base_action, _ = self.base.predict(obs)
        return np.concatenate([obs, self._base_action], -1).astype(self.observation_space.dtype)

    def reset(self):
        self.base.reset()
        return self._augment(self.venv.reset())

    def step_async(self, actions) -> None:
        self.venv.step_async(compose(self._base_action, actions, self.scale))

    def step_wait(self):
        obs, rewards, dones, infos = self.venv.step_wait()
        for info in infos:
            if "terminal_observation" in info:  # the learned part's view of the episode's last state
                terminal = np.asarray(info["terminal_observation"])
                base = self._terminal_base.predict(terminal)[0]
                info["terminal_observation"] = np.concatenate([terminal, base]).astype(self.observation_space.dtype)
        return self._augment(obs), rewards, dones, infos
