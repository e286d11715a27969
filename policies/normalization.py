"""Observation/reward normalization statistics as plain numbers (JSON), never a pickle.

Stable-Baselines3's ``VecNormalize.save`` pickles the whole wrapper, and unpickling a file runs
whatever code it names.  gaitgym stores the running statistics instead -- mean, variance and
count of the observations and of the discounted returns, with the wrapper's settings -- as JSON
(Python's float repr round-trips every float64 exactly), and rebuilds a ``VecNormalize`` (for
training) or a frozen numpy normalizer (for evaluation) from it.  Reading one runs no code.

gaitgym writes the statistics into the model zips it saves (``gaitgym/normalization.json``, so a
model and its statistics are one atomic file) and beside the shipped models
(``vecnormalize.json``).  ``load_statistics`` checks the file's shape and types and names what
is wrong; a pickled
statistics file (``.pkl``) is only read through :func:`load_pickled_statistics`, which the
caller must guard with an explicit trust decision.
"""

from __future__ import annotations

import json
import math
import pickle
from dataclasses import dataclass
from pathlib import Path

import numpy as np

__all__ = [
    "FORMAT",
    "RECORD_ENTRY",
    "STATISTICS_ENTRY",
    "Statistics",
    "load_pickled_statistics",
    "load_statistics",
    "zip_record",
    "zip_statistics",
]

FORMAT = "gaitgym-normalization-1"
# entries gaitgym adds to the SB3 zips it writes (training/storage.py): the statistics the model
# was trained with, and a small JSON record (step count, evaluation score of a best model)
STATISTICS_ENTRY = "gaitgym/normalization.json"
RECORD_ENTRY = "gaitgym/record.json"


@dataclass(frozen=True)
class Statistics:
    """Frozen VecNormalize statistics: ``normalize`` maps raw observations as VecNormalize does."""

    obs_mean: np.ndarray
    obs_var: np.ndarray
    obs_count: float
    ret_mean: float
    ret_var: float
    ret_count: float
    norm_obs: bool
    norm_reward: bool
    clip_obs: float
    clip_reward: float
    gamma: float
    epsilon: float

    @property
    def observation_size(self) -> int:
        return int(self.obs_mean.shape[0])

    def normalize(self, obs) -> np.ndarray:
        """``clip((obs - mean) / sqrt(var + epsilon), +-clip_obs)`` (VecNormalize's formula)."""
        if not self.norm_obs:
            return np.asarray(obs)
        return np.clip((obs - self.obs_mean) / np.sqrt(self.obs_var + self.epsilon), -self.clip_obs, self.clip_obs)

    # -- conversion from and to Stable-Baselines3 ------------------------------------------------
    @classmethod
    def of(cls, vecnormalize) -> Statistics:
        """The statistics of a ``VecNormalize`` (or anything with its attributes)."""
        obs, ret = vecnormalize.obs_rms, vecnormalize.ret_rms
        return cls(
            np.array(obs.mean, dtype=np.float64), np.array(obs.var, dtype=np.float64), float(obs.count),
            float(np.squeeze(ret.mean)), float(np.squeeze(ret.var)), float(ret.count),
            bool(vecnormalize.norm_obs), bool(vecnormalize.norm_reward), float(vecnormalize.clip_obs),
            float(vecnormalize.clip_reward), float(vecnormalize.gamma), float(vecnormalize.epsilon),
        )  # fmt: skip

    def to_vecnormalize(self, venv, training: bool = True):
        """A ``VecNormalize`` around ``venv`` that continues from these statistics."""
        from stable_baselines3.common.vec_env import VecNormalize

        if venv.observation_space.shape != self.obs_mean.shape:
            raise ValueError(
                f"normalization statistics are for observations of shape {self.obs_mean.shape}, "
                f"the env gives {venv.observation_space.shape}"
            )
        wrapper = VecNormalize(venv, training=training, norm_obs=self.norm_obs, norm_reward=self.norm_reward,
                               clip_obs=self.clip_obs, clip_reward=self.clip_reward, gamma=self.gamma, epsilon=self.epsilon)  # fmt: skip
        wrapper.obs_rms.mean, wrapper.obs_rms.var, wrapper.obs_rms.count = self.obs_mean.copy(), self.obs_var.copy(), self.obs_count
        wrapper.ret_rms.mean, wrapper.ret_rms.var, wrapper.ret_rms.count = np.array(self.ret_mean), np.array(self.ret_var), self.ret_count
        return wrapper

    def fingerprint(self) -> str:
        """SHA-256 of the statistics' JSON (floats exactly): what a model zip's record says it was trained with."""
        import hashlib

        return hashlib.sha256(self.to_json().encode()).hexdigest()

    # -- the file format -----------------------------------------------------------------------
    def to_json(self) -> str:
        numbers = {
            "format": FORMAT,
            "observation": {"mean": self.obs_mean.tolist(), "var": self.obs_var.tolist(), "count": self.obs_count},
            "return": {"mean": self.ret_mean, "var": self.ret_var, "count": self.ret_count},
            "norm_obs": self.norm_obs, "norm_reward": self.norm_reward, "clip_obs": self.clip_obs,
            "clip_reward": self.clip_reward, "gamma": self.gamma, "epsilon": self.epsilon,
        }  # fmt: skip
        return json.dumps(numbers, indent=1)

    @classmethod
    def from_json(cls, text: str, source: str = "statistics") -> Statistics:
        try:
            d = json.loads(text)
            if d.get("format") != FORMAT:
                raise ValueError(f"format is {d.get('format')!r}, expected {FORMAT!r}")
            mean, var = _vector(d["observation"]["mean"], "observation.mean"), _vector(d["observation"]["var"], "observation.var")
            if mean.shape != var.shape or np.any(var < 0):
                raise ValueError("observation.mean and .var must have one entry each per observation, var >= 0")
            if np.abs(mean).max() > _LARGEST or var.max() > _LARGEST**2:
                raise ValueError(f"observation.mean must lie within +-{_LARGEST:g} and .var below {_LARGEST**2:g} (SI observations)")
            numbers = {k: _number(d[k], k) for k in ("clip_obs", "clip_reward", "gamma", "epsilon")}
            for k in ("clip_obs", "clip_reward", "epsilon"):  # VecNormalize clips to +-clip, divides by sqrt(var + epsilon)
                if numbers[k] <= 0:
                    raise ValueError(f"{k} must be positive, got {numbers[k]!r}")
            if not 0 <= numbers["gamma"] <= 1:
                raise ValueError(f"gamma must lie in [0, 1], got {numbers['gamma']!r}")
            flags = {k: _flag(d[k], k) for k in ("norm_obs", "norm_reward")}
            ret = {k: _number(d["return"][k], f"return.{k}") for k in ("mean", "var", "count")}
            if ret["var"] < 0 or ret["var"] > _LARGEST**2 or abs(ret["mean"]) > _LARGEST:
                raise ValueError(f"return.var must lie in [0, {_LARGEST**2:g}] and return.mean within +-{_LARGEST:g}")
            if _number(d["observation"]["count"], "observation.count") <= 0 or ret["count"] <= 0:
                raise ValueError("observation.count and return.count must be positive (VecNormalize starts them at 1e-4)")
            return cls(mean, var, _number(d["observation"]["count"], "observation.count"), ret["mean"], ret["var"], ret["count"],
                       flags["norm_obs"], flags["norm_reward"], numbers["clip_obs"], numbers["clip_reward"], numbers["gamma"],
                       numbers["epsilon"])  # fmt: skip
        except (json.JSONDecodeError, KeyError, TypeError, ValueError, AttributeError) as exc:
            detail = f"missing {exc}" if isinstance(exc, KeyError) else str(exc)
            raise ValueError(f"{source} is not a gaitgym normalization file: {detail}") from None


# the largest magnitude a mean (and the square of which a variance) may have: no gaitgym observation
# or return is within orders of magnitude of 1e8 in SI units, so a larger one is damage, and it
# would normalize every observation to ~0 (a policy scored on nothing) without a word
_LARGEST = 1e8


def _vector(value, name) -> np.ndarray:
    if not isinstance(value, list) or not value or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value):
        raise ValueError(f"{name} must be a non-empty list of numbers")
    out = np.array(value, dtype=np.float64)
    if not np.isfinite(out).all():
        raise ValueError(f"{name} must be finite")
    return out


def _number(value, name) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ValueError(f"{name} must be a finite number, got {value!r}")
    return float(value)


def _flag(value, name) -> bool:
    if not isinstance(value, bool):
        raise ValueError(f"{name} must be true or false, got {value!r}")
    return value


def load_statistics(path: Path | str) -> Statistics:
    """Read a JSON statistics file (runs no code)."""
    path = Path(path)
    try:
        text = path.read_text()
    except (OSError, UnicodeDecodeError) as exc:
        raise ValueError(f"cannot read normalization statistics {path}: {exc}") from None
    return Statistics.from_json(text, str(path))


def zip_statistics(path: Path | str) -> Statistics | None:
    """The statistics a gaitgym-written model zip carries (``None`` if it carries none)."""
    import zipfile

    try:
        with zipfile.ZipFile(path) as z:
            if STATISTICS_ENTRY not in z.namelist():
                return None
            text = z.read(STATISTICS_ENTRY).decode()
    except (OSError, zipfile.BadZipFile, UnicodeDecodeError) as exc:
        raise ValueError(f"cannot read {path}: {exc}") from None
    return Statistics.from_json(text, f"{path}:{STATISTICS_ENTRY}")


def zip_record(path: Path | str) -> dict | None:
    """The ``gaitgym/record.json`` of a model zip -- steps, a best model's score and, since gaitgym
    0.2, the env id, interface fields and statistics fingerprint it was trained with -- or ``None``
    if it has none or it is unreadable."""
    import zipfile

    try:
        with zipfile.ZipFile(path) as z:
            record = json.loads(z.read(RECORD_ENTRY))
    except (OSError, KeyError, zipfile.BadZipFile, json.JSONDecodeError, UnicodeDecodeError):
        return None
    return record if isinstance(record, dict) else None


def load_pickled_statistics(path: Path | str) -> Statistics:
    """Unpickle a ``VecNormalize.save`` file.  This runs any code the file names: call it only for
    files the user has said they trust."""
    with Path(path).open("rb") as f:
        return Statistics.of(pickle.load(f))  # noqa: S301  (the caller checked the user's trust)
