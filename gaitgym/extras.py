"""The optional parts of gaitgym and what each needs.

``pip install gaitgym`` installs the envs, the classical baselines, evaluation and the limit-cycle
tools: NumPy, SciPy, Numba, MuJoCo, Gymnasium, Matplotlib and PyYAML, no deep-learning framework.
Training and learned policies need ``gaitgym[train]`` (PyTorch, Stable-Baselines3, sb3-contrib,
TensorBoard, tqdm, rich); sweeps ``[sweep]``, videos ``[video]``, rl-baselines3-zoo ``[zoo]``.
What needs a missing extra says which one to install (:func:`missing_extra`).
"""

from __future__ import annotations

import importlib.util

__all__ = ["EXTRAS", "MissingExtra", "has", "missing_extra", "require"]

# the top-level module -> the extra that installs it
EXTRAS = {
    "torch": "train",
    "stable_baselines3": "train",
    "sb3_contrib": "train",
    "tensorboard": "train",
    "tqdm": "train",
    "rich": "train",
    "optuna": "sweep",
    "sqlalchemy": "sweep",
    "psycopg": "sweep",
    "imageio": "video",
    "imageio_ffmpeg": "video",
    "rl_zoo3": "zoo",
    "onnx": "export",
    "onnxruntime": "export",
}


class MissingExtra(ImportError):
    """A feature needs an optional extra that is not installed."""


# the modules whose presence says an extra is installed
_PROBES = {
    "train": ("torch", "stable_baselines3"),
    "sweep": ("optuna",),
    "video": ("imageio",),
    "zoo": ("rl_zoo3",),
    "export": ("onnx", "onnxruntime"),
}


def has(extra: str) -> bool:
    """Whether ``extra`` is installed (its modules found, not imported)."""
    if extra not in _PROBES:
        raise ValueError(f"unknown extra {extra!r}; gaitgym's extras: {sorted(_PROBES)}")
    return all(importlib.util.find_spec(m) is not None for m in _PROBES[extra])


def missing_extra(exc: ImportError) -> str | None:
    """What to tell a user whose command failed on ``exc``: the extra that installs the missing
    module, or ``None`` where the module is none of gaitgym's optional ones."""
    name = (getattr(exc, "name", None) or "").split(".")[0]
    extra = EXTRAS.get(name)
    if extra is None:
        return None
    return f"this needs {name}, which gaitgym's [{extra}] extra installs: pip install 'gaitgym[{extra}]'"


def require(extra: str, what: str) -> None:
    """Raise :class:`MissingExtra` naming ``what`` needs ``extra`` where it is not installed."""
    if not has(extra):
        raise MissingExtra(f"{what} needs gaitgym's [{extra}] extra: pip install 'gaitgym[{extra}]'")
