"""Shipped trained policies reproduce their model cards.

CI re-scores a few of each card's seeds episode for episode against the card's per-episode record
(``episodes.json``); ``make reproduce`` (``tools/reproduce.py``) re-derives every number of every
card, its suites and its training runs."""

import json
from pathlib import Path

import numpy as np
import pytest
import yaml

from gaitgym.policies import PRETRAINED_DIR
from gaitgym.training.evaluate import evaluate

CARDS = sorted(PRETRAINED_DIR.glob("*/card.yaml"))
CHECKED_SEEDS = 2  # evaluation seeds per card re-scored here; make reproduce re-scores them all
DRAWS_TRIED = 4  # randomized draws scored to find CHECKED_SEEDS whose result does not hang on the batch layout
# per episode: deterministic policies on seeded episodes reproduce to the last bit on one CPU (native
# and generic x86-64 builds alike, measured); another CPU's last bits, grown by contact over an
# episode, stay far below this
EPISODE_REL = 1e-3


def test_every_shipped_policy_has_a_card_and_is_small():
    for folder in (p for p in PRETRAINED_DIR.iterdir() if p.is_dir()):
        assert (folder / "card.yaml").is_file() and (folder / "README.md").is_file() and (folder / "model.zip").is_file()
        assert sum(f.stat().st_size for f in folder.iterdir()) < 5e6  # a few MB at most
    assert CARDS, "no pretrained policy is shipped"


def _recorded(card_path):
    card = yaml.safe_load(card_path.read_text())
    return card, json.loads((card_path.parent / card["evaluation"]["per_episode"]).read_text())


def _agrees(scored: float, recorded) -> bool:
    if recorded is None:  # a metric the episode left undefined (NaN)
        return not np.isfinite(scored)
    return bool(np.isclose(scored, recorded, rtol=EPISODE_REL, atol=1e-12))


def _index(entry: dict) -> dict:
    return {(s, e): i for i, (s, e) in enumerate(zip(entry["seeds"], entry["episodes"]))}


@pytest.mark.parametrize("card_path", CARDS, ids=lambda p: Path(p).parent.name)
def test_a_card_reproduces_episode_for_episode_on_a_few_of_its_seeds(card_path):
    """The shipped policy and its residual base (or the card's best baseline) on the card's first
    seeds at nominal settings, every metric of every episode; and the shipped policy's first draws
    of the randomized suite condition: as the card's record has them."""
    card, record = _recorded(card_path)
    nominal = record["nominal"]
    policies = ["pretrained", card.get("residual_base") or card["primary_metric"]["best_baseline"]]
    seeds = list(dict.fromkeys(nominal["seeds"]))[:CHECKED_SEEDS]
    results = evaluate(card["env_id"], policies, seeds, card["evaluation"]["episodes_per_seed"], record=False)
    at = _index(nominal)
    assert len(results) == len(policies) * len(seeds) * card["evaluation"]["episodes_per_seed"]
    for r in results:
        stated = nominal["policies"][r.policy]
        for metric, value in r.metrics.items():
            assert _agrees(value, stated[metric][at[(r.seed, r.episode)]]), (r.policy, r.seed, r.episode, metric, value)
    drawn = record.get("randomized")
    if drawn:  # (an env whose suite has a randomized condition: all of them)
        _check_draws(card, drawn)


def _check_draws(card: dict, drawn: dict) -> None:
    """The shipped policy's first randomized draws against the card's record.  A draw where a
    policy loses the gait is chaotic: its result moves by a percent with the batch's layout (the
    ankle's policy on its first draw: 8.51 deg alone, 8.43 in a batch of 2, 8.44 in the card's batch
    of 200), as it would with the last bits of another CPU; so the draws compared are the first
    CHECKED_SEEDS whose result one episode at a time and in one batch agree within EPISODE_REL."""
    import gymnasium as gym

    spec = gym.make(card["env_id"]).unwrapped.robustness_suite["randomize"]
    metric, at, seeds = card["primary_metric"]["name"], _index(drawn), drawn["seeds"][:DRAWS_TRIED]
    batch = evaluate(card["env_id"], ["pretrained"], seeds, 1, {"randomize": spec}, record=False)
    alone = evaluate(card["env_id"], ["pretrained"], seeds, 1, {"randomize": spec}, record=False, batched=False)
    stable = [b for b, a in zip(batch, alone) if _agrees(b.metrics[metric], a.metrics[metric])][:CHECKED_SEEDS]
    assert len(stable) == CHECKED_SEEDS, f"fewer than {CHECKED_SEEDS} of the first {DRAWS_TRIED} randomized draws are not chaotic"
    for r in stable:
        assert _agrees(r.metrics[metric], drawn["policies"]["pretrained"][metric][at[(r.seed, r.episode)]]), (r.seed, r.metrics)


def test_a_card_check_fails_on_an_episode_that_moved():
    """The check can fail: one recorded episode nudged by ten times the tolerance is not reproduced."""
    card, record = _recorded(CARDS[0])
    value = record["nominal"]["policies"]["pretrained"][card["primary_metric"]["name"]][0]
    assert _agrees(value, value) and not _agrees(value * (1 + 10 * EPISODE_REL), value)


@pytest.fixture(scope="module")
def residual_run(tmp_path_factory):
    """An (untrained) PPO model saved as a run trained in the biped's residual action mode."""
    import gymnasium as gym
    from stable_baselines3 import PPO

    run = tmp_path_factory.mktemp("run")
    env = gym.make("gaitgym/Biped-v0", action_mode="residual")
    PPO("MlpPolicy", env, n_steps=64, device="cpu", seed=0).save(run / "best_model.zip")  # seeded: its init must not follow other tests
    env.close()
    config = {"env_id": "gaitgym/Biped-v0", "algo": "ppo", "env_kwargs": {"action_mode": "residual", "random_start_phase": True}}
    (run / "config.yaml").write_text(yaml.safe_dump(config))
    return run


def test_trained_policy_carries_its_action_mode(residual_run):
    """Only the interface arguments travel with a policy (the action mode and preview horizons,
    defaults included; not training aids such as random starts)."""
    import gymnasium as gym

    from gaitgym.policies import interface_kwargs, make_policy
    from gaitgym.training.evaluate import policy_env_kwargs

    interface = {"action_mode": "residual", "residual_scale": 0.3, "preview_times": [0.1, 0.2]}
    assert interface_kwargs(str(residual_run), "gaitgym/Biped-v0") == interface
    assert interface_kwargs("pd", "gaitgym/Biped-v0") == {}
    assert policy_env_kwargs(residual_run, "gaitgym/Biped-v0", {"step_length": 0.03}) == {"step_length": 0.03, **interface}
    with pytest.raises(ValueError, match="action_mode='torque' \\(trained with 'residual'\\)"):
        policy_env_kwargs(residual_run, "gaitgym/Biped-v0", {"action_mode": "torque"})
    with pytest.raises(ValueError, match="make the env with \\{'action_mode': 'residual'\\}"):
        make_policy(str(residual_run), gym.make("gaitgym/Biped-v0"))
    # An untrained policy's deterministic action is ~0: in residual mode that replays the walking
    # pattern, which walks the whole episode (>1 m, as ik_playback); as servo targets it would fall.
    (result,) = evaluate("gaitgym/Biped-v0", [str(residual_run)], seeds=[0], record=False)
    assert result.metrics["distance"] > 1.0


def test_a_policy_trained_with_a_default_interface_refuses_another(tmp_path):
    """A run trained in the default ``action_mode=position`` records it (defaults included), so
    asking for ``residual`` at evaluation is refused with both values named."""
    import gymnasium as gym
    from stable_baselines3 import PPO

    from gaitgym.training.evaluate import policy_env_kwargs
    from gaitgym.training.run_config import resolve

    (tmp_path / "ppo.yml").write_text(yaml.safe_dump({"default": {"policy": "MlpPolicy"}}))
    cfg = resolve("gaitgym/Biped-v0", "ppo", hyperparams=tmp_path / "ppo.yml")  # no env kwargs: every field at its default
    assert cfg.env_config["action_mode"] == "position" and cfg.env_config["preview_times"] == [0.1, 0.2]
    PPO("MlpPolicy", gym.make("gaitgym/Biped-v0"), n_steps=64, device="cpu").save(tmp_path / "best_model.zip")
    cfg.save(tmp_path / "config.yaml")
    with pytest.raises(ValueError, match="action_mode='residual' \\(trained with 'position'\\)"):
        policy_env_kwargs(tmp_path, "gaitgym/Biped-v0", {"action_mode": "residual"})
    # a record from before env_config (only the overridden env_kwargs) means the defaults for the rest
    (tmp_path / "config.yaml").write_text(yaml.safe_dump({"env_id": "gaitgym/Biped-v0", "algo": "ppo", "env_kwargs": {}}))
    with pytest.raises(ValueError, match="action_mode='residual' \\(trained with 'position'\\)"):
        evaluate("gaitgym/Biped-v0", [str(tmp_path)], env_kwargs={"action_mode": "residual"}, record=False)


def _tool(name: str):
    import importlib.util

    path = Path(__file__).resolve().parents[1] / "tools" / f"{name}.py"
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_a_card_is_rescored_against_todays_baselines_without_its_run(tmp_path, monkeypatch):
    """``--rescore`` on a copy of the rig's card: the evaluation is today's (its n, every baseline,
    tuned ones included), the step count the saved model's own, and what only the training run knew
    is kept with the seeds it was measured on."""
    import shutil

    import gaitgym.policies as policies

    tool = _tool("ship_pretrained")
    shutil.copytree(PRETRAINED_DIR / "ProsthesisRig-v0", tmp_path / "ProsthesisRig-v0")
    monkeypatch.setattr(policies, "PRETRAINED_DIR", tmp_path)
    monkeypatch.setattr(tool, "PRETRAINED_DIR", tmp_path)
    before = yaml.safe_load((tmp_path / "ProsthesisRig-v0" / "card.yaml").read_text())
    assert tool.main(["--rescore", "ProsthesisRig-v0", "--seeds", "0", "1", "--draws", "4"]) == 0  # (few draws: the code, not the numbers)
    card = yaml.safe_load((tmp_path / "ProsthesisRig-v0" / "card.yaml").read_text())
    # the best model's steps: those of the evaluation that saved it, not the run's total
    best_at = before["eval_during_training"]["best_at_timesteps"]
    assert card["timesteps"] == tool.saved_timesteps(tmp_path / "ProsthesisRig-v0" / "model.zip") == best_at
    assert best_at < before["hyperparameters"]["n_timesteps"]
    assert card["evaluation"]["seeds"] == [0, 1] and card["evaluation"]["metrics"]["rmse_thigh"]["n"] == 2
    assert card["primary_metric"]["per_training_seed"] == before["primary_metric"]["per_training_seed"]
    measured_on = before["primary_metric"].get("per_training_seed_seeds", before["evaluation"]["seeds"])  # (a fresh card: its own)
    assert card["primary_metric"]["per_training_seed_seeds"] == measured_on
    curve = card["primary_metric"]["checkpoints"]
    assert curve[0][0] == 0 and curve[1][0] > 0  # from step 0: the base controller alone
    assert set(card["robustness"]["suite_mean"]) == set(policies.baseline_names("gaitgym/ProsthesisRig-v0")) | {"pretrained"}
    readme = (tmp_path / "ProsthesisRig-v0" / "README.md").read_text()
    command = "python tools/ship_pretrained.py --rescore ProsthesisRig-v0 --seeds 0 1 --draws 4"
    assert f"Re-scored against today's baselines: `{command}`" in readme
    record = json.loads((tmp_path / "ProsthesisRig-v0" / card["evaluation"]["per_episode"]).read_text())
    assert record["nominal"]["seeds"] == [0, 1] and len(record["randomized"]["seeds"]) == 4  # two seeds x two draws each
    assert set(record["nominal"]["policies"]) == set(card["robustness"]["suite_mean"])


@pytest.mark.parametrize("card_path", CARDS, ids=lambda p: Path(p).parent.name)
def test_a_cards_command_still_trains_the_recipe_it_records(card_path):
    """The card's ``command``, parsed by ``gaitgym train``'s own parser and resolved today, is the
    recipe in its ``hyperparameters`` (an env option added since, at its default, aside): what
    ``--retrain`` runs is what the card was trained with; and its model choice names a real file."""
    tool = _tool("ship_pretrained")
    card = yaml.safe_load(card_path.read_text())
    cfg = tool.card_recipe(card)
    assert cfg.seed == card["hyperparameters"]["seed"] and cfg.n_timesteps == card["hyperparameters"]["n_timesteps"]
    assert cfg.residual == card["residual_base"]
    assert tool.card_model(card) in ("best", "final") or 0 < tool.card_model(card) <= cfg.n_timesteps


def test_a_changed_recipe_is_refused_where_only_a_new_env_option_is_not(tmp_path):
    """``recipe``: a recorded env config that lacks an option added since (at its default) is the
    same recipe; a changed value, or a changed command, is not."""
    from gaitgym.training.run_config import RunConfig, recipe

    tool = _tool("ship_pretrained")
    card = yaml.safe_load((PRETRAINED_DIR / "CompassGait-v0" / "card.yaml").read_text())
    cfg = RunConfig(**card["hyperparameters"])
    older = RunConfig(**{**card["hyperparameters"], "seed": 7})
    dropped = sorted(older.env_config)[0]
    older.env_config = {k: v for k, v in older.env_config.items() if k != dropped}  # a record from before that option
    assert recipe(older) == recipe(cfg)
    changed = RunConfig(**card["hyperparameters"])
    changed.env_config = {**changed.env_config, dropped: "something else"}
    assert recipe(changed) != recipe(cfg)
    with pytest.raises(SystemExit, match="no longer trains the card's recipe: \\['n_timesteps'\\]"):
        tool.card_recipe({**card, "command": card["command"].replace("--timesteps 300000", "--timesteps 200000")})
    with pytest.raises(SystemExit, match="not a `gaitgym train` command"):
        tool.card_recipe({**card, "command": "rm -rf /"})
    with pytest.raises(SystemExit, match="names no best, final or checkpoint"):
        tool.card_model({"model": "model.pkl of somewhere"})


@pytest.mark.slow
@pytest.mark.timeout(120)  # about 3x its time on 2 busy cores: a test that grows past it fails
def test_retrain_trains_the_cards_own_command_for_each_seed_and_ships_the_cards_seed(tmp_path, monkeypatch):
    """``--retrain`` on a copy of the compass card cut to 2048 steps (command and record alike):
    one run per training seed with the card's recipe, then the card's seed's run shipped with the
    card's model choice and evaluation seeds, every run aggregated (the shipping itself is the
    ``--rescore`` test's; here it is recorded, not run)."""
    import argparse
    import shutil

    from gaitgym.training.run_config import RunConfig, recipe

    tool = _tool("ship_pretrained")
    shutil.copytree(PRETRAINED_DIR / "CompassGait-v0", tmp_path / "CompassGait-v0")
    card_file = tmp_path / "CompassGait-v0" / "card.yaml"
    card = yaml.safe_load(card_file.read_text())
    card["command"] = card["command"].replace("--timesteps 300000", "--timesteps 2048")
    card["hyperparameters"]["n_timesteps"] = 2048
    card_file.write_text(yaml.safe_dump(card, sort_keys=False))
    monkeypatch.setattr(tool, "PRETRAINED_DIR", tmp_path)
    shipped = []
    monkeypatch.setattr(tool, "main", lambda argv: shipped.append(argv) or 0)
    assert tool.retrain(argparse.Namespace(retrain="CompassGait-v0", training_seeds=[0, 1], runs=tmp_path / "runs")) == 0
    runs = sorted((tmp_path / "runs").iterdir())
    assert [RunConfig.load(r / "config.yaml").seed for r in runs] == [0, 1]
    assert all(recipe(RunConfig.load(r / "config.yaml")) == recipe(tool.card_recipe(card)) for r in runs)
    (argv,) = shipped
    assert argv[0] == str(runs[0]) and argv[argv.index("--model") + 1] == "final"
    assert argv[argv.index("--seeds") + 1 : argv.index("--episodes")] == [str(s) for s in card["evaluation"]["seeds"]]
    assert argv[argv.index("--training-runs") + 1 :] == [str(r) for r in runs]
