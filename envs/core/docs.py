"""Env class docstrings: the "Arguments" section is generated from the env's config class.

Each env class writes its Gymnasium-style docstring by hand (description, action and observation
spaces with units, rewards, starting state, episode end, version history); :func:`document_arguments`
appends the table of its ``gym.make`` keyword arguments from the config dataclass (default,
unit, allowed values, meaning), so ``help(env_class)`` can never disagree with what the config
accepts.
"""

from __future__ import annotations

import dataclasses
import inspect

__all__ = ["arguments_table", "document_arguments"]


def _default(f: dataclasses.Field) -> str:
    value = f.default if f.default is not dataclasses.MISSING else f.default_factory()
    if dataclasses.is_dataclass(value):
        return ", ".join(f"{k.name} {getattr(value, k.name):g}" for k in dataclasses.fields(value))
    return repr(value)


def _allowed(f: dataclasses.Field) -> str:
    meta = f.metadata
    if meta.get("choices") is not None:
        return ", ".join(repr(c) for c in meta["choices"])
    lo, hi = meta.get("low"), meta.get("high")
    if lo is None and hi is None:
        text = "True, False" if f.type in (bool, "bool") else "–"
    else:
        text = f"[{'-inf' if lo is None else f'{lo:g}'}, {'inf' if hi is None else f'{hi:g}'}]"
    return text + (" or None" if meta.get("optional") else "")


def arguments_table(config_class) -> str:
    """Markdown table of a config's fields: argument, default, unit, allowed values, meaning."""
    lines = ["| argument | default | unit | allowed | meaning |", "|---|---|---|---|---|"]
    for f in dataclasses.fields(config_class):
        if f.init:
            meta = f.metadata
            meaning = meta.get("doc", "") + (" (changes what actions/observations mean)" if meta.get("interface") else "")
            meaning += " (randomizable)" if meta.get("randomizable") else ""
            lines.append(f"| `{f.name}` | {_default(f)} | {meta.get('unit') or '–'} | {_allowed(f)} | {meaning} |")
    return "\n".join(lines)


def document_arguments(env_class):
    """Class decorator: append the "Arguments" section (from ``env_class.config_class``) to the
    class docstring, before its "Version History" section."""
    doc = inspect.cleandoc(env_class.__doc__ or "")
    section = "## Arguments\n\n`gymnasium.make(id, **kwargs)` takes these (SI units):\n\n" + arguments_table(env_class.config_class)
    marker = "## Version History"
    if marker in doc:
        head, tail = doc.split(marker, 1)
        env_class.__doc__ = f"{head.rstrip()}\n\n{section}\n\n{marker}{tail}\n"
    else:
        env_class.__doc__ = f"{doc}\n\n{section}\n"
    return env_class
