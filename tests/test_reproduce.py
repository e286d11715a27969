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


def test_a_terminated_reproduction_ends_the_gaitgym_process_it_started(tmp_path):
    """SIGTERM to ``tools/reproduce.py`` while its ``gaitgym`` child runs ends the child too (an
    orphaned demo went on writing ``results/`` after its parent was killed)."""
    import os
    import signal
    import subprocess
    import textwrap
    import time

    script = tmp_path / "run.py"
    script.write_text(textwrap.dedent(f"""
        import signal, subprocess, sys
        sys.path.insert(0, {str(Path(__file__).resolve().parents[1] / "tools")!r})
        import reproduce
        real = subprocess.Popen
        subprocess.Popen = lambda cmd, cwd: real(  # (a stand-in gaitgym: it writes its pid and waits)
            [sys.executable, "-c", "import os, time; open({str(tmp_path / 'child')!r}, 'w').write(str(os.getpid())); time.sleep(60)"])
        signal.signal(signal.SIGTERM, reproduce._interrupted)
        reproduce._gaitgym("demo")
    """))
    parent = subprocess.Popen([sys.executable, str(script)])
    for _ in range(200):
        if (tmp_path / "child").is_file() and (tmp_path / "child").read_text():
            break
        time.sleep(0.05)
    child = int((tmp_path / "child").read_text())
    parent.send_signal(signal.SIGTERM)
    assert parent.wait(timeout=30) != 0
    time.sleep(0.2)
    try:
        os.kill(child, 0)
        alive = open(f"/proc/{child}/stat").read().split()[2] != "Z"
    except ProcessLookupError:
        alive = False
    assert not alive, "the gaitgym child outlived its terminated parent"
