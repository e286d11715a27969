"""Frozen, validated environment configurations.

Every env has one frozen dataclass of parameters (SI units, stated per field).  Fields are
declared with :func:`param`, whose metadata carries the unit, the allowed range or choices and a
one-line description; :class:`Config` validates every field in ``__post_init__``, so
``dataclasses.replace`` and :func:`configure` can never produce an invalid configuration.
Nested dataclasses (reward weights) accept a mapping of overrides.

:class:`GaitConfig` is the base of every env's config: it adds the fields all envs share --
``randomize`` (per-episode distributions of the fields declared ``randomizable=True``, see
:mod:`gaitgym.envs.core.randomization`) and the sensing and actuation imperfections
(``observation_noise`` and ``sensor_bias`` per observation group, ``action_latency``,
``actuator_strength``; :mod:`gaitgym.envs.core.imperfections`).
"""

from __future__ import annotations

import dataclasses
import math
import numbers
import types
import typing
from collections.abc import Mapping
from typing import Any

import numpy as np

__all__ = [
    "Config",
    "GaitConfig",
    "RewardWeights",
    "as_dict",
    "configure",
    "describe",
    "group_values",
    "interface_fields",
    "param",
    "randomizable_fields",
    "shared_fields",
]


def param(default, *, unit: str = "", low: float | None = None, high: float | None = None, choices=None,
          doc: str = "", optional: bool = False, interface: bool = False, randomizable: bool = False,
          kind: str | None = None):  # fmt: skip
    """A config field with unit, closed range [low, high] or a set of choices, and a description.

    ``interface=True`` marks a field that changes what actions or observations mean (an action
    mode): a trained policy is only valid in an env configured as the one it was trained in.
    ``randomizable=True``: the field may be drawn per episode (``randomize``).  ``kind`` marks the
    shared mapping-valued fields: ``"groups"`` (a value per observation group) or ``"randomize"``.
    """
    meta = dict(unit=unit, low=low, high=high, choices=None if choices is None else tuple(choices), doc=doc,
                optional=optional, interface=interface, randomizable=randomizable, kind=kind)  # fmt: skip
    if isinstance(default, (list, dict, set)):
        raise TypeError("use an immutable default (tuple or frozen dataclass)")
    if dataclasses.is_dataclass(default):
        return dataclasses.field(default_factory=lambda: default, metadata=meta)
    return dataclasses.field(default=default, metadata=meta)


def _allowed(meta) -> str:
    if meta.get("choices") is not None:
        return f"one of {list(meta['choices'])}"
    lo, hi = meta.get("low"), meta.get("high")
    unit = f" {meta['unit']}" if meta.get("unit") else ""
    text = f"a number in [{'-inf' if lo is None else lo}, {'inf' if hi is None else hi}]{unit}"
    return text + (" or None" if meta.get("optional") else "")


def _check_number(owner: str, f: dataclasses.Field, value, want_int: bool):
    meta = f.metadata
    # Python and numpy numbers alike (np.float32(0.5), np.int64(3)); never booleans
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise ValueError(f"{owner}.{f.name} must be {_allowed(meta)}, got {value!r}")
    value = float(value) if not isinstance(value, numbers.Integral) else int(value)
    try:
        float(value)
    except OverflowError:  # an integer past float range (10**400): out of any range a field has
        raise ValueError(f"{owner}.{f.name} = {value!r} is out of range: allowed {_allowed(meta)}") from None
    if want_int and not float(value).is_integer():
        raise ValueError(f"{owner}.{f.name} must be an integer, got {value!r}")
    if not math.isfinite(value):
        raise ValueError(f"{owner}.{f.name} must be finite, got {value!r}")
    lo, hi = meta.get("low"), meta.get("high")
    if (lo is not None and value < lo) or (hi is not None and value > hi):
        raise ValueError(f"{owner}.{f.name} = {value!r} is out of range: allowed {_allowed(meta)}")
    return int(value) if want_int else float(value)


def _field_types(cls) -> dict:
    return typing.get_type_hints(cls)


def _check_groups(owner: str, f: dataclasses.Field, value) -> tuple[tuple[str, float], ...]:
    """A mapping {observation group: number} as sorted (name, value) pairs (the env checks the names)."""
    if isinstance(value, Mapping):
        items = value.items()
    elif isinstance(value, (tuple, list)) and all(isinstance(v, (tuple, list)) and len(v) == 2 for v in value):
        items = value
    else:
        raise ValueError(f"{owner}.{f.name} must map observation groups to numbers, e.g. {{'theta': 0.01}}, got {value!r}")
    out = {}
    for name, v in items:
        if not isinstance(name, str):
            raise ValueError(f"{owner}.{f.name}: group names must be strings, got {name!r}")
        out[name] = _check_number(owner, f, v, False)
    return tuple(sorted(out.items()))


def group_values(pairs) -> dict[str, float]:
    """The {group: value} mapping of a ``kind="groups"`` field."""
    return dict(pairs)


class Config:
    """Mixin for frozen config dataclasses: validates fields on construction."""

    def __post_init__(self):
        owner = type(self).__name__
        hints = _field_types(type(self))
        deferred = []
        for f in dataclasses.fields(self):
            if not f.init:
                continue
            value = getattr(self, f.name)
            hint = hints.get(f.name)
            meta = f.metadata
            if meta.get("kind") == "groups":
                object.__setattr__(self, f.name, _check_groups(owner, f, value))
                continue
            if meta.get("kind") == "randomize":  # checked against the other fields, after them
                deferred.append(f)
                continue
            if value is None:
                if meta.get("optional"):
                    continue
                raise ValueError(f"{owner}.{f.name} must not be None; allowed {_allowed(meta)}")
            base = _base_type(hint)
            if dataclasses.is_dataclass(base):
                if not isinstance(value, base):
                    raise ValueError(f"{owner}.{f.name} must be a {base.__name__} or a mapping of its fields")
                continue
            if meta.get("choices") is not None:
                if value not in meta["choices"]:
                    raise ValueError(f"{owner}.{f.name} = {value!r} is not allowed: expected {_allowed(meta)}")
                continue
            if base is bool:
                if not isinstance(value, (bool, np.bool_)):
                    raise ValueError(f"{owner}.{f.name} must be True or False, got {value!r}")
                object.__setattr__(self, f.name, bool(value))
            elif base in (int, float):
                object.__setattr__(self, f.name, _check_number(owner, f, value, base is int))
            elif base is tuple:
                if isinstance(value, np.ndarray) and value.ndim == 1:
                    value = value.tolist()
                if not isinstance(value, (tuple, list)):
                    raise ValueError(f"{owner}.{f.name} must be a sequence of numbers, got {value!r}")
                checked = tuple(_check_number(owner, f, v, False) for v in value)
                object.__setattr__(self, f.name, checked)
            elif base is str and not isinstance(value, str):
                raise ValueError(f"{owner}.{f.name} must be a string, got {value!r}")
        self.validate()
        if deferred:
            from gaitgym.envs.core.randomization import parse_randomize

            for f in deferred:
                object.__setattr__(self, f.name, parse_randomize(self, getattr(self, f.name)))

    def validate(self) -> None:
        """Cross-field checks; subclasses raise ValueError naming the fields."""


def _base_type(hint):
    origin = typing.get_origin(hint)
    if origin in (typing.Union, types.UnionType):
        args = [a for a in typing.get_args(hint) if a is not type(None)]
        return _base_type(args[0]) if len(args) == 1 else object
    if origin is tuple:
        return tuple
    return hint


@dataclasses.dataclass(frozen=True)
class RewardWeights(Config):
    """Base class of per-env reward weights: one float field per reward term (cost terms < 0)."""

    def as_dict(self) -> dict[str, float]:
        return {f.name: getattr(self, f.name) for f in dataclasses.fields(self)}


def configure(cls, base=None, overrides: Mapping[str, Any] | None = None):
    """``base`` (default ``cls()``) with ``overrides`` applied; unknown names raise ValueError."""
    cfg = cls() if base is None else base
    if not isinstance(cfg, cls):
        raise ValueError(f"config must be a {cls.__name__}, got {type(cfg).__name__}")
    if not overrides:
        return cfg
    fields = {f.name: f for f in dataclasses.fields(cfg) if f.init}
    changes = {}
    for name, value in overrides.items():
        if name not in fields:
            raise ValueError(f"{cls.__name__} has no parameter {name!r}; allowed: {sorted(fields)}")
        current = getattr(cfg, name)
        if dataclasses.is_dataclass(current) and isinstance(value, Mapping):
            value = configure(type(current), current, value)
        changes[name] = value
    return dataclasses.replace(cfg, **changes)


def as_dict(cfg) -> dict[str, Any]:
    """Plain nested dict of a config (for YAML/JSON run records); ``configure`` reads it back."""
    from gaitgym.envs.core.randomization import plain_randomize

    out = {}
    for f in dataclasses.fields(cfg):
        value = getattr(cfg, f.name)
        kind = f.metadata.get("kind")
        if kind == "groups":
            value = dict(value)
        elif kind == "randomize":
            value = plain_randomize(value)
        elif dataclasses.is_dataclass(value):
            value = as_dict(value)
        elif isinstance(value, tuple):
            value = list(value)
        out[f.name] = value
    return out


def describe(cls) -> list[tuple[str, str, str, str]]:
    """(name, default, unit, description) rows of a config class, for documentation."""
    rows = []
    for f in dataclasses.fields(cls):
        if not f.init:
            continue
        default = f.default if f.default is not dataclasses.MISSING else f.default_factory()
        rows.append((f.name, repr(default), f.metadata.get("unit", ""), f.metadata.get("doc", "")))
    return rows


def randomizable_fields(cls) -> tuple[str, ...]:
    """The fields that ``randomize`` may draw per episode (plus ``<groups field>.<group>`` keys)."""
    return tuple(f.name for f in dataclasses.fields(cls) if f.metadata.get("randomizable"))


def shared_fields() -> tuple[str, ...]:
    """The fields every env's config has (:class:`GaitConfig`)."""
    return tuple(f.name for f in dataclasses.fields(GaitConfig))


def interface_fields(cls) -> tuple[str, ...]:
    """The fields declared with ``param(..., interface=True)``: those a trained policy depends on."""
    return tuple(f.name for f in dataclasses.fields(cls) if f.metadata.get("interface"))


@dataclasses.dataclass(frozen=True)
class GaitConfig(Config):
    """The fields every gaitgym env shares (its config class derives from this one)."""

    randomize: tuple = param(
        (), kind="randomize",
        doc="per-episode draws of config fields: {field: [low, high] (uniform) | {uniform|loguniform: [low, high]} | "
        "{normal: [mean, std]} | {choice: [v, ...]}}",
    )  # fmt: skip
    observation_noise: tuple = param((), kind="groups", low=0.0, unit="group's units",
                                     doc="std of Gaussian noise per observation group, e.g. {'theta': 0.002}")  # fmt: skip
    sensor_bias: tuple = param((), kind="groups", unit="group's units", doc="constant offset per observation group")
    action_latency: int = param(0, low=0, high=10, randomizable=True, doc="control periods between an action and the actuators")
    actuator_strength: float = param(1.0, low=0.1, high=2.0, randomizable=True,
                                     doc="scale of the controlled actuators' force (gain, bias and force limit)")  # fmt: skip
