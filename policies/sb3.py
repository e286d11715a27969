"""Stable-Baselines3 models behind the policy interface, loaded without running code from their files.

An SB3 ``.zip`` holds the network weights (``policy.pth``, tensors) and a JSON ``data`` entry
whose non-JSON values -- policy class, spaces, schedules -- are cloudpickles: ``PPO.load`` runs
whatever code they name.  gaitgym never decodes them for a model it can describe itself.  The
training record beside the model says what it is:

* a gaitgym run's ``config.yaml`` (beside the model, or one folder up for a checkpoint), or a
  shipped model's ``card.yaml``: algorithm, policy and its keyword arguments, normalization, the
  env arguments (and, for new runs, the env's whole resolved config);
* an rl-baselines3-zoo log folder (``<env>/config.yml`` and ``args.yml`` beside the model), read
  with a YAML loader that builds only plain data (its ``OrderedDict`` tag included).

From that the policy network is rebuilt for the env's observation and action spaces and only the
weights are read (``torch.load(weights_only=True)``).  The normalization statistics are JSON
(:mod:`gaitgym.policies.normalization`).  What can only be restored by unpickling -- a zip
without a record, a policy class outside SB3's aliases, ``vecnormalize.pkl`` statistics -- is
refused with :class:`TrustRequired` unless the caller passes ``trust=True`` (``--trust``).

A model is also refused, naming both values, when it cannot be scored faithfully: trained for
another env id, for other observation or action sizes, or trained with normalization whose
statistics are missing or of another size.
"""

from __future__ import annotations

import io
import json
import sys
import zipfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from gaitgym.policies.normalization import Statistics, load_pickled_statistics, load_statistics, zip_record, zip_statistics

__all__ = [
    "ALGORITHMS",
    "SB3Policy",
    "TrainingRecord",
    "TrustRequired",
    "algorithm_of",
    "model_data",
    "policy_kwargs_for_sb3",
    "refuse_disagreement",
    "run_config",
    "statistics_candidates",
    "trained_env_kwargs",
    "training_record",
]

ALGORITHMS = ("ppo", "sac", "td3", "tqc", "a2c", "ddpg", "ppo_lstm")

_SIGNATURES = (  # parameters stored in the zip's "data" that only one algorithm has
    ("tqc", "top_quantiles_to_drop_per_net"),
    ("td3", "policy_delay"),
    ("sac", "target_entropy"),
    ("ppo", "clip_range"),
    ("a2c", "normalize_advantage"),
)


class TrustRequired(ValueError):
    """A file can only be loaded by unpickling it (which runs any code it holds)."""

    def __init__(self, what: str):
        super().__init__(
            f"{what}; loading it means unpickling, which runs any code the file holds. "
            "Pass --trust (trust=True in Python) only if you trust where the file came from."
        )


def _algorithms():
    import stable_baselines3 as sb3

    algos = {"ppo": sb3.PPO, "sac": sb3.SAC, "td3": sb3.TD3, "a2c": sb3.A2C, "ddpg": sb3.DDPG}
    try:
        import sb3_contrib

        algos["tqc"], algos["ppo_lstm"] = sb3_contrib.TQC, sb3_contrib.RecurrentPPO
    except ImportError:
        pass
    return algos


def policy_kwargs_for_sb3(kwargs: dict) -> dict:
    """Policy keyword arguments from YAML: ``activation_fn: tanh`` becomes ``torch.nn.Tanh``."""
    import torch.nn as nn

    out = dict(kwargs or {})
    if isinstance(out.get("activation_fn"), str):
        name = out["activation_fn"].lower()
        table = {"tanh": nn.Tanh, "relu": nn.ReLU, "elu": nn.ELU, "leaky_relu": nn.LeakyReLU}
        if name not in table:
            raise ValueError(f"unknown activation_fn {name!r}; allowed: {sorted(table)}")
        out["activation_fn"] = table[name]
    return out


# -- what a model is: its training record ------------------------------------------------------
@dataclass(frozen=True)
class TrainingRecord:
    """How a saved model was trained, from a file that holds plain data only."""

    source: str  # "run" (config.yaml), "card" (card.yaml) or "rl-zoo"
    path: Path
    algo: str | None
    env_id: str | None
    policy: str | None = None
    policy_kwargs: dict | None = None  # None: not plain data (an rl-zoo string to evaluate)
    use_sde: bool = False
    env_kwargs: dict = field(default_factory=dict)
    env_config: dict | None = None  # the whole resolved env config (runs since gaitgym 0.1)
    normalize: bool = False  # trained with VecNormalize
    norm_obs: bool | None = None  # ... normalizing observations (VecNormalize's default True); None: not said
    zoo_folder: Path | None = None
    residual: str | None = None  # the baseline a residual policy corrects (gaitgym.policies.residual)
    residual_scale: float = 0.2
    frame_stack: int = 1  # observation history (gaitgym.policies.history)
    past_action: bool = False


class _PlainLoader:
    """YAML loader for rl-zoo's files: plain data plus its ``OrderedDict`` tag, nothing else."""

    @staticmethod
    def load(text: str):
        import yaml

        class Loader(yaml.SafeLoader):
            pass

        def ordered_dict(loader, node):
            (pairs,) = loader.construct_sequence(node, deep=True)
            return {k: v for k, v in pairs}

        Loader.add_constructor("tag:yaml.org,2002:python/object/apply:collections.OrderedDict", ordered_dict)
        return yaml.load(text, Loader=Loader)  # noqa: S506  (a SafeLoader subclass)


def _zoo_folder(path: Path) -> Path | None:
    """rl-zoo saves ``<log>/<env>.zip`` (and ``best_model.zip``) beside ``<log>/<env>/args.yml``;
    where several such folders lie beside a model, the one named as the model is its own, and
    otherwise which one trained it cannot be told: refused rather than guessed."""
    found = sorted(d for d in path.parent.iterdir() if d.is_dir() and (d / "args.yml").is_file() and (d / "config.yml").is_file())
    if len(found) <= 1:
        return found[0] if found else None
    named = [d for d in found if d.name == path.stem]
    if named:
        return named[0]
    raise ValueError(
        f"{path} lies beside {len(found)} rl-baselines3-zoo run folders ({', '.join(d.name for d in found)}): "
        "which one trained it cannot be told; keep the model with its own folder only"
    )


def _zoo_record(path: Path, folder: Path) -> TrainingRecord:
    import yaml

    try:
        args = _PlainLoader.load((folder / "args.yml").read_text()) or {}
        config = _PlainLoader.load((folder / "config.yml").read_text()) or {}
    except yaml.YAMLError as exc:
        raise ValueError(f"cannot read the rl-baselines3-zoo run files in {folder} as plain data: {exc}") from None
    from gaitgym.policies.history import check_frame_stack
    from gaitgym.policies.residual import env_wrappers

    kwargs = config.get("policy_kwargs")
    env_kwargs = {**(args.get("env_kwargs") or {}), **(config.get("env_kwargs") or {})}  # rl-zoo's precedence
    try:  # a residual policy and past actions through rl-zoo's env_wrapper; any other wrapper cannot be rebuilt
        base, scale, past_action = env_wrappers(config.get("env_wrapper"))
        frame_stack = check_frame_stack(config.get("frame_stack") or 1)
    except ValueError as exc:
        raise ValueError(f"{folder / 'config.yml'}: {exc}") from None
    env_id = args.get("env")
    if env_id is not None:
        from gaitgym.policies import checked_env_id

        checked_env_id(env_id, folder / "args.yml", registered=False)
    return TrainingRecord(
        "rl-zoo", folder, args.get("algo"), env_id, config.get("policy", "MlpPolicy"),
        kwargs if isinstance(kwargs, dict) or kwargs is None else None, bool(config.get("use_sde", False)),
        env_kwargs, None, bool(config.get("normalize", False)), None, folder, base, scale, frame_stack, past_action,
    )  # fmt: skip


def _plain_yaml(path: Path):
    """A YAML file as plain data; a Python tag or bad YAML is a ValueError naming the file."""
    import yaml

    try:
        return yaml.safe_load(path.read_text())
    except (OSError, yaml.YAMLError) as exc:
        raise ValueError(f"cannot read {path} as plain YAML data: {str(exc).splitlines()[0]}") from None


def training_record(path: Path | str) -> TrainingRecord | None:
    """The record of a model ``.zip``: its run's ``config.yaml`` (beside it or one folder up), a
    shipped model's ``card.yaml``, or an rl-zoo log folder; ``None`` if there is none."""

    path = Path(path)
    data, source, where = None, None, None
    for folder in (path.parent, path.parent.parent):
        if (folder / "config.yaml").is_file():
            data, source, where = _plain_yaml(folder / "config.yaml") or {}, "run", folder / "config.yaml"
            break
    else:
        if (path.parent / "card.yaml").is_file():
            card = _plain_yaml(path.parent / "card.yaml") or {}
            if not isinstance(card, dict):
                raise ValueError(f"{path.parent / 'card.yaml'} is not a model card (expected a mapping)")
            data, source, where = card.get("hyperparameters") or {}, "card", path.parent / "card.yaml"
        elif (zoo := _zoo_folder(path)) is not None:
            return _zoo_record(path, zoo)
    if data is None:
        return None
    if not isinstance(data, dict):
        raise ValueError(f"{where} is not a training record (expected a mapping)")
    if data.get("env_id") is not None:
        from gaitgym.policies import checked_env_id

        checked_env_id(data["env_id"], where, registered=False)
    return TrainingRecord(
        source, where, data.get("algo"), data.get("env_id"), data.get("policy", "MlpPolicy"), dict(data.get("policy_kwargs") or {}),
        bool((data.get("algo_kwargs") or {}).get("use_sde", False)), dict(data.get("env_kwargs") or {}), data.get("env_config"),
        data.get("normalize") is not None, _norm_obs(data.get("normalize")), None, data.get("residual"),
        float(data.get("residual_scale", 0.2)), int(data.get("frame_stack", 1)), bool(data.get("past_action", False)),
    )  # fmt: skip


def _norm_obs(normalize) -> bool | None:
    """Whether a gaitgym record's ``normalize`` (VecNormalize's kwargs, or None) normalizes observations."""
    return None if not isinstance(normalize, dict) else bool(normalize.get("norm_obs", True))


def run_config(path: Path) -> dict:
    """The raw gaitgym training configuration of a model (run ``config.yaml`` or card's
    hyperparameters); ``{}`` if none."""
    record = training_record(path)
    if record is None or record.source == "rl-zoo":
        return {}
    data = _plain_yaml(record.path) or {}
    return (data.get("hyperparameters") or {}) if record.source == "card" else data


def trained_env_kwargs(path: Path) -> dict:
    """The env arguments a saved model was trained with."""
    record = training_record(path)
    return dict(record.env_kwargs) if record else {}


# -- the zip itself ------------------------------------------------------------------------------
def model_data(path: Path) -> dict:
    """The zip's ``data`` entry as JSON, with its cloudpickled values left encoded (never decoded)."""
    try:
        with zipfile.ZipFile(path) as z:
            return json.loads(z.read("data"))
    except (OSError, KeyError, zipfile.BadZipFile, json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise ValueError(f"{path} is not a Stable-Baselines3 model zip: {exc}") from None


def _space_shape(data: dict, key: str) -> tuple[int, ...] | None:
    entry = data.get(key)
    shape = entry.get("_shape") if isinstance(entry, dict) else None
    return tuple(int(n) for n in shape) if isinstance(shape, list) else None


def algorithm_of(path: Path) -> str:
    """The algorithm that saved an SB3 ``.zip``: from its training record or its stored parameters."""
    record = training_record(path)
    if record is not None and record.algo in ALGORITHMS:
        return record.algo
    data = model_data(path)
    for name, key in _SIGNATURES:
        if key in data:
            return name
    raise ValueError(f"cannot tell which algorithm saved {path}; known: {list(ALGORITHMS)}")


def statistics_candidates(path: Path, suffix: str) -> list[Path]:
    """Where the statistics of a model are: ``<stem>_vecnormalize``, a checkpoint's
    ``model_vecnormalize_<n>_steps``, or ``vecnormalize`` beside it (``suffix`` .json or .pkl)."""
    return [
        path.with_name(f"{path.stem}_vecnormalize{suffix}"),
        path.with_name(path.stem.replace("model_", "model_vecnormalize_", 1) + suffix),
        path.with_name(f"vecnormalize{suffix}"),
    ]


def _load_weights(path: Path, policy) -> None:
    import torch

    try:
        with zipfile.ZipFile(path) as z:
            raw = z.read("policy.pth")
        state = torch.load(io.BytesIO(raw), map_location="cpu", weights_only=True)
    except KeyError:
        raise ValueError(f"{path} holds no policy.pth (the network weights)") from None
    except Exception as exc:  # noqa: BLE001  (torch's restricted unpickler raises several kinds)
        raise ValueError(f"{path}: policy.pth is not plain tensors ({type(exc).__name__}: {exc}); refusing to load it") from None
    try:
        policy.load_state_dict(state)
    except (RuntimeError, TypeError, AttributeError) as exc:
        raise ValueError(f"{path}: the weights do not fit the policy its training record describes: {exc}") from None


class SB3Policy:
    """A trained policy: its SB3 network, frozen normalization statistics (never updated) and its
    memory of the episode (past action, frame stack, recurrent state: :class:`~gaitgym.policies.history.History`),
    cleared by ``reset``."""

    def __init__(self, policy, statistics: Statistics | None = None, name: str = "sb3", history=None):
        from gaitgym.policies.history import History

        self.policy = policy
        self.statistics = statistics
        self.name = name
        self.history = history if history is not None else History(policy.action_space.shape[0])

    @classmethod
    def load(cls, path, env, env_id: str | None = None, name: str | None = None, trust: bool = False) -> SB3Policy:
        """Load ``path`` (an SB3 ``.zip``) for ``env``; see the module docstring for what is refused."""
        path = Path(path)
        if not path.is_file():
            raise FileNotFoundError(f"no model file {path}")
        env_id = env_id or getattr(getattr(env, "spec", None), "id", None)
        obs_space, act_space = env.observation_space, env.action_space
        data = model_data(path)
        record = training_record(path)
        own = zip_record(path) or {}
        _check_agrees(path, own, record)
        from gaitgym.policies.history import History, stacked_space
        from gaitgym.policies.residual import augmented_space

        if record is not None and record.residual:  # the learned part also sees the base controller's action
            obs_space = augmented_space(obs_space, act_space)
        if record is not None and record.past_action:  # ... and the action it took before
            obs_space = augmented_space(obs_space, act_space)
        history = History(act_space.shape[0], record.frame_stack if record else 1, record.past_action if record else False)
        input_space = stacked_space(obs_space, history.frame_stack)  # what the network sees
        _check_fits(path, data, record, own, env_id, input_space.shape, act_space.shape)
        policy_class = _alias(record) if record is not None and record.policy_kwargs is not None else None
        if policy_class is not None:  # rebuilt from the record: only the weights are read
            kwargs = policy_kwargs_for_sb3(record.policy_kwargs)
            if record.use_sde:  # (the algorithms pass it to the policies that have it; False is their default)
                kwargs.setdefault("use_sde", True)
            policy = policy_class(input_space, act_space, lambda _: 0.0, **kwargs)
            _load_weights(path, policy)
        elif trust:
            policy = _algorithms()[algorithm_of(path)].load(path, device="cpu").policy
        else:
            why = "it has no gaitgym or rl-zoo training record beside it" if record is None else (
                f"its training record {record.path} does not describe the policy as plain data")  # fmt: skip
            raise TrustRequired(f"{path}: {why}, so its policy class and spaces are known only from the zip's pickled entries")
        policy.set_training_mode(False)
        statistics = _statistics(path, record, own, obs_space.shape, trust)
        learned = cls(policy, statistics, name or path.parent.name, history)
        if record is not None and record.residual:
            from gaitgym.policies.residual import ResidualPolicy, make_base

            base = make_base(record.residual, env, env_id, own.get("residual_params"))
            return ResidualPolicy(base, learned, record.residual_scale, learned.name)
        return learned

    def reset(self, seed: int | None = None) -> None:
        self.history.reset()

    def _normalize(self, obs: np.ndarray) -> np.ndarray:
        if self.statistics is not None and self.statistics.norm_obs:
            return self.statistics.normalize(obs).astype(np.float32)
        return obs

    def predict(self, obs, state=None, episode_start=None, deterministic: bool = True):
        """The action for ``obs``; the episode's memory is this policy's own (``state`` and
        ``episode_start``, where given, are a caller's recurrent state and override it)."""
        h = self.history
        x = h.inputs(obs, self._normalize)
        if state is None:
            state = h.state
        if episode_start is None:
            episode_start = np.full(x.shape[:-1] or (1,), h.episode_start)
        action, state = self.policy.predict(x, state=state, episode_start=episode_start, deterministic=deterministic)
        h.advance(action, state)
        return action, state


def _alias(record: TrainingRecord):
    """The SB3 policy class a record names (``MlpPolicy`` of its algorithm), or None."""
    algo = _algorithms().get(record.algo) if record.algo in ALGORITHMS else None
    return None if algo is None else algo.policy_aliases.get(record.policy)


# what a gaitgym model zip's own record says (training/storage.py) against its training record's field
_OWN_FIELDS = (("algo", "algo"), ("policy", "policy"), ("policy_kwargs", "policy_kwargs"), ("residual", "residual"),
               ("residual_scale", "residual_scale"), ("frame_stack", "frame_stack"), ("past_action", "past_action"))  # fmt: skip


def _check_agrees(path: Path, own: dict, record: TrainingRecord | None) -> None:
    """The model zip's own record is the authority: a ``config.yaml`` or card that says otherwise
    (edited, or another run's) is refused, naming the field and both values."""
    if record is None or record.source == "rl-zoo":
        return
    from gaitgym.policies import canonical_id, plain_value

    said = {name: getattr(record, attr) for name, attr in _OWN_FIELDS}
    if record.env_id is not None:
        said["env_id"] = canonical_id(record.env_id)
    refuse_disagreement(record.path, path, {k: (v, own[k]) for k, v in said.items() if k in own and plain_value(v) != plain_value(own[k])})


def refuse_disagreement(record_path: Path, path: Path, wrong: dict) -> None:
    """Raise, naming each field, where a training record says ``{field: (said, trained)}`` otherwise than the model's own."""
    if wrong:
        detail = ", ".join(f"{k}={have!r} where the model was trained with {want!r}" for k, (have, want) in wrong.items())
        raise ValueError(f"{record_path} disagrees with the model it describes ({Path(path).name}'s own record): {detail}; "
                         "refusing to score it")  # fmt: skip


def _check_fits(path, data, record, own, env_id, obs_shape, act_shape) -> None:
    from gaitgym.policies import canonical_id

    trained_id = own.get("env_id") or (record.env_id if record is not None else None)
    if trained_id and env_id and canonical_id(trained_id) != canonical_id(env_id):
        raise ValueError(f"{path} was trained on {canonical_id(trained_id)}, not {canonical_id(env_id)}: evaluate it there")
    for what, key, have in (("observations", "observation_space", obs_shape), ("actions", "action_space", act_shape)):
        want = _space_shape(data, key)
        if want is not None and want != tuple(have):
            raise ValueError(
                f"{path} was trained with {what} of shape {want}, but this {env_id or 'env'} has {tuple(have)}: "
                "make the env with the arguments it was trained with (its config.yaml / card.yaml env_kwargs)"
            )


_UNSAID = object()


def _statistics(path: Path, record: TrainingRecord | None, own: dict, obs_shape, trust: bool) -> Statistics | None:
    """The statistics to score ``path`` with: the zip's own, else a file beside it -- never one that
    disagrees with the model's own record (its fingerprint, or "trained on raw observations"), nor
    one beside a model its training record says was trained without normalization."""
    inside = zip_statistics(path)  # a gaitgym-written zip carries its own
    expected = own.get("normalization", _UNSAID)  # a fingerprint, None (raw observations) or unsaid (an older zip)
    found = next((c for c in statistics_candidates(path, ".json") if c.is_file()), None)
    pickles = [c for c in statistics_candidates(path, ".pkl") if c.is_file()]
    if record is not None and record.zoo_folder is not None and (record.zoo_folder / "vecnormalize.pkl").is_file():
        pickles.append(record.zoo_folder / "vecnormalize.pkl")
    beside = found or (pickles[0] if pickles else None)
    raw = expected is None or (expected is _UNSAID and record is not None and not record.normalize)
    if inside is None and beside is not None and raw:
        why = "its own record" if expected is None else record.path.name
        raise ValueError(f"{path} was trained on raw observations ({why}), but normalization statistics lie beside it ({beside}): "
                         "they belong to another model; remove them rather than score it with them")  # fmt: skip
    if inside is not None and found is not None and load_statistics(found).fingerprint() != inside.fingerprint():
        raise ValueError(f"{found} beside {path} holds other normalization statistics than the model carries: "
                         "it belongs to another model; remove it")  # fmt: skip
    stats = inside
    if stats is None and found is not None:
        stats = load_statistics(found)
    elif stats is None and pickles:
        if not trust:
            raise TrustRequired(f"the normalization statistics of {path} are a pickle ({pickles[0]})")
        stats = load_pickled_statistics(pickles[0])
    if stats is not None and stats.obs_mean.shape != tuple(obs_shape):
        raise ValueError(
            f"the normalization statistics of {path} are for observations of shape {stats.obs_mean.shape}, the env gives {tuple(obs_shape)}"
        )
    if stats is not None and isinstance(expected, str) and stats.fingerprint() != expected:
        where = f"inside {path}" if stats is inside else f"beside {path} ({beside})"
        raise ValueError(f"the normalization statistics {where} are not the ones the model was trained with (their fingerprint "
                         "differs from its own record's): altered, or another model's; refusing to score it")  # fmt: skip
    if stats is not None and record is not None and record.norm_obs is not None and stats.norm_obs != record.norm_obs:
        raise ValueError(f"{record.path} says norm_obs={record.norm_obs}, but the statistics of {path} say norm_obs={stats.norm_obs}: "
                         "one of them was altered; refusing to score it")  # fmt: skip
    if stats is None and record is not None and record.normalize:
        looked = ", ".join(c.name for c in statistics_candidates(path, ".json"))
        raise ValueError(
            f"{path} was trained with observation normalization ({record.path.name}) but its statistics are missing "
            f"(neither in the zip nor as {looked} beside it): scored on raw observations it would be mis-scored"
        )
    if stats is None and record is None:
        print(f"warning: {path} has no training record and no normalization statistics; scoring it on raw observations",
              file=sys.stderr)  # fmt: skip
    return stats
