"""``make reproduce``'s comparison of a card's per-episode record (tools/reproduce.py): every
condition and policy of the record is compared episode by episode, and what moved is named."""

import importlib.util
import sys
from pathlib import Path


def _reproduce_tool():
    path = Path(__file__).resolve().parents[1] / "tools" / "reproduce.py"
    spec = importlib.util.spec_from_file_location("reproduce", path)
    module = importlib.util.module_from_spec(spec)
    sys.modules.setdefault("reproduce", module)  # (its dataclasses look their module up there)
    spec.loader.exec_module(module)
    return module


def test_every_condition_of_a_record_is_compared_episode_for_episode(tmp_path):
    """Two conditions, two policies: the one episode nudged past the tolerance (twice EPISODE_REL)
    is reported as moved with its metric and index; one nudged within it, and the others, reproduce."""
    tool = _reproduce_tool()
    rel = tool.EPISODE_REL
    record = {"nominal": {"policies": {"pd": {"rmse": [1.0, 2.0], "peak": [5.0, 6.0]}, "smc": {"rmse": [0.5, 0.6]}}},
              "leg_mass = 0.4": {"policies": {"pd": {"rmse": [1.5, 2.5]}, "smc": {"rmse": [0.7, 0.8]}}},
              "training_runs": {"run": [0.1, 0.2]}}  # fmt: skip
    again = {"nominal": {"policies": {"pd": {"rmse": [1.0, 2.0 * (1 + rel / 2)], "peak": [5.0, 6.0]}, "smc": {"rmse": [0.5, 0.6]}}},
             "leg_mass = 0.4": {"policies": {"pd": {"rmse": [1.5, 2.5]}, "smc": {"rmse": [0.7 * (1 + 2 * rel), 0.8]}}}}  # fmt: skip
    report = tool.Report(tmp_path)
    tool._episodes(report, "Env-v0", record, again)
    verdicts = {c.item: c for c in report.checks}
    assert set(verdicts) == {f"Env-v0: {c} {p}, every episode" for c in ("nominal", "leg_mass = 0.4") for p in ("pd", "smc")}
    moved = [c for c in report.checks if not c.ok]
    assert [c.item for c in moved] == ["Env-v0: leg_mass = 0.4 smc, every episode"]
    assert "1 moved" in moved[0].reproduced and "'rmse', 0" in moved[0].reproduced
    assert verdicts["Env-v0: nominal pd, every episode"].published == "4 values"
