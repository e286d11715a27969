"""Safety events beside the primary metric, and robustness suites whose conditions are mismatches."""

import gymnasium as gym
import numpy as np

import gaitgym  # noqa: F401
from gaitgym.envs.core.metrics import SafetyEvent
from gaitgym.policies import make_policy
from gaitgym.training.evaluate import EpisodeResult, run_episode
from gaitgym.training.robustness import events_by_condition, mismatched_values, paired_table, run_suite, spread_table
from gaitgym.training.safety import DIVERGED, count_events, events_of, events_table

SLIP = SafetyEvent("belt_slip", "max_foot_slip", 0.1, "slid")


def _results(policy, slips, primary):
    return [EpisodeResult(policy, s, 0, {"max_foot_slip": v, "rmse": p, "unstable": 0.0}) for s, (v, p) in enumerate(zip(slips, primary))]


def test_events_are_counted_per_policy_over_its_episodes():
    """An event counts an episode once, above its threshold only (0.1 itself is not a slip); a NaN
    metric (an episode that never touched) is no event."""
    results = _results("a", [0.0, 0.1, 0.8, np.nan], [1, 2, 3, 4]) + _results("b", [0.5, 0.9], [1, 1])
    assert count_events(results, (SLIP, DIVERGED)) == {
        "a": {"belt_slip": (1, 4), "diverged": (0, 4)},
        "b": {"belt_slip": (2, 2), "diverged": (0, 2)},
    }
    table = events_table(results, (SLIP, DIVERGED))
    assert "| a | 1/4 | 0/4 |" in table and "| b | 2/2 | 0/2 |" in table and "`belt_slip`: slid" in table


def test_per_condition_tables_give_the_median_the_worst_episode_and_the_events():
    nominal, soft = _results("a", [0, 0, 0], [1.0, 2.0, 9.0]), _results("a", [0.5, 0, 0], [3.0, 4.0, 5.0])
    spread = spread_table([("nominal", nominal), ("soft", soft)], "rmse")
    assert "| a | 2 / 9 | 4 / 5 |" in spread  # the mean (4 and 4) hides what the worst episode shows
    assert "| a | none of 3 | belt_slip 1/3 |" in events_by_condition([("nominal", nominal), ("soft", soft)], (SLIP,))


def test_every_env_declares_events_on_metrics_it_reports():
    from gaitgym.envs import ALL_ENV_IDS
    from gaitgym.training.evaluate import metric_units

    for env_id in ALL_ENV_IDS:
        env = gym.make(env_id)
        reported = metric_units(env)
        for event in events_of(env):
            assert event.metric in reported, (env_id, event.name)
        env.close()


class _FullTorque:
    """Full forward hip torque: the swing leg is flung ahead and the walker falls within a step."""

    def reset(self, seed=None):
        pass

    def predict(self, obs, deterministic=True):
        return np.ones(1, np.float32), None


def test_a_fall_is_an_event_and_the_source_controller_has_none():
    env = gym.make("gaitgym/CompassGait-v0", n_steps=4)
    fall = next(e for e in events_of(env) if e.name == "fall")
    metrics, _ = run_episode(env, _FullTorque(), 0)
    assert metrics["terminated"] == 1.0 and metrics["heel_strikes"] < 4 and fall.happened(metrics)
    metrics, _ = run_episode(env, make_policy("hipswing", env), 0)
    assert metrics["terminated"] == 0.0 and metrics["heel_strikes"] == 4 and not fall.happened(metrics)


def test_a_varied_value_equal_to_the_nominal_one_is_not_a_mismatch_condition(tmp_path):
    assert mismatched_values([15000, 20000.0, 30000], 20000) == ([15000.0, 30000.0], [20000.0])
    assert mismatched_values([1, 2], None) == ([1.0, 2.0], [])
    text, _ = run_suite("gaitgym/ProsthesisRig-v0", ["pd"], [0], env_kwargs={"n_cycles": 1}, out=tmp_path,
                     vary_spec={"belt_stiffness": [15000, 20000]}, randomize_spec={})  # fmt: skip
    assert "| policy | nominal | belt_stiffness = 15000 |" in text and "belt_stiffness = 20000 |" not in text
    assert "(`belt_stiffness` = 20000 is the nominal value: its column is `nominal`.)" in text
    assert "over the 1 mismatched conditions" in text


def test_the_shipped_suites_hold_no_nominal_value():
    from gaitgym.envs import ALL_ENV_IDS
    from gaitgym.training.robustness import field_unit_and_nominal

    for env_id in ALL_ENV_IDS:
        u = gym.make(env_id).unwrapped
        for name, values in u.robustness_suite.get("vary", {}).items():
            _, at = field_unit_and_nominal(u.config, name)
            at = at if at is not None else getattr(u, "nominal_value", lambda f: None)(name)
            assert mismatched_values(values, at)[1] == [], (env_id, name)


def test_the_paired_table_measures_each_policy_against_the_best_that_had_no_safety_event():
    """Three walkers on the same four draws: ``zero`` spends nothing and falls in one draw, so the
    reference is ``tuned`` (the lowest cost without a fall); each difference is the paired mean
    (``slow`` costs 0.01 more on every draw) and counts the draws it did worse in."""
    fall = SafetyEvent("fall", "fell", 0.5, "the walker fell")
    cost = {"zero": [0.0] * 4, "tuned": [0.030, 0.031, 0.029, 0.050], "slow": [0.040, 0.041, 0.039, 0.060]}
    results = [EpisodeResult(p, seed, 0, {"cost": c, "fell": float(p == "zero" and seed == 3)})
               for p, costs in cost.items() for seed, c in enumerate(costs)]  # fmt: skip
    table = paired_table(results, "cost", "1", min_n=4, events=(fall,))
    assert "minus the best without a safety event (tuned)" in table
    assert "| slow | 0.01 [0.01, 0.01] | 4/4 |" in table
    assert "| zero | -0.035 [" in table and "| 0/4 |" in table
    assert "minus the best (zero)" in paired_table(results, "cost", "1", min_n=4)  # (no events named: the lowest mean)
    assert "(each had a safety event)" in paired_table([r for r in results if r.policy == "zero"], "cost", "1", 4, (fall,))
