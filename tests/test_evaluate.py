"""The intervals every table prints: their coverage, measured by simulation, and their n."""

import math

import numpy as np
import pytest

from gaitgym.training.evaluate import EpisodeResult, format_cell, mean_interval, summarize, t_intervals

REPS = 20_000  # binomial standard error of a coverage near 0.95: 0.0015


def coverage(sample, true_mean: float, n: int, seed: int = 0) -> float:
    """Share of ``REPS`` samples of ``n`` whose interval (the tables' formula, row-wise) holds the mean."""
    low, high = t_intervals(sample(np.random.default_rng(seed), (REPS, n)))
    return float(np.mean((low <= true_mean) & (true_mean <= high)))


DISTRIBUTIONS = {  # name: (sampler, true mean)
    "normal": (lambda rng, shape: rng.normal(1.0, 1.0, shape), 1.0),
    "gamma(4), skewness 1": (lambda rng, shape: rng.gamma(4.0, 1.0, shape), 4.0),
}


@pytest.mark.parametrize("n", [3, 5, 20])
@pytest.mark.parametrize("name", list(DISTRIBUTIONS))
def test_the_interval_covers_the_mean_as_often_as_it_says(name, n):
    """A percentile bootstrap over 3 episodes (what the tables printed before) covers about 0.75;
    the t-interval covers >= 0.93 on normal and moderately skewed episodes from n = 3 on (the
    bound sits 2.4 standard errors of the simulation below gamma's worst case, 0.934 at n = 5)."""
    sample, mean = DISTRIBUTIONS[name]
    assert coverage(sample, mean, n) >= 0.93


def test_a_percentile_bootstrap_over_three_episodes_would_fail_that_test():
    """The check can fail: the interval the tables printed before covers far less at n = 3."""
    rng = np.random.default_rng(0)
    hits = 0
    for values in rng.normal(1.0, 1.0, (4000, 3)):
        means = rng.choice(values, (1000, 3)).mean(axis=1)
        hits += np.quantile(means, 0.025) <= 1.0 <= np.quantile(means, 0.975)
    assert hits / 4000 < 0.85


def test_one_episode_allows_no_interval_and_the_cell_says_so():
    assert all(math.isnan(x) for x in mean_interval([2.0, float("nan")]))  # one finite value
    assert mean_interval([2.0, 2.0, 2.0]) == (2.0, 2.0)  # deterministic episodes: no spread observed
    low, high = mean_interval([1.0, 2.0, 3.0])  # mean 2, sem 1/sqrt(3), t(0.975, 2) = 4.303
    assert (low, high) == pytest.approx((2 - 4.302653 / math.sqrt(3), 2 + 4.302653 / math.sqrt(3)), rel=1e-6)
    (row,) = summarize([EpisodeResult("pd", 0, 0, {"rmse": 1.5})], {"rmse": "deg"})
    assert row.n == 1 and format_cell(row) == "1.5 (n = 1: no interval)"
