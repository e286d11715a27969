"""Intervals of a mean over episodes that hold their label on the envs' own, skewed episodes.

Every table's ``mean [low, high]`` is a 95 % studentized-bootstrap (bootstrap-t) interval of the
mean over its n episodes (Efron & Tibshirani 1993, ch. 12.5): the mean's standard error is
resampled with it, so a right-skewed sample -- a few hard episodes above many easy ones, as on a
randomized suite -- widens the interval upwards, where the t-interval stays symmetric and reaches
below zero.  The interval is then cut to the range the quantity can take (an error, a force, a
cost are never negative: :attr:`gaitgym.envs.core.metrics.EpisodeMetric.bounds`), which cannot
lower its coverage since the mean lies in that range, and to the range of the episodes themselves:
where episodes cluster (a deterministic walker's steps, 18 alike to 1e-8 and 2 on another limit
cycle), a resample of one cluster has a t of 1e5 and the interval would reach the quantity's
whole range; a mean lies beyond all n of its episodes only when all n fall on one side of it,
which the coverage measured below counts in (it costs none of them their level).  ``RESAMPLES``
resamples from a fixed seed: the same episodes give the same interval.

Coverage, measured by simulation (``tests/test_intervals.py``) on normal and skewed draws and on
the envs' own episode distributions (``tests/data/episode_populations.json``, re-measured by
``tools/episode_populations.py``: each baseline's primary metric over 240 episodes, at nominal
settings and under randomized mismatch):

* the bootstrap-t at its textbook 2.5 % tails covers 0.91-0.93 on the most skewed of them at 10-20
  episodes, so its tails are taken at :data:`TAIL` (1.5 %): calibrated, it holds 95 % on all of
  them (>= 0.945 at 10 and 20 episodes at nominal, at 200 draws randomized) -- the label is what
  the test measures, not the nominal level;
* with fewer than :data:`MIN_EPISODES` episodes no method holds 95 % on them (a t-interval over 3
  episodes of the ankle's randomized suite covers its mean 0.72-0.81 of the time), so a table
  prints the mean and says that n is too small; a randomized condition (heavy-tailed) is scored on
  at least :data:`RANDOMIZED_EPISODES` draws, and gets an interval only from there;
* a mean that rests on a few failed episodes among hundreds (a belt slip, a fall: the rig's tuned
  playback under randomized mismatch, the biped's playback) is covered by no interval over so few
  episodes -- they rarely hold the failure.  The tables show such failures where an interval
  cannot: each condition's worst episode and its safety events (k/n).
"""

from __future__ import annotations

import math
import warnings

import numpy as np

__all__ = ["LEVEL", "MIN_EPISODES", "RANDOMIZED_EPISODES", "RESAMPLES", "TAIL", "bootstrap_t", "mean_interval"]

LEVEL = 0.95  # what the intervals are labelled and tested to cover
TAIL = 0.015  # each tail's quantile of the resampled t: calibrated on the envs' episodes so that LEVEL holds (module docstring)
RESAMPLES = 2_000  # a 1.5 % quantile of the resampled t to +-0.27 % in probability
MIN_EPISODES = 10  # fewer episodes: no interval
RANDOMIZED_EPISODES = 200  # draws of a randomized condition: its mean stable, its interval's coverage held
_SEED = 20261224
_ROUNDING = 1e-12  # a standard error this small relative to the mean is the rounding of equal values


def bootstrap_t(samples: np.ndarray, tail: float = TAIL, bounds=(-math.inf, math.inf), resamples: int = RESAMPLES,
                seed: int = _SEED) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
    """Bootstrap-t intervals of the mean of each row of ``samples`` (R, n) between the resampled
    t's ``tail`` and ``1 - tail`` quantiles, cut to ``bounds``.

    Every row is resampled with the same ``resamples`` index draws (rows are independent samples,
    so sharing the draws biases none of them).  A resample without spread has no t and is left
    out; a row where most resamples lack spread (a few distinct values) gets the range of its values."""
    x = np.asarray(samples, dtype=float)
    if x.ndim != 2 or x.shape[1] < 2:
        raise ValueError(f"bootstrap_t needs rows of >= 2 values, got shape {x.shape}")
    if not 0.0 < tail < 0.5:
        raise ValueError(f"tail must lie in (0, 0.5), got {tail!r}")
    n = x.shape[1]
    idx = np.random.default_rng(seed).integers(0, n, (resamples, n))
    mean = x.mean(axis=1)
    se = x.std(axis=1, ddof=1) / math.sqrt(n)
    low, high = np.empty(len(x)), np.empty(len(x))
    for rows in np.array_split(np.arange(len(x)), max(1, len(x) * resamples * n // 20_000_000)):
        xb = x[rows][:, idx]  # (rows, resamples, n)
        mb, sb = xb.mean(axis=2), xb.std(axis=2, ddof=1) / math.sqrt(n)
        with np.errstate(divide="ignore", invalid="ignore"):
            # a resample without spread (beyond its mean's rounding) has no t
            t = np.where(sb > _ROUNDING * np.abs(mb), (mb - mean[rows, None]) / sb, np.nan)
        with np.errstate(all="ignore"), warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)  # (a row whose every resample lacks spread: NaN, handled below)
            q_low, q_high = np.nanquantile(t, [tail, 1.0 - tail], axis=1)
        defined = np.mean(np.isfinite(t), axis=1) >= 0.5  # most resamples without spread: too few distinct values to say
        low[rows] = np.where(defined, mean[rows] - q_high * se[rows], -math.inf)
        high[rows] = np.where(defined, mean[rows] - q_low * se[rows], math.inf)
    flat = se <= _ROUNDING * np.abs(mean)  # every episode alike (deterministic episodes): the mean itself
    low[flat], high[flat] = mean[flat], mean[flat]
    low, high = np.maximum(low, x.min(axis=1)), np.minimum(high, x.max(axis=1))  # (module docstring: the episodes' range)
    return np.clip(low, bounds[0], bounds[1]), np.clip(high, bounds[0], bounds[1])


def mean_interval(values, bounds=(-math.inf, math.inf), min_n: int = MIN_EPISODES) -> tuple[float, float]:
    """The 95 % interval (:func:`bootstrap_t`) of the mean of ``values`` (their finite ones) within
    ``bounds``; NaN for fewer than ``min_n`` values, where no interval holds that level."""
    values = np.asarray(values, dtype=float)
    values = values[np.isfinite(values)]
    if len(values) < max(2, min_n):
        return math.nan, math.nan
    low, high = bootstrap_t(values[None], TAIL, bounds)
    return float(low[0]), float(high[0])
