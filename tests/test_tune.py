"""gaitgym tune: a baseline's gains tuned on tuning seeds under the safety and matched-speed rules."""

import gymnasium as gym
import numpy as np
import pytest
import yaml

import gaitgym  # noqa: F401
from gaitgym.policies import BASELINES, baseline_names, competing_baselines, make_policy, tuned_records
from gaitgym.policies.base import constructor_kwargs
from gaitgym.training.evaluate import evaluate
from gaitgym.training.tune import _defaults, load_record, tune

RIG = "gaitgym/ProsthesisRig-v0"


@pytest.fixture(scope="module")
def rig_record(tmp_path_factory):
    out = tmp_path_factory.mktemp("tune")
    return tune(RIG, "smc", trials=6, seeds=[1000, 1001, 1002], out=out, command="test")


def test_the_first_trial_is_the_defaults_and_the_record_holds_the_budget(rig_record):
    r = rig_record
    assert r["trials"][0]["params"] == r["defaults"] == {"lam.0": 20.0, "lam.1": 20.0, "eta.0": 15.0, "eta.1": 60.0,
                                                         "boundary.0": 0.05, "boundary.1": 0.5}  # fmt: skip
    assert r["objective"]["best"] <= r["objective"]["defaults"] == r["trials"][0]["rmse_thigh"]
    assert r["budget"]["trials"] == 6 and r["budget"]["episodes"] == 18
    assert r["budget"]["env_steps"] == sum(t["env_steps"] for t in r["trials"]) > 0
    assert all(t["safety_events"] <= r["rules"]["safety_events_at_most"] for t in r["trials"] if t["feasible"])
    assert yaml.safe_load(open(r["path"]))["params"] == r["params"]  # plain data, written as it stands


def test_a_record_is_a_policy_spec_that_reproduces_its_tuning_score(rig_record):
    """Scored again through the evaluation pipeline on the tuning seeds, the tuned SMC gives the
    record's best value (the same deterministic episodes: to 1e-9 relative)."""
    results = evaluate(RIG, [rig_record["path"]], [1000, 1001, 1002], record=False)
    assert results[0].policy == "smc_tuned"
    assert np.mean([x.metrics["rmse_thigh"] for x in results]) == pytest.approx(rig_record["objective"]["best"], rel=1e-9)
    env = gym.make(RIG)
    policy = make_policy(rig_record["path"], env)
    assert policy.name == "smc_tuned" and np.allclose(policy.lam, [rig_record["params"]["lam.0"], rig_record["params"]["lam.1"]])


def test_an_edited_or_foreign_record_is_refused(rig_record, tmp_path):
    record = yaml.safe_load(open(rig_record["path"]))
    bad = tmp_path / "smc.yaml"
    bad.write_text(yaml.safe_dump({**record, "params": {**record["params"], "eta.0": 1e6}}))
    with pytest.raises(ValueError, match=r"eta.0 = 1000000.0 is outside its tunable range \[1.0, 200.0\]"):
        load_record(bad)
    with pytest.raises(ValueError, match="tunes a baseline of gaitgym/ProsthesisRig-v0, not of gaitgym/BionicAnkle-v0"):
        load_record(rig_record["path"], "gaitgym/BionicAnkle-v0")
    bad.write_text("env_id: !!python/object/apply:os.system [echo hi]\nbaseline: smc\nparams: {}\n")
    with pytest.raises(ValueError, match="cannot read the tuned record"):
        load_record(bad)
    with pytest.raises(FileNotFoundError, match="no tuned record"):
        evaluate(RIG, [str(tmp_path / "missing.yaml")], [0])


def test_a_walker_is_tuned_above_its_speed_floor(tmp_path):
    """Trials slower than the floor, or falling where the defaults do not, are refused however
    cheap they walk (seed 1's trials: a 0.29 l sqrt(g/l) gait that falls, two below 0.165); the
    tuned record is the cheapest of the others."""
    r = tune("gaitgym/CompassGait-v0", "hipswing", trials=5, seeds=[1000, 1001], min_speed=0.165, out=tmp_path, seed=1)
    assert r["rules"]["safety_events_at_most"] == 0 and r["trials"][0]["feasible"]
    for t in r["trials"]:
        assert t["feasible"] == (t["speed"] >= 0.165 and t["safety_events"] == 0)
    refused = [t for t in r["trials"] if not t["feasible"]]
    assert refused and min(t["cost_of_transport"] for t in refused) < r["objective"]["best"]  # the rules bind
    best = min((t for t in r["trials"] if t["feasible"]), key=lambda t: t["cost_of_transport"])
    assert best["params"] == r["params"] and best["cost_of_transport"] == r["objective"]["best"]
    with pytest.raises(ValueError, match="no trial of hipswing met the rules"):
        tune("gaitgym/CompassGait-v0", "hipswing", trials=1, seeds=[1000], min_speed=0.5, out=tmp_path)
    assert (tmp_path / "CompassGait-v0" / "plots" / "tune_hipswing.png").stat().st_size > 10_000


def test_rules_that_do_not_apply_are_refused(tmp_path):
    with pytest.raises(ValueError, match="is not a walker"):
        tune(RIG, "pd", trials=1, min_speed=1.0, out=tmp_path)
    with pytest.raises(ValueError, match="has no tunable parameters"):
        tune(RIG, "zero", trials=1, out=tmp_path)
    with pytest.raises(ValueError, match="unknown baseline 'nope'"):
        tune(RIG, "nope", trials=1, out=tmp_path)


def test_every_declared_range_names_a_constructor_argument_and_holds_its_default():
    from gaitgym.policies.pelvis import OptimalSwing

    for env_id, classes in BASELINES.items():
        env = gym.make(env_id)
        for name, cls in classes.items():
            defaults = _defaults(cls, cls.tunable)
            for key, r in cls.tunable.items():
                assert r.low <= defaults[key] <= r.high, (env_id, name, key, defaults[key])
            if not issubclass(cls, OptimalSwing):  # (whose construction solves the optimum: tens of seconds)
                cls(env, **constructor_kwargs(defaults))  # the defaults, passed back, build the baseline


def test_shipped_tuned_baselines_compete_beside_their_untuned_ones():
    for env_id in BASELINES:
        names = baseline_names(env_id)
        for tuned, path in tuned_records(env_id).items():
            base = tuned.removesuffix("_tuned")
            assert names.index(tuned) == names.index(base) + 1 and tuned in competing_baselines(env_id)
            assert load_record(path, env_id)["baseline"] == base


def test_per_axis_values_become_tuples():
    assert constructor_kwargs({"wn.1": 2.0, "wn.0": 1.0, "zeta": 0.5}) == {"wn": (1.0, 2.0), "zeta": 0.5}
    with pytest.raises(ValueError, match="without a gap"):
        constructor_kwargs({"wn.1": 2.0})
