"""Aggregates over training runs: every run listed, IQM with rliable's stratified bootstrap, profiles."""

import numpy as np
import pytest
import scipy.stats
import yaml

from gaitgym.training.aggregate import aggregate, iqm_interval, performance_profile

RIG = "gaitgym/ProsthesisRig-v0"


def test_the_iqm_is_the_quartile_trimmed_mean_and_its_interval_holds_it():
    """Five runs: the IQM drops the best and the worst (scipy's trim_mean at 0.25); the bootstrap
    interval lies within the runs' range and holds the IQM; seeded, and NumPy's global generator
    (rliable's) is left as it was."""
    runs = np.array([0.05, 0.031, 0.035, 0.038, 0.033])
    value, low, high = iqm_interval(runs)
    assert value == pytest.approx(scipy.stats.trim_mean(runs, 0.25)) == pytest.approx(np.mean([0.033, 0.035, 0.038]))
    assert runs.min() <= low <= value <= high <= runs.max()
    before = np.random.get_state()[1].copy()  # noqa: NPY002 (the generator rliable draws from)
    assert iqm_interval(runs) == (value, low, high)
    assert iqm_interval(runs, seed=1) != (value, low, high)
    np.testing.assert_array_equal(np.random.get_state()[1], before)  # noqa: NPY002 (given back untouched)


def test_the_interval_carries_the_evaluation_episodes_variance():
    """The same five run means, once as exact scores and once as the means of noisy evaluation
    episodes: the episodes widen the interval, so that it holds what other evaluation seeds would move."""
    rng = np.random.default_rng(0)
    means = np.array([0.031, 0.033, 0.035, 0.038, 0.05])
    noisy = means[:, None] + rng.normal(0.0, 0.04, (5, 20))  # (each run mean uncertain by about half the runs' spread)
    noisy -= noisy.mean(axis=1, keepdims=True) - means[:, None]  # the same run means exactly
    _, low, high = iqm_interval(means)
    value, wide_low, wide_high = iqm_interval(noisy)
    assert value == pytest.approx(scipy.stats.trim_mean(means, 0.25))
    assert wide_high - wide_low > 1.2 * (high - low)


def test_the_stated_coverage_is_what_runs_drawn_like_these_get():
    """iqm_coverage's estimate against a brute-force count on the same model (run means normal,
    episodes normal about them), other draws: within the two simulations' binomial error.  Five
    runs cover about 0.9 at a nominal 95 % (no interval over 5 runs holds 95 %: the middle of 5
    lies between their extremes 94 % of the time); noisy episodes raise it."""
    from gaitgym.training.aggregate import iqm_coverage

    rng = np.random.default_rng(1)
    runs = np.array([0.031, 0.033, 0.035, 0.038, 0.036])[:, None] + rng.normal(0.0, 0.0005, (5, 10))
    stated = iqm_coverage(runs)
    centre, spread = runs.mean(axis=1).mean(), runs.mean(axis=1).std(ddof=1)
    deviations = (runs - runs.mean(axis=1, keepdims=True)).ravel()
    hits = 0
    for k in range(400):
        drawn = rng.normal(centre, spread, 5)[:, None] + rng.choice(deviations, (5, 10))
        _, low, high = iqm_interval(drawn, seed=1000 + k)
        hits += low <= centre <= high  # (normal run means: the true IQM is their mean)
    assert stated == pytest.approx(hits / 400, abs=4 * np.sqrt(0.1 * 0.9 * (1 / 400 + 1 / 400)))
    assert 0.8 < stated < 0.95


def test_the_profile_is_the_share_of_runs_above_each_threshold():
    normalized = np.array([0.9, 1.2, 1.3, 1.5, 2.0])
    taus = np.array([0.5, 1.0, 1.25, 1.9, 2.5])
    share, band = performance_profile(normalized, taus)
    np.testing.assert_allclose(share, [1.0, 0.8, 0.6, 0.2, 0.0])
    assert np.all(band[0] <= share + 1e-12) and np.all(share <= band[1] + 1e-12)


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """Three untrained PPO models saved as runs of one recipe with training seeds 0-2."""
    import gymnasium as gym
    from stable_baselines3 import PPO

    out = []
    env = gym.make(RIG)
    for seed in range(3):
        run = tmp_path_factory.mktemp(f"run{seed}")
        PPO("MlpPolicy", env, n_steps=64, device="cpu", seed=seed).save(run / "final_model.zip")
        (run / "config.yaml").write_text(yaml.safe_dump({"env_id": RIG, "algo": "ppo", "seed": seed, "env_kwargs": {}}))
        out.append(run)
    env.close()
    return out


def test_every_run_is_scored_and_normalized_by_the_reference(runs, tmp_path):
    s = aggregate(RIG, runs, [0, 1], reference="pd", out=tmp_path)
    assert [r["seed"] for r in s["runs"]] == [0, 1, 2] and all(r["n"] == 2 for r in s["runs"])
    means = np.array([r["mean"] for r in s["runs"]])
    assert s["iqm"]["value"] == pytest.approx(scipy.stats.trim_mean(means, 0.25))
    assert s["iqm_normalized"]["value"] == pytest.approx(scipy.stats.trim_mean(s["reference"]["value"] / means, 0.25))
    assert s["better_than_reference"] == int(np.sum(means < s["reference"]["value"]))
    text = (tmp_path / "ProsthesisRig-v0" / "aggregate.md").read_text()
    assert "Over the n = 3 runs: IQM" in text and all(f"| {r.name} |" in text for r in runs)
    assert (tmp_path / "ProsthesisRig-v0" / "plots" / "performance_profile.png").stat().st_size > 10_000


def test_bad_aggregates_are_refused(runs, tmp_path):
    with pytest.raises(ValueError, match="at least two runs"):
        aggregate(RIG, runs[:1], [0], out=tmp_path)
    with pytest.raises(FileNotFoundError, match="has no best_model.zip"):
        aggregate(RIG, runs, [0], model="best", out=tmp_path)
    with pytest.raises(ValueError, match="is not one of|unknown policy"):
        aggregate(RIG, runs, [0], reference="hipswing", out=tmp_path)
