"""Per-episode randomization of config fields (``gym.make(id, randomize={...})``).

``randomize`` maps config fields to distributions; at every ``reset`` the env draws one value of
each from its seeded generator (in the order of the field names), validates the episode's
config and simulates it.  Forms:

* ``[low, high]`` or ``{"uniform": [low, high]}`` -- uniform (integers: each of low ... high);
* ``{"loguniform": [low, high]}`` -- uniform in log (low > 0);
* ``{"normal": [mean, std]}`` -- Gaussian, clipped into the field's allowed range;
* ``{"choice": [v1, v2, ...]}`` -- one of the values, equally likely.

Only fields declared ``randomizable=True`` qualify -- those that describe the subject, device,
treadmill or sensing and that MuJoCo can change without recompiling the model -- plus one group of
a ``kind="groups"`` field (``"observation_noise.theta"``).  Anything else, geometry in particular,
is refused with the list of randomizable fields.  Every form is checked at construction: its
values must lie in the field's range and give a valid config (e.g. a swing duration that the
control period divides).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping

import numpy as np

__all__ = ["KINDS", "episode_config", "parse_randomize", "plain_randomize", "sample"]

KINDS = ("uniform", "loguniform", "normal", "choice")
_GENERIC = 0.3819660112501051  # the golden section: an interior point that no grid of round values holds


def _fields(config) -> dict[str, dataclasses.Field]:
    return {f.name: f for f in dataclasses.fields(config) if f.init}


def _target(config, name: str):
    """(field, group or None) that a randomize key names, or a ValueError listing what qualifies."""
    fields = _fields(config)
    owner = type(config).__name__
    base, _, group = name.partition(".")
    f = fields.get(base)
    allowed = sorted(n for n, g in fields.items() if g.metadata.get("randomizable"))
    allowed += [f"{n}.<group>" for n, g in fields.items() if g.metadata.get("kind") == "groups"]
    if f is None or (group and f.metadata.get("kind") != "groups") or (not group and not f.metadata.get("randomizable")):
        why = "is not a parameter" if f is None else "cannot be drawn per episode (it changes the model's geometry, "\
              "the meaning of actions or observations, or the reward)"  # fmt: skip
        raise ValueError(f"{owner}.randomize: {name!r} {why}; randomizable: {allowed}")
    return f, group or None


def _is_int(config, f) -> bool:
    import typing

    from gaitgym.envs.core.config import _base_type

    return _base_type(typing.get_type_hints(type(config)).get(f.name)) is int


def _numbers(value, what: str) -> tuple[float, ...]:
    if not isinstance(value, (list, tuple)) or not value:
        raise ValueError(f"{what} must be a non-empty list of numbers, got {value!r}")
    out = []
    for v in value:
        try:
            finite = not isinstance(v, bool) and isinstance(v, (int, float, np.integer, np.floating)) and math.isfinite(v)
        except OverflowError:  # an integer past float range
            finite = False
        if not finite:
            raise ValueError(f"{what} must be finite numbers, got {v!r}")
        out.append(float(v))
    return tuple(out)


def parse_randomize(config, spec) -> tuple[tuple[str, str, tuple[float, ...]], ...]:
    """Validate ``spec`` for ``config`` (its class and nominal values): sorted (name, kind, params)."""
    owner = type(config).__name__
    if isinstance(spec, tuple) and all(isinstance(i, tuple) and len(i) == 3 for i in spec):
        spec = {name: {kind: list(params)} for name, kind, params in spec}
    if not isinstance(spec, Mapping):
        raise ValueError(f"{owner}.randomize must map field names to distributions, e.g. {{'robot_mass': [40, 100]}}, got {spec!r}")
    items = []
    strange = [k for k in spec if not isinstance(k, str)]
    if strange:
        raise ValueError(f"{owner}.randomize: keys are field names (strings), got {strange[0]!r}")
    for name in sorted(spec):
        form = spec[name]
        what = f"{owner}.randomize[{name!r}]"
        f, group = _target(config, name)
        if isinstance(form, Mapping):
            if len(form) != 1 or next(iter(form)) not in KINDS:
                raise ValueError(f"{what} must be [low, high] or one of {{{', '.join(KINDS)}: ...}}, got {form!r}")
            kind, params = next(iter(form.items()))
        else:
            kind, params = "uniform", form
        params = _numbers(params, what)
        if kind in ("uniform", "loguniform", "normal") and len(params) != 2:
            raise ValueError(f"{what}: {kind} takes two numbers, got {list(params)}")
        if kind in ("uniform", "loguniform") and params[0] > params[1]:
            raise ValueError(f"{what}: low {params[0]:g} exceeds high {params[1]:g}")
        if kind == "loguniform" and params[0] <= 0:
            raise ValueError(f"{what}: loguniform needs low > 0, got {params[0]}")
        if kind == "normal" and params[1] < 0:
            raise ValueError(f"{what}: the standard deviation must be >= 0, got {params[1]}")
        # every value the form can give must make a valid config (the field's range, cross-field checks)
        # (and a continuous form's generic interior value: a field whose valid values are a grid --
        # a swing duration the control period divides -- refuses it here, not at the first reset)
        probes = params if kind == "choice" else (params[0], params[1]) if kind != "normal" else (params[0],)
        if kind in ("uniform", "loguniform") and not _is_int(config, f) and params[1] > params[0]:
            probes = probes + (params[0] + _GENERIC * (params[1] - params[0]),)
        if kind == "normal" and params[1] > 0 and not _is_int(config, f):
            lo, hi = f.metadata.get("low"), f.metadata.get("high")
            lo, hi = -np.inf if lo is None else lo, np.inf if hi is None else hi
            probes = probes + (float(np.clip(params[0] + _GENERIC * params[1], lo, hi)),)
        for value in probes:
            try:
                episode_config(config, {name: value}, check=True)
            except ValueError as exc:
                raise ValueError(f"{what}: {value:g} is not a valid value: {exc}") from None
        items.append((name, kind, params))
    return tuple(items)


def plain_randomize(items) -> dict:
    """The YAML/JSON form of parsed randomize items (``[low, high]`` for uniform)."""
    return {name: list(params) if kind == "uniform" else {kind: list(params)} for name, kind, params in items}


def sample(config, rng: np.random.Generator) -> dict[str, float]:
    """One draw of every randomized field of ``config`` (in name order) from ``rng``."""
    out = {}
    for name, kind, params in config.randomize:
        f, _ = _target(config, name)
        integer = _is_int(config, f) and kind != "choice"
        if kind == "uniform":
            value = rng.integers(int(params[0]), int(params[1]) + 1) if integer else rng.uniform(params[0], params[1])
        elif kind == "loguniform":
            value = math.exp(rng.uniform(math.log(params[0]), math.log(params[1])))
        elif kind == "normal":
            lo, hi = f.metadata.get("low"), f.metadata.get("high")
            value = float(np.clip(rng.normal(params[0], params[1]), -np.inf if lo is None else lo, np.inf if hi is None else hi))
        else:
            value = params[int(rng.integers(len(params)))]
        out[name] = int(round(value)) if _is_int(config, f) else float(value)
    return out


def episode_config(nominal, values: Mapping[str, float], check: bool = False):
    """``nominal`` with the drawn ``values`` (plain fields and ``<groups field>.<group>`` keys);
    the result keeps ``randomize`` (it describes how the episode was drawn)."""
    changes: dict = {}
    groups: dict[str, dict] = {}
    for name, value in values.items():
        base, _, group = name.partition(".")
        if group:
            groups.setdefault(base, dict(getattr(nominal, base)))[group] = value
        else:
            changes[base] = value
    changes.update(groups)
    if check:  # validate without re-validating (and recursing into) the randomize spec itself
        return dataclasses.replace(nominal, randomize=(), **changes)
    cfg = dataclasses.replace(nominal, randomize=(), **changes)
    object.__setattr__(cfg, "randomize", nominal.randomize)
    return cfg
