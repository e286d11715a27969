"""``gaitgym demo``, the quick start's main job: what it prints and what it says it ran (a file of
its own, so that its minute runs beside the other CLI tests on the second core)."""

import csv
import re

import gymnasium as gym

from gaitgym.training.cli import main
from gaitgym.training.intervals import RANDOMIZED_EPISODES


def test_the_demo_says_what_it_ran_and_how_long_and_prints_no_impossible_bound(tmp_path, capsys):
    """``gaitgym demo`` on the ankle at nominal (its torques and errors skewed) and on the rig with
    2 draws of its suite's randomized condition: every table's interval of a quantity that cannot be
    negative stays at or above zero, a randomized condition over fewer than 200 draws shows its mean
    alone, and the summary names the env with its episodes, wall clock and CPU time (``demo.md``)."""
    for env_id, options in (("gaitgym/BionicAnkle-v0", ["--no-robustness"]), ("gaitgym/ProsthesisRig-v0", ["--draws", "2"])):
        out = tmp_path / env_id.split("/")[-1]
        assert main(["demo", "--env", env_id, *options, "--out", str(out)]) == 0
        summary = (out / "demo.md").read_text()
        assert f"| {env_id} |" in summary and re.search(r"\d+ episodes in \d+ s wall clock, \d+ s of CPU", summary)
        env = gym.make(env_id)
        nonnegative = {m.name for m in env.unwrapped.episode_metrics if m.limits[0] >= 0}
        rows = list(csv.DictReader((out / env_id.split("/")[-1] / "compare.csv").open()))
        checked = [r for r in rows if r["metric"] in nonnegative and r["ci_low"] not in ("", "nan")]
        assert checked and all(float(r["ci_low"]) >= 0 for r in checked)
        if "--no-robustness" not in options:
            drawn = list(csv.DictReader((out / env_id.split("/")[-1] / "robustness" / "randomized.csv").open()))
            assert drawn and all(int(r["n"]) < RANDOMIZED_EPISODES and r["ci_low"] in ("", "nan") for r in drawn)
    assert "episodes in" in capsys.readouterr().out  # (the summary printed too)
