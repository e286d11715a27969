"""The intervals every table prints: their coverage at the n they are printed for, measured by
simulation on normal and skewed draws and on the envs' own episodes, and their range."""

import json
import math
from pathlib import Path

import numpy as np
import pytest

from gaitgym.training.evaluate import EpisodeResult, format_cell, interval_note, summarize
from gaitgym.training.intervals import LEVEL, MIN_EPISODES, RANDOMIZED_EPISODES, bootstrap_t, mean_interval

REPS = 2_000  # samples per coverage: binomial standard error near 0.95, 0.005
FLOOR = LEVEL - 0.015  # three standard errors of the simulation below the label
POPULATIONS = json.loads((Path(__file__).parent / "data" / "episode_populations.json").read_text())
NOMINAL_N = 20  # what eval, compare and the cards score at nominal settings and per varied value (the demo: MIN_EPISODES)


# Populations whose mean rests on a few failed episodes among hundreds: no interval over the tables'
# n covers it -- such a sample rarely holds the failure.  The tables show these failures where an
# interval cannot: the condition's worst episode and its safety events.
UNDERCOVERED = {
    ("BionicAnkle-v0", "nominal", "ik_playback_tuned"): "a few episodes track several times worse than the rest",
    ("Biped-v0", "randomized", "ik_playback"): "one draw falls (a cost of transport a hundred times the median)",
    ("ProsthesisRig-v0", "randomized", "ik_playback_tuned"): "one draw slips on the belt",
    ("ProsthesisRig-v0", "randomized", "pd_tuned"): "two draws slip on the belt",
}


def coverage(draw, true_mean: float, n: int, bounds=(-math.inf, math.inf), seed: int = 0) -> float:
    """Share of ``REPS`` samples of ``n`` (``draw(rng, shape)``) whose printed interval holds the mean."""
    low, high = bootstrap_t(draw(np.random.default_rng(seed), (REPS, n)), bounds=bounds)
    return float(np.mean((low <= true_mean) & (true_mean <= high)))


DISTRIBUTIONS = {  # name: (sampler, true mean, bounds)
    "normal": (lambda rng, shape: rng.normal(1.0, 1.0, shape), 1.0, (-math.inf, math.inf)),
    "gamma(4), skewness 1": (lambda rng, shape: rng.gamma(4.0, 1.0, shape), 4.0, (0.0, math.inf)),
    "exponential, skewness 2": (lambda rng, shape: rng.exponential(1.0, shape), 1.0, (0.0, math.inf)),
}


@pytest.mark.parametrize("n", [MIN_EPISODES, NOMINAL_N])
@pytest.mark.parametrize("name", list(DISTRIBUTIONS))
def test_the_interval_covers_the_mean_as_often_as_it_says(name, n):
    """From the fewest episodes that get an interval on: normal and skewed draws (the t-interval
    covers 0.92 of exponential draws at n = 20, 0.89 at n = 3)."""
    draw, mean, bounds = DISTRIBUTIONS[name]
    assert coverage(draw, mean, n, bounds) >= FLOOR


def _populations(condition: str, undercovered: bool = False):
    for env_id, entry in POPULATIONS.items():
        bounds = tuple(math.inf * (1 if i else -1) if b is None else b for i, b in enumerate(entry["bounds"]))
        for policy, values in entry["conditions"].get(condition, {}).items():
            values = np.asarray(values, dtype=float)
            values = values[np.isfinite(values)]
            varies = np.ptp(values) > 1e-9 * max(1.0, abs(values.mean()))  # (a policy whose every episode is alike has a point)
            named = (env_id.split("/")[-1], condition, policy) in UNDERCOVERED
            if varies and named == undercovered:
                yield pytest.param(values, bounds, id=f"{env_id.split('/')[-1]}-{policy}")


def _from(values):
    return lambda rng, shape: rng.choice(values, shape)


@pytest.mark.parametrize("n", [MIN_EPISODES, NOMINAL_N])
@pytest.mark.parametrize("values, bounds", list(_populations("nominal")))
def test_at_nominal_the_interval_holds_its_level_on_the_envs_own_episodes(values, bounds, n):
    """Each baseline's primary metric at nominal settings (reset noise only), resampled n at a
    time from its measured episodes, at the demo's and the tables' n: the population's mean is
    covered."""
    assert coverage(_from(values), values.mean(), n, bounds) >= FLOOR


RANDOMIZED = list(_populations("randomized"))


@pytest.mark.slow  # (200 draws x 2,000 resamples x 2,000 samples: about 6 s each)
@pytest.mark.timeout(120)
@pytest.mark.parametrize("values, bounds", RANDOMIZED)
def test_a_randomized_condition_is_scored_on_enough_draws_for_its_interval(values, bounds):
    """Under model mismatch the episodes are heavy-tailed (the ankle's SMC: median well below the
    mean); over ``RANDOMIZED_EPISODES`` draws the interval covers the population's mean."""
    assert coverage(_from(values), values.mean(), RANDOMIZED_EPISODES, bounds) >= FLOOR


def test_the_populations_are_the_skewed_episodes_they_stand_for():
    """The check can fail: the ankle's randomized episodes are heavy-tailed (SMC's median well
    below its mean), 20 draws of the most skewed undercover (so the suite scores 200), and a
    t-interval over 3 episodes -- what the demo printed before -- undercovers far more."""
    from scipy import stats

    smc = np.asarray(POPULATIONS["gaitgym/BionicAnkle-v0"]["conditions"]["randomized"]["smc"])
    assert np.median(smc) < 0.7 * smc.mean()
    worst = max(RANDOMIZED, key=lambda p: stats.skew(p.values[0]))
    values, bounds = worst.values
    assert stats.skew(values) > 2.0 and coverage(_from(values), values.mean(), NOMINAL_N, bounds) < FLOOR
    x = np.random.default_rng(0).choice(smc, (REPS, 3))
    half = stats.t.ppf(0.975, 2) * x.std(axis=1, ddof=1) / math.sqrt(3)
    assert np.mean(np.abs(x.mean(axis=1) - smc.mean()) <= half) < 0.9


@pytest.mark.parametrize("values, bounds, n", [pytest.param(*p.values, NOMINAL_N, id=p.id) for p in _populations("nominal", True)]
                         + [pytest.param(*p.values, RANDOMIZED_EPISODES, id=p.id) for p in _populations("randomized", True)])
def test_a_mean_resting_on_a_few_failed_episodes_is_what_no_interval_covers(values, bounds, n):
    """The populations set aside above (``UNDERCOVERED``: a fall or a belt slip among hundreds of
    good episodes) are the ones whose interval misses at the tables' n -- not a method's fault:
    so few episodes rarely hold the failure the mean rests on.  (Should one of them be covered, or
    another not, the tests above and this one say so.)"""
    assert coverage(_from(values), values.mean(), n, bounds) < FLOOR


def test_an_interval_stays_in_the_range_its_quantity_can_take():
    """A non-negative quantity's interval never reaches below zero (the t-interval of these three
    episodes does), and cutting it there loses no coverage: the mean is never below zero."""
    values = np.array([0.01, 0.012, 0.011, 0.009, 0.6, 0.01, 0.013, 0.008, 0.011, 0.01])
    low, high = mean_interval(values, bounds=(0.0, math.inf))
    assert 0.0 <= low <= values.mean() <= high
    assert high > values.mean() + (values.mean() - low)  # skewed upwards, as the episodes are
    low, high = bootstrap_t(np.array([[1.0, 1.0, 1.0, 2.0]]), bounds=(0.0, 1.5))
    assert high[0] <= 1.5


def test_a_cluster_of_near_equal_episodes_does_not_stretch_the_interval_to_the_whole_range():
    """Twenty deterministic walker episodes, 18 on one limit cycle (alike to 1e-8) and 2 on another
    (CompassGait-v0's tuned hip swing, step length in leg lengths): a resample of the 18 alone has a
    t of 1e5, which stretched the interval to the metric's whole range (0 to 10.8 leg lengths).  Cut
    to the episodes' own range it spans the two cycles: it still holds the mean, and it holds any
    mixture of the two cycles a population could have."""
    rng = np.random.default_rng(3)
    values = np.r_[0.3231244 + 1e-8 * rng.standard_normal(18), 0.3250636 + 1e-9 * rng.standard_normal(2)]
    low, high = mean_interval(values, bounds=(0.0, 10.8))
    assert values.min() <= low < values.mean() < high <= values.max()
    assert high - low < 1e-2 * values.mean()


def test_too_few_episodes_give_no_interval_and_the_table_says_so():
    assert all(math.isnan(x) for x in mean_interval([2.0, 3.0, 1.0]))  # n = 3 < MIN_EPISODES
    assert mean_interval([2.0] * MIN_EPISODES) == (2.0, 2.0)  # deterministic episodes: no spread observed
    assert mean_interval([0.0, 1.0] * (MIN_EPISODES // 2)) == mean_interval([0.0, 1.0] * (MIN_EPISODES // 2))  # seeded: repeatable
    (row,) = summarize([EpisodeResult("pd", 0, 0, {"rmse": 1.5})], {"rmse": "deg"})
    assert row.n == 1 and format_cell(row) == "1.5"
    assert "no interval" in interval_note(3) and "bootstrap-t" not in interval_note(3)
    assert "95 % bootstrap-t interval" in interval_note(NOMINAL_N)
