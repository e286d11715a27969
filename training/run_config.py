"""Resolved training configuration: rl-zoo style YAML hyperparameters plus command-line overrides.

``training/hyperparams/<algo>.yml`` holds one entry per env id and a ``default`` entry, so any
registered id trains.  Reserved keys: ``n_timesteps``, ``policy``, ``n_envs``, ``normalize``
(bool or VecNormalize kwargs), ``policy_kwargs``, ``env_kwargs``, ``frame_stack`` (rl-zoo's key: the
policy sees its last k observations), and ``env_wrapper`` (rl-zoo's key, naming
:class:`gaitgym.policies.residual.ResidualWrapper` with its base and scale for a residual policy,
and/or :class:`gaitgym.policies.history.PastActionWrapper` for observations that carry the action
before them; ``residual``/``residual_scale``/``past_action`` say the same but rl-zoo does not know them);
every other key is passed to the algorithm's constructor.  The resolved :class:`RunConfig` is written to each run directory
and is all that ``--resume`` needs.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

__all__ = ["ALGORITHMS", "HYPERPARAMS_DIR", "RunConfig", "hyperparams_path", "load_hyperparams", "recipe", "resolve"]

HYPERPARAMS_DIR = Path(__file__).resolve().parent / "hyperparams"
ALGORITHMS = ("ppo", "sac", "td3", "tqc", "ppo_lstm")  # ppo_lstm: sb3-contrib's RecurrentPPO (rl-zoo's name)
RESERVED = (
    "n_timesteps",
    "policy",
    "n_envs",
    "normalize",
    "policy_kwargs",
    "env_kwargs",
    "env_wrapper",
    "residual",
    "residual_scale",
    "frame_stack",
    "past_action",
)
VEC_ENVS = ("dummy", "subproc", "batch")


@dataclass
class RunConfig:
    env_id: str
    algo: str
    seed: int = 0
    n_timesteps: int = 100_000
    policy: str = "MlpPolicy"
    n_envs: int = 1
    normalize: dict | None = None  # VecNormalize kwargs, None: no normalization
    policy_kwargs: dict = field(default_factory=dict)
    env_kwargs: dict = field(default_factory=dict)
    algo_kwargs: dict = field(default_factory=dict)
    vec_env: str = "dummy"
    device: str = "cpu"
    eval_freq: int = 10_000  # environment steps between evaluations (all envs together)
    n_eval_episodes: int = 3
    checkpoint_freq: int = 50_000  # environment steps between checkpoints
    # the env's whole resolved config (defaults included) it was trained in; None for a non-gaitgym id
    env_config: dict | None = None
    # a residual policy: the baseline whose actions the learned part corrects, and the share of the
    # action range a correction spans (gaitgym.policies.residual)
    residual: str | None = None
    residual_scale: float = 0.2
    # a tuned base's parameters when the run started (filled in from policies/tuned/; a run resumed
    # or a model scored after the record was tuned again is refused: policies.residual.make_base)
    residual_params: dict | None = None
    # observation history (gaitgym.policies.history): the last frame_stack observations, each with
    # the action taken before it where past_action
    frame_stack: int = 1
    past_action: bool = False

    def __post_init__(self):
        if self.algo not in ALGORITHMS:
            raise ValueError(f"unknown algorithm {self.algo!r}; allowed: {list(ALGORITHMS)}")
        if self.vec_env not in VEC_ENVS:
            raise ValueError(f"unknown vec env {self.vec_env!r}; allowed: {list(VEC_ENVS)}")
        for name in ("n_timesteps", "n_envs", "eval_freq", "n_eval_episodes", "checkpoint_freq"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int) or value < 1:
                raise ValueError(f"{name} must be a positive integer, got {value!r}")
        if isinstance(self.residual_scale, bool) or not isinstance(self.residual_scale, (int, float)) or not 0 < self.residual_scale <= 2:
            raise ValueError(f"residual_scale must be a number in (0, 2], got {self.residual_scale!r}")
        from gaitgym.policies.history import check_frame_stack

        check_frame_stack(self.frame_stack)
        if not isinstance(self.past_action, bool):
            raise ValueError(f"past_action must be true or false, got {self.past_action!r}")
        if self.residual is not None:
            from gaitgym.policies import baseline_names

            names = baseline_names(self.env_id)
            if self.residual not in names:
                raise ValueError(f"residual base {self.residual!r} is not a baseline of {self.env_id}; allowed: {names}")
            if self.residual_params is None:
                from gaitgym.policies.residual import base_params

                self.residual_params = base_params(self.residual, self.env_id)

    def model_record(self) -> dict[str, Any]:
        """What a model trained from this config depends on, as plain data; its zips carry it
        (:func:`~gaitgym.training.storage.save_model`) and loaders refuse a record that disagrees."""
        from gaitgym.policies import canonical_id, interface_of

        return {
            "env_id": canonical_id(self.env_id), "algo": self.algo, "policy": self.policy, "policy_kwargs": self.policy_kwargs,
            "residual": self.residual, "residual_scale": self.residual_scale,
            "residual_params": self.residual_params,
            "frame_stack": self.frame_stack, "past_action": self.past_action,
            "interface": interface_of(self.env_id, self.env_config or {}),
        }  # fmt: skip

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)

    def save(self, path: Path) -> None:
        from gaitgym.training.storage import atomic_write

        atomic_write(Path(path), yaml.safe_dump(self.to_dict(), sort_keys=False).encode())  # never torn, even by a signal

    @classmethod
    def load(cls, path: Path) -> RunConfig:
        try:
            data = yaml.safe_load(Path(path).read_text())
        except (OSError, yaml.YAMLError) as exc:
            raise ValueError(f"cannot read run config {path}: {exc}") from None
        if not isinstance(data, dict):
            raise ValueError(f"run config {path} is not a mapping")
        known = {f.name for f in dataclasses.fields(cls)}
        unknown = sorted(set(data) - known)
        if unknown:
            raise ValueError(f"run config {path} has unknown keys {unknown}; allowed: {sorted(known)}")
        from gaitgym.policies import checked_env_id

        checked_env_id(data.get("env_id"), f"run config {path}")  # resuming makes it: no module import from a file
        return cls(**data)


def recipe(cfg: RunConfig) -> dict[str, Any]:
    """What makes two runs "the same recipe, another seed": the config without its seed, with the
    recorded env config completed by today's defaults.  An env option added after a run was
    trained is absent from its record; it trained as that option's default does now (a new option
    defaults to the old behaviour), so the run still counts as the recipe it was."""
    data = cfg.to_dict()
    data.pop("seed")
    if data["env_config"] is not None:
        today = resolved_env_config(cfg.env_id, cfg.env_kwargs or {}) or {}
        data["env_config"] = _with_defaults(data["env_config"], today)
    return data


def _with_defaults(recorded, today):
    if not (isinstance(recorded, dict) and isinstance(today, dict)):
        return recorded
    return {**{k: v for k, v in today.items() if k not in recorded}, **{k: _with_defaults(v, today.get(k)) for k, v in recorded.items()}}


def hyperparams_path(algo: str) -> Path:
    """The installed ``<algo>.yml`` (``sweep`` for the search spaces); also what rl-zoo3's
    ``--conf-file`` takes (``gaitgym hyperparams ppo --path``)."""
    if algo not in (*ALGORITHMS, "sweep"):
        raise ValueError(f"unknown algorithm {algo!r}; allowed: {[*ALGORITHMS, 'sweep']}")
    return HYPERPARAMS_DIR / f"{algo}.yml"


def load_hyperparams(algo: str, env_id: str, path: Path | None = None) -> dict:
    """The entry for ``env_id`` (or ``default``) in ``<algo>.yml``."""
    if algo not in ALGORITHMS:
        raise ValueError(f"unknown algorithm {algo!r}; allowed: {list(ALGORITHMS)}")
    path = Path(path) if path else hyperparams_path(algo)
    try:
        table = yaml.safe_load(path.read_text()) or {}
    except (OSError, yaml.YAMLError) as exc:
        raise ValueError(f"cannot read hyperparameters {path}: {exc}") from None
    key = env_id.split(":", 1)[-1]
    if key not in table and "default" not in table:
        raise ValueError(f"{path} has no entry for {key} and no 'default' entry")
    return dict(table.get(key, table.get("default")))


def resolve(
    env_id: str,
    algo: str,
    seed: int = 0,
    timesteps: int | None = None,
    n_envs: int | None = None,
    vec_env: str | None = None,
    env_kwargs: dict | None = None,
    device: str | None = None,
    hyperparams: Path | None = None,
    overrides: dict | None = None,
    residual: str | None = None,
    residual_scale: float | None = None,
    frame_stack: int | None = None,
    past_action: bool | None = None,
    **settings,
) -> RunConfig:
    """Hyperparameters for (env, algo) with command-line values on top.

    The env id and arguments are checked here, before anything is written: an unknown id or a
    bad argument is a ``ValueError`` naming it; the env's resolved config is recorded."""
    hp = load_hyperparams(algo, env_id, hyperparams)
    hp.update(overrides or {})
    env_kwargs = {**(hp.pop("env_kwargs", {}) or {}), **(env_kwargs or {})}
    env_config = resolved_env_config(env_id, env_kwargs)
    normalize = hp.pop("normalize", False)
    normalize = {} if normalize is True else (dict(normalize) if normalize else None)
    n_timesteps, n = hp.pop("n_timesteps", 100_000), hp.pop("n_envs", 1)
    from gaitgym.policies.residual import env_wrappers

    # a residual policy and past actions, in rl-zoo's form (env_wrapper) or as gaitgym's own keys
    yaml_base, yaml_scale, yaml_past = env_wrappers(hp.get("env_wrapper"))
    if yaml_base is None:
        yaml_base, yaml_scale = hp.get("residual"), hp.get("residual_scale", 0.2)
    yaml_past = yaml_past or hp.get("past_action", False)
    cfg = RunConfig(
        env_id=env_id,
        algo=algo,
        seed=int(seed),
        n_timesteps=n_timesteps if timesteps is None else timesteps,
        policy=hp.pop("policy", "MlpPolicy"),
        n_envs=n if n_envs is None else n_envs,
        normalize=normalize,
        policy_kwargs=dict(hp.pop("policy_kwargs", {}) or {}),
        env_kwargs=env_kwargs,
        algo_kwargs={k: v for k, v in hp.items() if k not in RESERVED},
        vec_env=vec_env or "dummy",
        device=device or "cpu",
        env_config=env_config,
        residual=residual if residual is not None else yaml_base,
        residual_scale=float(residual_scale if residual_scale is not None else yaml_scale),
        frame_stack=frame_stack if frame_stack is not None else hp.get("frame_stack", 1),
        past_action=past_action if past_action is not None else yaml_past,
        **settings,
    )
    return cfg


def resolved_env_config(env_id: str, env_kwargs: dict) -> dict | None:
    """The whole config (defaults included) of a gaitgym env made with ``env_kwargs``, as plain
    data; ``None`` for an id without a config class.  Unknown ids and bad arguments raise here."""
    import gymnasium as gym
    from gymnasium.envs.registration import load_env_creator

    import gaitgym
    from gaitgym.envs.core.config import as_dict, configure

    try:
        spec = gym.spec(env_id.split(":", 1)[-1] if env_id.startswith("gaitgym:") else env_id)
    except gym.error.Error as exc:
        raise ValueError(f"unknown env id {env_id!r} ({exc}); gaitgym's ids: {list(gaitgym.ALL_ENV_IDS)}") from None
    entry = load_env_creator(spec.entry_point) if isinstance(spec.entry_point, str) else spec.entry_point
    config_class = getattr(entry, "config_class", None)
    return None if config_class is None else as_dict(configure(config_class, None, env_kwargs))
