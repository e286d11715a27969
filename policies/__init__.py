"""Policies: classical baselines per env and adapters for learned (SB3) models.

``make_policy(spec, env)`` resolves a baseline name, a tuned baseline (``<baseline>_tuned``, from
the records shipped in ``policies/tuned/<EnvName>/``, or a record ``.yaml`` that ``gaitgym tune``
wrote), a run directory or a model ``.zip``.
"""

from __future__ import annotations

from pathlib import Path

from gymnasium.envs.registration import load_env_creator

from gaitgym.policies.ankle import ComputedTorque, IKPlayback, SlidingMode, TaskSpacePD
from gaitgym.policies.base import Controller, ZeroPolicy
from gaitgym.policies.biped import BalancePD
from gaitgym.policies.biped import IKPlayback as BipedIKPlayback
from gaitgym.policies.compass import HipSwingPolicy
from gaitgym.policies.pelvis import (
    FootIKPlayback,
    OptimalSwing,
    OptimalSwingInformed,
    OptimalSwingNoGround,
    OptimalSwingUnbounded,
    PelvisPD,
)
from gaitgym.policies.pelvis import SlidingMode as PelvisSlidingMode
from gaitgym.policies.prosthesis import IndependentPD, ServoPlayback
from gaitgym.policies.prosthesis import SlidingMode as RigSlidingMode

__all__ = [
    "BASELINES",
    "Controller",
    "ZeroPolicy",
    "baseline_names",
    "canonical_id",
    "checked_env_id",
    "competing_baselines",
    "interface_kwargs",
    "interface_mismatch",
    "interface_of",
    "known_env_id",
    "plain_value",
    "make_policy",
    "model_path",
    "pretrained_path",
    "tuned_baseline",
    "tuned_records",
]

BASELINES = {
    "gaitgym/BionicAnkle-v0": {
        "zero": ZeroPolicy,
        "ik_playback": IKPlayback,
        "pd": TaskSpacePD,
        "smc": SlidingMode,
        "computed_torque": ComputedTorque,
    },
    "gaitgym/Biped-v0": {
        "ik_playback": BipedIKPlayback,
        "pd": BalancePD,
    },
    "gaitgym/CompassGait-v0": {
        "zero": ZeroPolicy,
        "hipswing": HipSwingPolicy,
    },
    "gaitgym/PelvisSwingAssist-v0": {
        "zero": ZeroPolicy,
        "ik_playback": FootIKPlayback,
        "pd": PelvisPD,
        "smc": PelvisSlidingMode,
        "optimal": OptimalSwing,
        "optimal_informed": OptimalSwingInformed,
        "optimal_unbounded": OptimalSwingUnbounded,
        "optimal_no_ground": OptimalSwingNoGround,
    },
    "gaitgym/ProsthesisRig-v0": {
        "zero": ZeroPolicy,
        "ik_playback": ServoPlayback,
        "pd": IndependentPD,
        "smc": RigSlidingMode,
    },
}

PRETRAINED_DIR = Path(__file__).resolve().parent / "pretrained"
TUNED_DIR = Path(__file__).resolve().parent / "tuned"
TUNED_SUFFIX = "_tuned"


def tuned_records(env_id: str) -> dict[str, Path]:
    """{``<baseline>_tuned``: its shipped record} of an env (``policies/tuned/<EnvName>/<baseline>.yaml``)."""
    folder = TUNED_DIR / canonical_id(env_id).split("/")[-1]
    known = BASELINES.get(canonical_id(env_id), {})
    return {f"{p.stem}{TUNED_SUFFIX}": p for p in sorted(folder.glob("*.yaml")) if p.stem in known} if folder.is_dir() else {}


def _is_record(spec) -> bool:
    return str(spec).endswith((".yaml", ".yml"))


def canonical_id(env_id: str) -> str:
    """``gaitgym:gaitgym/X-v0`` -> ``gaitgym/X-v0``."""
    return env_id.split(":", 1)[1] if ":" in env_id else env_id


def checked_env_id(value, where, registered: bool = True) -> str:
    """An env id read from a file ``where`` (a run's ``config.yaml``, a card, an rl-zoo
    ``args.yml``), as gaitgym itself writes one: an id without a module prefix, or ``gaitgym:``
    and one of gaitgym's ids -- ``gymnasium.make`` imports the module named before a ``:``, so an
    id from a file must not name one.  ``registered``: the id must also be registered (it is about
    to be made).  Anything else is refused, naming the file and what is allowed."""
    import gymnasium as gym

    from gaitgym.envs import ALL_ENV_IDS

    allowed = f"a registered env id, e.g. one of gaitgym's {list(ALL_ENV_IDS)} (optionally as 'gaitgym:<id>')"
    if not isinstance(value, str) or not value:
        raise ValueError(f"{where}: env_id {value!r} is not an env id; allowed: {allowed}")
    module, _, rest = value.rpartition(":")
    if module and (module != "gaitgym" or rest not in ALL_ENV_IDS):
        raise ValueError(f"{where}: env_id {value!r} names a module to import ({module!r}); refused, as gaitgym writes no such id. "
                         f"Allowed: {allowed}")  # fmt: skip
    if registered and rest not in gym.registry:
        raise ValueError(f"{where}: env_id {value!r} is not registered; allowed: {allowed}")
    return value


def known_env_id(value: str) -> str:
    """``value`` if it is a registered env id (optionally ``gaitgym:``-prefixed), else a ValueError
    that suggests the nearest of gaitgym's ids and lists them."""
    import difflib

    import gymnasium as gym

    import gaitgym  # noqa: F401  (registers the ids)
    from gaitgym.envs import ALL_ENV_IDS

    if isinstance(value, str) and canonical_id(value) in gym.registry and (":" not in value or value.startswith("gaitgym:")):
        return value
    candidates = [*ALL_ENV_IDS, *(i.split("/")[-1] for i in ALL_ENV_IDS)]
    near = difflib.get_close_matches(canonical_id(str(value)), candidates, n=1, cutoff=0.6)
    hint = f"did you mean {next(i for i in ALL_ENV_IDS if i.endswith(near[0]))!r}? " if near else ""
    raise ValueError(f"unknown env id {value!r}; {hint}gaitgym's ids: {list(ALL_ENV_IDS)}")


def baseline_names(env_id: str) -> list[str]:
    """The env's baselines, each followed by its tuned version where one is shipped."""
    tuned = tuned_records(env_id)
    out = []
    for name in BASELINES.get(canonical_id(env_id), {}):
        out += [name] + ([name + TUNED_SUFFIX] if name + TUNED_SUFFIX in tuned else [])
    return out


def competing_baselines(env_id: str) -> list[str]:
    """The baselines that solve the env's task as posed, tuned ones included: not the ablations (a
    class with ``ablation = True`` drops one of its constraints, e.g. the pelvis swivel bound),
    which are shown beside them but do not set the bar a learned policy is measured against."""
    classes = BASELINES.get(canonical_id(env_id), {})
    return [n for n in baseline_names(env_id) if not getattr(classes[n.removesuffix(TUNED_SUFFIX)], "ablation", False)]


def pretrained_path(env_id: str) -> Path | None:
    """The shipped trained model of an env, if any (``policies/pretrained/<name>/model.zip``)."""
    path = PRETRAINED_DIR / canonical_id(env_id).split("/")[-1] / "model.zip"
    return path if path.is_file() else None


def model_path(spec: str, env_id: str) -> Path | None:
    """The SB3 ``.zip`` a spec names (``pretrained``, a run directory or a ``.zip``); ``None`` for a
    baseline name."""
    env_id = canonical_id(env_id)
    baselines = {**BASELINES.get(env_id, {}), **tuned_records(env_id)}
    if spec in baselines:
        return None
    if _is_record(spec):  # a tuned baseline's record
        if not Path(spec).is_file():
            raise FileNotFoundError(f"no tuned record {spec} (looked from {Path.cwd()})")
        return None
    if spec == "pretrained":
        path = pretrained_path(env_id)
        if path is None:
            raise ValueError(f"no pretrained policy is shipped for {env_id}")
        return path
    path = Path(spec)
    if not path.exists() and (path.suffix == ".zip" or len(path.parts) > 1):  # a path, not a name: say it is missing
        raise FileNotFoundError(f"no run directory or model file {spec} (looked from {Path.cwd()})")
    if path.is_dir():
        # a gaitgym run, a shipped folder, or an rl-zoo log folder (<env>.zip beside <env>/args.yml)
        zoo = [f"{d.name}.zip" for d in sorted(path.iterdir()) if (d / "args.yml").is_file()]
        for candidate in ("best_model.zip", "final_model.zip", "model.zip", *zoo):
            if (path / candidate).is_file():
                return path / candidate
        raise FileNotFoundError(f"run directory {path} holds no best_model.zip, final_model.zip or model.zip")
    if path.suffix == ".zip":
        return path
    import difflib

    allowed = [*baselines, "pretrained", "<run dir>", "<model.zip>", "<tuned record.yaml>"]
    near = difflib.get_close_matches(spec, [*baselines, "pretrained"], n=1, cutoff=0.6)
    hint = f"did you mean {near[0]!r}? " if near else ""
    raise ValueError(f"unknown policy {spec!r} for {env_id} (neither a baseline nor a file or folder); {hint}allowed: {allowed}")


def _config_class(env_id: str):
    import gymnasium as gym

    import gaitgym  # noqa: F401  (registers the ids)

    entry = gym.spec(env_id).entry_point
    return getattr(load_env_creator(entry) if isinstance(entry, str) else entry, "config_class", None)


def interface_of(env_id: str, env_config: dict) -> dict:
    """The interface fields (config fields declared ``interface=True``) of a resolved env config."""
    from gaitgym.envs.core.config import interface_fields

    cls = _config_class(canonical_id(env_id))
    return {} if cls is None else {k: env_config[k] for k in interface_fields(cls) if k in env_config}


def interface_kwargs(spec: str, env_id: str) -> dict:
    """The env arguments a trained policy depends on (config fields declared ``interface=True``,
    such as an action mode), as it was trained -- every one of them, defaults included; ``{}`` for
    baselines and for models without a training record.  Evaluate it in an env made with these.

    New runs record the env's whole resolved config (``env_config``); for older records the
    fields not in their ``env_kwargs`` had the config's defaults."""
    from gaitgym.envs.core.config import as_dict, interface_fields
    from gaitgym.policies.normalization import zip_record
    from gaitgym.policies.sb3 import refuse_disagreement, training_record

    path = model_path(spec, env_id)
    cls = _config_class(canonical_id(env_id))
    if path is None or cls is None:
        return {}
    record, own = training_record(path), zip_record(path) or {}
    if record is None:
        return dict(own.get("interface") or {})
    trained = record.env_config or {**as_dict(cls()), **record.env_kwargs}
    described = {k: trained[k] for k in interface_fields(cls) if k in trained}
    if isinstance(own.get("interface"), dict):  # the model's own record is the authority; an edited file is refused
        refuse_disagreement(record.path, path, interface_mismatch(own["interface"], described))
        return dict(own["interface"])
    return described


def make_policy(spec: str, env, env_id: str | None = None, trust: bool = False):
    """A policy for ``env`` from a baseline name, ``pretrained``, a run directory or a ``.zip``.

    A trained policy must run in an env configured as in training where that changes what actions
    or observations mean (:func:`interface_kwargs`); otherwise this raises ``ValueError``.  Files
    that can only be loaded by unpickling need ``trust=True`` (:mod:`gaitgym.policies.sb3`)."""
    env_id = canonical_id(env_id or env.spec.id)
    baselines = BASELINES.get(env_id, {})
    if spec in baselines:
        return baselines[spec](env)
    tuned = tuned_records(env_id)
    if spec in tuned or _is_record(spec):
        return tuned_baseline(tuned.get(spec, spec), env, env_id)
    from gaitgym.envs.core.config import as_dict
    from gaitgym.extras import require

    path = model_path(spec, env_id)
    require("train", f"the learned policy {spec!r}")
    from gaitgym.policies.sb3 import SB3Policy

    config = getattr(env.unwrapped, "config", None)
    wrong = interface_mismatch(interface_kwargs(spec, env_id), as_dict(config) if config is not None else {})
    if wrong:
        detail = ", ".join(f"{k}={have!r} (trained with {want!r})" for k, (have, want) in wrong.items())
        needed = {k: want for k, (_, want) in wrong.items()}
        raise ValueError(f"policy {spec} cannot run in an env with {detail}: make the env with {needed}")
    return SB3Policy.load(path, env, env_id, name="pretrained" if spec == "pretrained" else None, trust=trust)


def tuned_baseline(record_path, env, env_id: str):
    """The baseline of a tuned record with its tuned parameters, named ``<baseline>_tuned``."""
    from gaitgym.policies.base import constructor_kwargs
    from gaitgym.training.tune import load_record

    record = load_record(record_path, env_id)
    policy = BASELINES[canonical_id(env_id)][record["baseline"]](env, **constructor_kwargs(record["params"]))
    policy.name = record["baseline"] + TUNED_SUFFIX
    return policy


def plain_value(value):
    """A config value as YAML and JSON spell it alike: tuples are lists, integers floats, mappings
    compared entry by entry -- so a record written by one and read by the other compares equal."""
    if isinstance(value, dict):
        return {k: plain_value(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [plain_value(v) for v in value]
    return float(value) if isinstance(value, int) and not isinstance(value, bool) else value


def interface_mismatch(needed: dict, have: dict) -> dict:
    """``{name: (have, needed)}`` for the arguments in both that differ (:func:`plain_value`)."""
    return {k: (have[k], v) for k, v in needed.items() if k in have and plain_value(have[k]) != plain_value(v)}
