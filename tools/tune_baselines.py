"""Tune the shipped baselines (``gaitgym tune``) and write their records to ``policies/tuned/``.

Every baseline with tunable parameters that competes on its env's primary metric is tuned with the
same budget (``--trials`` trials x the 5 tuning seeds, about the environment steps of a shipped
policy's training on the walkers), by the same rules (no more safety events than its defaults; the
walkers at least as fast as the shipped learned policy on the tuning seeds, ``--match-speed
pretrained``).  The ablations, which drop a constraint of the task, and the pelvis ``optimal``
(the plan for the nominal swing: at nominal settings it is ``optimal_informed``, tuned) are not.

    python tools/tune_baselines.py                       # all (about 30 min on 2 cores)
    python tools/tune_baselines.py --env gaitgym/ProsthesisRig-v0
"""

from __future__ import annotations

import argparse
import shutil
import sys
import tempfile
from pathlib import Path

SKIP = {"gaitgym/PelvisSwingAssist-v0": {"optimal"}}  # its tuned twin is optimal_informed's (module docstring)


def recipes(env_ids=None) -> list[tuple[str, str, list[str]]]:
    """(env id, baseline, extra ``gaitgym tune`` arguments) of every baseline this tool tunes."""
    from gaitgym.envs import ALL_ENV_IDS
    from gaitgym.policies import BASELINES, competing_baselines, pretrained_path

    out = []
    for env_id in env_ids or ALL_ENV_IDS:
        import gymnasium as gym

        walker = getattr(gym.make(env_id).unwrapped, "speed_metric", None) is not None
        extra = ["--match-speed", "pretrained"] if walker and pretrained_path(env_id) else []
        for name in competing_baselines(env_id):
            cls = BASELINES[env_id].get(name)
            if cls is not None and cls.tunable and name not in SKIP.get(env_id, ()):
                out.append((env_id, name, extra))
    return out


def redraw(env_ids=None) -> int:
    """The walkers' speed / cost-of-transport plots, drawn again from the shipped records."""
    from gaitgym.policies import TUNED_DIR
    from gaitgym.training.tune import load_record, plot_front

    for env_id, baseline, _ in recipes(env_ids):
        path = TUNED_DIR / env_id.split("/")[-1] / f"{baseline}.yaml"
        if path.is_file() and load_record(path, env_id)["rules"].get("speed_metric"):
            print(plot_front(load_record(path, env_id), path.with_suffix(".png")))
    return 0


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--env", nargs="+", help="env ids (default: all)")
    parser.add_argument("--trials", type=int, default=60)
    parser.add_argument("--plots-only", action="store_true", help="redraw the walkers' plots from the shipped records")
    args = parser.parse_args(argv)
    if args.plots_only:
        return redraw(args.env)

    import yaml

    from gaitgym.policies import TUNED_DIR
    from gaitgym.training.cli import main as cli
    from gaitgym.training.tune import _atomic_write

    for env_id, baseline, extra in recipes(args.env):
        with tempfile.TemporaryDirectory() as tmp:
            argv = ["tune", "--env", env_id, "--policy", baseline, "--trials", str(args.trials), *extra, "--out", tmp]
            print(f"gaitgym {' '.join(argv[:-2])}", flush=True)
            if cli(argv) != 0:
                return 1
            name = env_id.split("/")[-1]
            target = TUNED_DIR / name
            target.mkdir(parents=True, exist_ok=True)
            record = yaml.safe_load((Path(tmp) / name / "tuned" / f"{baseline}.yaml").read_text())
            record["command"] = f"gaitgym {' '.join(argv[:-2])}"  # (its --out was a temporary folder)
            _atomic_write(target / f"{baseline}.yaml", record)
            plot = Path(tmp) / name / "plots" / f"tune_{baseline}.png"
            if plot.is_file():
                shutil.copy(plot, target / f"{baseline}.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
