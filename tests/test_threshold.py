"""Time to threshold (training/threshold.py): read from a run's own logs, against a baseline on the same episodes."""

from __future__ import annotations

import csv

import pytest

from gaitgym.training.threshold import eval_curve, reached

COLUMN = "eval/rmse_deg"


def write_segment(path, rows):
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="") as f:
        w = csv.DictWriter(f, ["time/total_timesteps", "time/time_elapsed", COLUMN])
        w.writeheader()
        for steps, seconds, value in rows:
            w.writerow({"time/total_timesteps": steps, "time/time_elapsed": seconds, COLUMN: "" if value is None else value})


def test_a_resumed_runs_wall_clock_adds_its_segments_and_rows_without_an_evaluation_are_skipped(tmp_path):
    write_segment(tmp_path / "logs" / "from_0" / "progress.csv", [(4096, 10, None), (10240, 25, 0.5), (20480, 50, 0.3)])
    # resumed from the 20 k checkpoint: its clock starts again at zero
    write_segment(tmp_path / "logs" / "from_20480" / "progress.csv", [(30720, 20, 0.2), (40960, 40, 0.1)])
    curve = eval_curve(tmp_path, COLUMN)
    assert curve == [(10240, 25.0, 0.5), (20480, 50.0, 0.3), (30720, 70.0, 0.2), (40960, 90.0, 0.1)]
    assert reached(curve, 0.25) == (30720, 70.0)
    assert reached(curve, 0.3) == (20480, 50.0)  # "at or below"
    assert reached(curve, 0.05) == (None, None)


def test_a_run_without_logs_or_without_the_metric_is_a_clear_error(tmp_path):
    with pytest.raises(FileNotFoundError, match="no logs/from_"):
        eval_curve(tmp_path, COLUMN)
    write_segment(tmp_path / "logs" / "from_0" / "progress.csv", [(4096, 10, None)])
    with pytest.raises(ValueError, match="logged no eval/rmse_deg"):
        eval_curve(tmp_path, COLUMN)
