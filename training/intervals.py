"""Intervals of a mean over episodes that hold their label on the envs' own, skewed episodes.

Every table's ``mean [low, high]`` is a 95 % studentized-bootstrap (bootstrap-t) interval of the
mean over its n episodes (Efron & Tibshirani 1993, ch. 12.5): the mean's standard error is
resampled with it, so a right-skewed sample -- a few hard episodes above many easy ones, as on a
randomized suite -- widens the interval upwards, where the t-interval stays symmetric and reaches
below zero.  The interval is then cut to the range the quantity can take (an error, a force, a
cost are never negative: :attr:`gaitgym.envs.core.metrics.EpisodeMetric.bounds`), which cannot
lower its coverage since the mean lies in that range.  ``RESAMPLES`` resamples from a fixed seed:
the same episodes give the same interval.

Coverage, measured by simulation (``tests/test_intervals.py``) on normal and skewed draws and on
the envs' own episode distributions (``tests/data/episode_populations.json``, re-measured by
``tools/episode_populations.py``): with fewer than :data:`MIN_EPISODES` episodes no method holds
95 % on those (a t-interval over 3 episodes of the ankle's randomized suite covers 0.72-0.81), so
a table prints the mean and says that n is too small; a condition whose episodes are heavy-tailed
(randomized model mismatch) is scored on :data:`RANDOMIZED_EPISODES` draws.
"""

from __future__ import annotations

import math
import warnings

import numpy as np

__all__ = ["LEVEL", "MIN_EPISODES", "RANDOMIZED_EPISODES", "RESAMPLES", "bootstrap_t", "mean_interval"]

LEVEL = 0.95
RESAMPLES = 2_000  # a 2.5 % quantile of the resampled t to +-0.35 % in probability
MIN_EPISODES = 10  # fewer episodes: no interval
RANDOMIZED_EPISODES = 200  # draws of a randomized condition: its mean stable, its interval's coverage held
_SEED = 20261224
_ROUNDING = 1e-12  # a standard error this small relative to the mean is the rounding of equal values


def bootstrap_t(samples: np.ndarray, level: float = LEVEL, bounds=(-math.inf, math.inf), resamples: int = RESAMPLES,
                seed: int = _SEED) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
    """Bootstrap-t intervals of the mean of each row of ``samples`` (R, n), cut to ``bounds``.

    Every row is resampled with the same ``resamples`` index draws (rows are independent samples,
    so sharing the draws biases none of them).  A resample without spread has no t and is left
    out; a row where most resamples lack spread (a few distinct values) gets the whole range."""
    x = np.asarray(samples, dtype=float)
    if x.ndim != 2 or x.shape[1] < 2:
        raise ValueError(f"bootstrap_t needs rows of >= 2 values, got shape {x.shape}")
    if not 0.0 < level < 1.0:
        raise ValueError(f"level must lie in (0, 1), got {level!r}")
    n = x.shape[1]
    idx = np.random.default_rng(seed).integers(0, n, (resamples, n))
    mean = x.mean(axis=1)
    se = x.std(axis=1, ddof=1) / math.sqrt(n)
    low, high = np.empty(len(x)), np.empty(len(x))
    alpha = (1.0 - level) / 2.0
    for rows in np.array_split(np.arange(len(x)), max(1, len(x) * resamples * n // 20_000_000)):
        xb = x[rows][:, idx]  # (rows, resamples, n)
        mb, sb = xb.mean(axis=2), xb.std(axis=2, ddof=1) / math.sqrt(n)
        with np.errstate(divide="ignore", invalid="ignore"):
            # a resample without spread (beyond its mean's rounding) has no t
            t = np.where(sb > _ROUNDING * np.abs(mb), (mb - mean[rows, None]) / sb, np.nan)
        with np.errstate(all="ignore"), warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)  # (a row whose every resample lacks spread: NaN, handled below)
            q_low, q_high = np.nanquantile(t, [alpha, 1.0 - alpha], axis=1)
        defined = np.mean(np.isfinite(t), axis=1) >= 0.5  # most resamples without spread: too few distinct values to say
        low[rows] = np.where(defined, mean[rows] - q_high * se[rows], -math.inf)
        high[rows] = np.where(defined, mean[rows] - q_low * se[rows], math.inf)
    flat = se <= _ROUNDING * np.abs(mean)  # every episode alike (deterministic episodes): the mean itself
    low[flat], high[flat] = mean[flat], mean[flat]
    return np.clip(low, bounds[0], bounds[1]), np.clip(high, bounds[0], bounds[1])


def mean_interval(values, level: float = LEVEL, bounds=(-math.inf, math.inf), min_n: int = MIN_EPISODES) -> tuple[float, float]:
    """The bootstrap-t interval of the mean of ``values`` (their finite ones) within ``bounds``;
    NaN for fewer than ``min_n`` values, where no interval holds its level."""
    values = np.asarray(values, dtype=float)
    values = values[np.isfinite(values)]
    if len(values) < max(2, min_n):
        return math.nan, math.nan
    low, high = bootstrap_t(values[None], level, bounds)
    return float(low[0]), float(high[0])
