"""Training smoke runs through the CLI (slow): every algorithm, resume, Ctrl-C, seeds, sweeps."""

import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

ID = "gaitgym/BionicAnkle-v0"
pytestmark = [pytest.mark.slow, pytest.mark.timeout(300)]  # the longest takes ~50 s on 2 busy cores

# tiny networks and early learning so a few hundred steps exercise the gradient updates
TINY = {
    "ppo": {"n_envs": 2, "n_steps": 128, "batch_size": 64, "n_epochs": 2, "normalize": True, "policy_kwargs": {"net_arch": [16]}},
    "sac": {"learning_starts": 100, "buffer_size": 2000, "batch_size": 32, "normalize": True, "policy_kwargs": {"net_arch": [16]}},
    "td3": {
        "learning_starts": 100,
        "buffer_size": 2000,
        "batch_size": 32,
        "noise_type": "normal",
        "noise_std": 0.1,
        "policy_kwargs": {"net_arch": [16]},
    },
    "ppo_lstm": {
        "n_envs": 2,
        "n_steps": 128,
        "batch_size": 64,
        "n_epochs": 2,
        "normalize": True,
        "policy": "MlpLstmPolicy",
        "policy_kwargs": {"net_arch": [16], "lstm_hidden_size": 8},
    },
    "tqc": {
        "learning_starts": 100,
        "buffer_size": 2000,
        "batch_size": 32,
        "normalize": True,
        "policy_kwargs": {"net_arch": [16], "n_critics": 2, "n_quantiles": 5},
    },
}


def cli(*args, check=True, **kwargs):
    return subprocess.run([sys.executable, "-m", "gaitgym.training.cli", *args], capture_output=True, text=True, check=check, **kwargs)


def tiny_yaml(tmp_path, algo) -> Path:
    path = tmp_path / f"{algo}.yml"
    path.write_text(yaml.safe_dump({ID: {**TINY[algo], "env_kwargs": {"n_cycles": 1}}}))
    return path


def train_args(tmp_path, algo, timesteps, *extra):
    return [
        "train",
        "--env",
        ID,
        "--algo",
        algo,
        "--timesteps",
        str(timesteps),
        "--hyperparams",
        str(tiny_yaml(tmp_path, algo)),
        "--eval-freq",
        "200",
        "--n-eval-episodes",
        "1",
        "--checkpoint-freq",
        "200",
        "--runs",
        str(tmp_path / "runs"),
        "--quiet",
        *extra,
    ]


def newest_checkpoint(run):
    return max((run / "checkpoints").glob("model_*_steps.zip"), key=lambda p: int(p.name.split("_")[1]))


def run_dirs(tmp_path):
    return sorted((tmp_path / "runs").glob("BionicAnkle-v0__*"))


@pytest.mark.parametrize("algo", ["ppo", "sac", "td3", "tqc", "ppo_lstm"])
def test_each_algorithm_trains_and_evaluates(tmp_path, algo):
    cli(*train_args(tmp_path, algo, 400))
    (run,) = run_dirs(tmp_path)
    assert run.name.startswith(f"BionicAnkle-v0__{algo}__0__")
    for name in ("config.yaml", "versions.yaml", "status.yaml", "best_model.zip", "final_model.zip"):
        assert (run / name).is_file(), name
    assert yaml.safe_load((run / "status.yaml").read_text())["status"] == "completed"
    assert yaml.safe_load((run / "versions.yaml").read_text())["mujoco"]
    progress = (run / "logs" / "from_0" / "progress.csv").read_text().splitlines()[0]
    assert "episode/reward/tracking" in progress and "episode/rmse_theta_y_deg" in progress  # reward terms and metrics
    assert "eval/rmse_theta_y_deg" in progress  # the deterministic policy's metrics at each evaluation
    assert list((run / "logs" / "from_0").glob("events.out.tfevents.*"))
    out = cli(
        "eval", "--env", ID, "--policy", str(run), "--seeds", "0", "--env-kwargs", "n_cycles=1", "--no-plots", "--out", str(tmp_path)
    ).stdout
    assert f"| {run.name} |" in out


def test_a_run_with_observation_history_resumes_and_is_scored_with_it(tmp_path):
    """``--frame-stack`` and ``--past-action`` travel with the run: the resumed model steps the same
    stacked inputs (its statistics are of the unstacked observation), and ``eval`` rebuilds them."""
    cli(*train_args(tmp_path, "ppo", 256, "--frame-stack", "3", "--past-action"))
    (run,) = run_dirs(tmp_path)
    config = yaml.safe_load((run / "config.yaml").read_text())
    assert (config["frame_stack"], config["past_action"]) == (3, True)
    cli("train", "--resume", str(run), "--timesteps", "512", "--quiet")
    assert yaml.safe_load((run / "status.yaml").read_text())["timesteps"] == 512
    out = cli("eval", "--env", ID, "--policy", str(run), "--seeds", "0", "--env-kwargs", "n_cycles=1", "--no-plots",
              "--out", str(tmp_path)).stdout  # fmt: skip
    assert f"| {run.name} |" in out


def test_resume_continues_the_step_counter(tmp_path):
    cli(*train_args(tmp_path, "sac", 400))
    (run,) = run_dirs(tmp_path)
    cli("train", "--resume", str(run), "--timesteps", "800", "--quiet")
    status = yaml.safe_load((run / "status.yaml").read_text())
    assert status == {"status": "completed", "timesteps": 800, "best_mean_reward": pytest.approx(status["best_mean_reward"])}
    assert (run / "checkpoints" / "model_800_steps.zip").is_file()
    resumed = (run / "logs" / "from_400" / "progress.csv").read_text().splitlines()
    steps = [int(float(row.split(",")[resumed[0].split(",").index("time/total_timesteps")])) for row in resumed[1:]]
    assert steps and min(steps) > 400 and max(steps) == 800
    assert (run / "logs" / "from_0" / "progress.csv").is_file()  # the first segment's logs are kept
    assert len(run_dirs(tmp_path)) == 1  # resume writes into the same run, no new directory
    # a second resume from the same checkpoint (the newer one gone) writes segments of its own
    first = {kind: sorted(p.read_bytes() for p in (run / kind / "from_400").rglob("*") if p.is_file()) for kind in ("logs", "eval")}
    for later in ("model_600_steps.zip", "model_800_steps.zip", "../final_model.zip"):
        (run / "checkpoints" / later).unlink(missing_ok=True)
    cli("train", "--resume", str(run), "--timesteps", "600", "--quiet")
    for kind in ("logs", "monitor", "eval"):
        assert (run / kind / "from_400_2").is_dir(), kind
    for kind, files in first.items():  # the earlier segment's files are untouched
        assert sorted(p.read_bytes() for p in (run / kind / "from_400").rglob("*") if p.is_file()) == files, kind


def test_a_signal_during_the_first_best_model_write_leaves_record_and_file_agreeing(tmp_path, monkeypatch, capsys):
    """SIGTERM while the first ``best_model.zip`` is written: no best model, no partial file, and
    ``status.yaml`` records no best score (it recorded the unsaved one, and a resume then kept a
    worse model as "best"); a resume removes what a kill -9 mid-write leaves, and its status holds
    exactly the score its best model carries."""
    import os
    import signal

    from gaitgym.training.run_config import resolve
    from gaitgym.training.storage import read_record
    from gaitgym.training.train import Interrupted, resume, train

    replace = os.replace

    def cut(src, dst, *args, **kwargs):
        if Path(dst).name == "best_model.zip":
            raise Interrupted(signal.SIGTERM)  # the signal lands between the temporary file's write and its rename
        return replace(src, dst, *args, **kwargs)

    cfg = resolve(ID, "ppo", timesteps=512, hyperparams=tiny_yaml(tmp_path, "ppo"), eval_freq=256, n_eval_episodes=1,
                  checkpoint_freq=256)  # fmt: skip
    with monkeypatch.context() as m:
        m.setattr(os, "replace", cut)
        result = train(cfg, root=tmp_path / "runs", quiet=True, progress=False)
    run = result.run_dir
    assert result.status == "interrupted" and not (run / "best_model.zip").exists()
    assert not list(run.rglob("*.tmp")), "an interrupted write left its temporary file"
    assert yaml.safe_load((run / "status.yaml").read_text())["best_mean_reward"] is None
    (run / ".best_model.zip.999999.tmp").write_bytes(b"half a zip")  # what a kill -9 mid-write leaves
    assert resume(run, quiet=True, progress=False).status == "completed"
    assert "removed .best_model.zip.999999.tmp, a partial write of an earlier process" in capsys.readouterr().err
    assert not list(run.rglob("*.tmp"))
    status = yaml.safe_load((run / "status.yaml").read_text())
    assert status["best_mean_reward"] == read_record(run / "best_model.zip")["mean_reward"]


def test_a_full_disk_stops_training_with_a_message_and_keeps_the_last_checkpoint(tmp_path, monkeypatch, capsys):
    """ENOSPC while the third checkpoint is written (half of it on disk): training stops with a
    message instead of a traceback, the partial file is gone, the two complete checkpoints stay,
    ``status.yaml`` says why; after space is freed a resume continues from the last one.  The same
    run then checks what a resume does with ``--timesteps`` at or below the steps done."""
    import errno

    from gaitgym.training import cli as cli_module
    from gaitgym.training import storage
    from gaitgym.training.run_config import resolve
    from gaitgym.training.train import resume, train

    class Full:  # a file on a disk that fills up: half the bytes land, then ENOSPC
        def __init__(self, f):
            self.f = f

        def __enter__(self):
            return self

        def __exit__(self, *exc):
            self.f.close()

        def write(self, data):
            self.f.write(data[: len(data) // 2])
            self.f.flush()
            raise OSError(errno.ENOSPC, "No space left on device")

        def __getattr__(self, name):
            return getattr(self.f, name)

    def full_disk(path, *args, **kwargs):
        f = open(path, *args, **kwargs)
        return Full(f) if "model_768_steps" in str(path) else f

    cfg = resolve(ID, "ppo", timesteps=1024, hyperparams=tiny_yaml(tmp_path, "ppo"), eval_freq=10_000, n_eval_episodes=1,
                  checkpoint_freq=256)  # fmt: skip
    with monkeypatch.context() as m:
        m.setattr(storage, "open", full_disk, raising=False)
        result = train(cfg, root=tmp_path / "runs", quiet=True, progress=False)
    run = result.run_dir
    assert result.status == "interrupted" and result.signal is None
    assert "is full (No space left on device writing" in result.reason and "model_768_steps.zip" in result.reason
    assert "the last complete checkpoint, checkpoints/model_512_steps.zip, is kept" in result.reason
    assert "gaitgym train --resume" in result.reason
    assert not list(run.rglob("*.tmp")), "the partial checkpoint was left on the full disk"
    assert sorted(p.name for p in (run / "checkpoints").glob("*.zip")) == ["model_256_steps.zip", "model_512_steps.zip"]
    status = yaml.safe_load((run / "status.yaml").read_text())
    assert status["status"] == "interrupted" and status["reason"] == result.reason
    assert cli_module._report(result) == 1 and "error: the disk holding" in capsys.readouterr().err

    with pytest.raises(ValueError, match="stopped at 512 steps .* already reach --timesteps 512: pass more than 512"):
        resume(run, quiet=True, progress=False, timesteps=512)
    assert resume(run, quiet=True, progress=False).status == "completed"  # space freed: on from the last checkpoint
    assert (run / "logs" / "from_512" / "progress.csv").is_file() and (run / "checkpoints" / "model_1024_steps.zip").is_file()
    again = resume(run, quiet=True, progress=False)
    assert (again.status, again.timesteps) == ("completed", 1024) and "already completed 1024 steps" in capsys.readouterr().err
    longer = resume(run, quiet=True, progress=False, timesteps=1280)  # continues from the end, not from an earlier checkpoint
    assert longer.timesteps == 1280 and (run / "logs" / "from_1024" / "progress.csv").is_file()


def test_a_run_stopped_before_its_first_checkpoint_can_be_resumed(tmp_path, monkeypatch, capsys):
    """A signal while the run was being set up (its folder and config written, no checkpoint yet)
    left a run that ``--resume`` refused forever: it now trains from step 0."""
    from gaitgym.training import train as train_module
    from gaitgym.training.run_config import resolve

    def stopped(cfg, run_dir, *args):
        raise KeyboardInterrupt  # SIGINT before the training loop's handler is in place

    cfg = resolve(ID, "ppo", timesteps=256, hyperparams=tiny_yaml(tmp_path, "ppo"), eval_freq=10_000, n_eval_episodes=1,
                  checkpoint_freq=256)  # fmt: skip
    with monkeypatch.context() as m, pytest.raises(KeyboardInterrupt):
        m.setattr(train_module, "_start", stopped)
        train_module.train(cfg, root=tmp_path / "runs", quiet=True, progress=False)
    (run,) = run_dirs(tmp_path)
    assert (run / "config.yaml").is_file() and not (run / "checkpoints").exists()
    result = train_module.resume(run, quiet=True, progress=False)
    assert (result.status, result.timesteps) == ("completed", 256)
    assert "has no checkpoint yet (it was stopped before its first one): training it from step 0" in capsys.readouterr().err
    assert yaml.safe_load((run / "status.yaml").read_text())["status"] == "completed"


def test_resume_falls_back_past_a_bad_but_complete_checkpoint(tmp_path, capsys):
    """A newest checkpoint whose zip is whole but whose data JSON, weights, statistics or optimizer
    entry is bad made resume fail though an older good one existed: it is skipped, saying why, and
    the resume says which checkpoint it used."""
    import io
    import json
    import shutil
    import zipfile

    import torch

    from gaitgym.policies.normalization import STATISTICS_ENTRY
    from gaitgym.training.run_config import RunConfig
    from gaitgym.training.train import usable_checkpoint

    cli(*train_args(tmp_path, "ppo", 512, "--checkpoint-freq", "256"))
    (run,) = run_dirs(tmp_path)
    kept = tmp_path / "kept"
    shutil.copytree(run / "checkpoints", kept)
    newest = run / "checkpoints" / "model_512_steps.zip"
    assert newest.is_file() and (run / "checkpoints" / "model_256_steps.zip").is_file()

    def rewrite(change):
        with zipfile.ZipFile(kept / newest.name) as z:
            entries = {n: z.read(n) for n in z.namelist()}
        change(entries)
        with zipfile.ZipFile(newest, "w") as z:
            for name, data in entries.items():
                z.writestr(name, data)

    def reshaped(entries):
        weights = torch.load(io.BytesIO(entries["policy.pth"]), weights_only=True)
        name = next(iter(weights))
        weights[name] = torch.zeros(tuple(weights[name].shape) + (2,))
        out = io.BytesIO()
        torch.save(weights, out)
        entries["policy.pth"] = out.getvalue()

    def short_statistics(entries):
        stats = json.loads(entries[STATISTICS_ENTRY])
        stats["observation"]["mean"], stats["observation"]["var"] = stats["observation"]["mean"][:-1], stats["observation"]["var"][:-1]
        entries[STATISTICS_ENTRY] = json.dumps(stats).encode()

    cases = {
        "JSONDecodeError": lambda e: e.update(data=b"{not json"),
        "RuntimeError": reshaped,
        "shape": short_statistics,
        "optimizer": lambda e: e.pop("policy.optimizer.pth"),
    }
    for why, change in cases.items():
        rewrite(change)
        capsys.readouterr()
        assert usable_checkpoint(RunConfig.load(run / "config.yaml"), run).name == "model_256_steps.zip", why  # what resume restores
        err = capsys.readouterr().err
        assert f"skipping checkpoint {newest.name}: " in err and why in err.split(f"skipping checkpoint {newest.name}: ")[1], (why, err)
        assert "resuming from checkpoint model_256_steps.zip" in err, why


def start_training(tmp_path, *extra, algo="sac", timesteps=1_000_000, log="train.log"):
    """A training process in the background; its output goes to a file (a full pipe would block it)."""
    sink = (tmp_path / log).open("w")
    cmd = [sys.executable, "-m", "gaitgym.training.cli", *train_args(tmp_path, algo, timesteps), *extra]
    return subprocess.Popen(cmd, stdout=sink, stderr=subprocess.STDOUT, text=True), tmp_path / log


def wait_for(proc, log, condition, what, timeout=180):
    deadline = time.time() + timeout
    while not condition():
        assert proc.poll() is None, f"training exited early ({proc.returncode}):\n{log.read_text()[-3000:]}"
        assert time.time() < deadline, f"no {what} within {timeout} s:\n{log.read_text()[-3000:]}"
        time.sleep(0.3)


def stop(proc, log, signum, timeout=120):
    proc.send_signal(signum)
    try:
        proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        pytest.fail(f"training did not stop within {timeout} s of {signal.Signals(signum).name}:\n{log.read_text()[-3000:]}")


def checkpoints(tmp_path, n=1):
    return lambda: len(list((tmp_path / "runs").glob("*/checkpoints/model_*_steps.zip"))) >= n


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_a_signal_leaves_a_loadable_checkpoint(tmp_path, signum):
    proc, log = start_training(tmp_path)
    wait_for(proc, log, checkpoints(tmp_path), "checkpoint")
    time.sleep(1.0)
    stop(proc, log, signum)
    assert proc.returncode == 128 + signum, log.read_text()[-3000:]  # 130 after SIGINT, 143 after SIGTERM
    (run,) = run_dirs(tmp_path)
    status = yaml.safe_load((run / "status.yaml").read_text())
    assert status["status"] == "interrupted" and status["timesteps"] > 0
    from stable_baselines3 import SAC

    from gaitgym.policies.normalization import zip_statistics

    checkpoint = newest_checkpoint(run)
    assert checkpoint.name == f"model_{status['timesteps']}_steps.zip" and zip_statistics(checkpoint) is not None
    assert SAC.load(checkpoint).num_timesteps == status["timesteps"]  # an ordinary SB3 zip (we made it: trusted)
    assert (run / "checkpoints" / "replay_buffer.npz").is_file()


def _processes_mentioning(text: str) -> list[int]:
    found = []
    for cmdline in Path("/proc").glob("[0-9]*/cmdline"):
        try:
            if text in cmdline.read_bytes().decode(errors="replace"):
                found.append(int(cmdline.parent.name))
        except OSError:
            continue
    return found


def test_interrupting_several_seeds_stops_every_child(tmp_path):
    proc, log = start_training(tmp_path, "--seeds", "0", "1")
    wait_for(proc, log, lambda: len({p.parts[-3] for p in (tmp_path / "runs").glob("*/checkpoints/model_*_steps.zip")}) == 2,
             "checkpoint of both seeds", timeout=300)  # fmt: skip
    stop(proc, log, signal.SIGINT)
    assert proc.returncode == 130, log.read_text()[-3000:]
    runs = run_dirs(tmp_path)
    assert len(runs) == 2
    for run in runs:  # each child saved its checkpoint and said so
        assert yaml.safe_load((run / "status.yaml").read_text())["status"] == "interrupted"
    time.sleep(1.0)
    assert _processes_mentioning(str(tmp_path / "runs")) == []  # no child left training


def test_a_run_in_training_cannot_be_resumed_by_a_second_process(tmp_path):
    proc, log = start_training(tmp_path)
    wait_for(proc, log, checkpoints(tmp_path), "checkpoint")
    (run,) = run_dirs(tmp_path)
    second = cli("train", "--resume", str(run), "--quiet", check=False)
    assert second.returncode == 2 and "is being trained by another process" in second.stderr
    stop(proc, log, signal.SIGINT)
    assert proc.returncode == 130


def test_after_kill_9_resume_keeps_the_best_model_and_its_score(tmp_path):
    import numpy as np

    from gaitgym.training.storage import read_record

    proc, log = start_training(tmp_path)
    wait_for(proc, log, lambda: checkpoints(tmp_path, 2)() and list((tmp_path / "runs").glob("*/best_model.zip")), "best model")
    proc.kill()  # SIGKILL: no handler runs, status.yaml is not written
    proc.wait()
    (run,) = run_dirs(tmp_path)
    before = read_record(run / "best_model.zip")["mean_reward"]
    latest = max(int(p.name.split("_")[1]) for p in (run / "checkpoints").glob("model_*_steps.zip"))
    cli("train", "--resume", str(run), "--timesteps", str(latest + 800), "--quiet")
    after = read_record(run / "best_model.zip")["mean_reward"]
    resumed = [np.load(p)["results"].mean(axis=1) for p in (run / "eval").glob("from_*/evaluations.npz") if p.parent.name != "from_0"]
    assert resumed, "the resumed segment evaluated nothing"
    # the best model is the better of the one before the kill and the resumed evaluations, never a worse one
    assert after == pytest.approx(max(before, max(r.max() for r in resumed)), abs=1e-4)
    assert yaml.safe_load((run / "status.yaml").read_text())["best_mean_reward"] == pytest.approx(after, abs=1e-4)


def test_resume_skips_a_torn_checkpoint(tmp_path):
    cli(*train_args(tmp_path, "ppo", 768))
    (run,) = run_dirs(tmp_path)
    *_, previous, latest = sorted(int(p.name.split("_")[1]) for p in (run / "checkpoints").glob("model_*_steps.zip"))
    torn = run / "checkpoints" / f"model_{latest}_steps.zip"
    torn.write_bytes(torn.read_bytes()[: torn.stat().st_size // 2])  # as if the machine died mid-write
    out = cli("train", "--resume", str(run), "--timesteps", "1024", "--quiet")
    assert f"skipping checkpoint model_{latest}_steps.zip" in out.stderr
    assert (run / "logs" / f"from_{previous}" / "progress.csv").is_file()  # continued from the one before
    assert yaml.safe_load((run / "status.yaml").read_text())["timesteps"] >= 1024


def test_resume_of_a_run_with_pickled_files_needs_trust(tmp_path):
    """A checkpoint whose statistics are a pickle (an older gaitgym's layout) is only read with --trust."""
    import zipfile

    from gaitgym.policies.normalization import STATISTICS_ENTRY

    cli(*train_args(tmp_path, "ppo", 256))
    (run,) = run_dirs(tmp_path)
    checkpoint = newest_checkpoint(run)

    with zipfile.ZipFile(checkpoint) as z:
        entries = {n: z.read(n) for n in z.namelist() if n != STATISTICS_ENTRY}
    with zipfile.ZipFile(checkpoint, "w") as z:
        for name, data in entries.items():
            z.writestr(name, data)
    import pickle

    marker = tmp_path / "pwned"
    payload = pickle.dumps(type("P", (), {"__reduce__": lambda self: (exec, (f"open({str(marker)!r}, 'w')",))})())
    checkpoint.with_name(checkpoint.name.replace("model_", "model_vecnormalize_")).with_suffix(".pkl").write_bytes(payload)
    out = cli("train", "--resume", str(run), "--timesteps", "512", "--quiet", check=False)
    assert out.returncode == 2 and "are a pickle" in out.stderr and "--trust" in out.stderr
    assert not marker.exists()


def test_several_seeds_run_in_parallel_processes(tmp_path):
    cli(*train_args(tmp_path, "ppo", 256), "--seeds", "0", "1")
    runs = run_dirs(tmp_path)
    assert sorted(r.name.split("__")[2] for r in runs) == ["0", "1"]
    out = cli(
        "compare",
        "--env",
        ID,
        "--policies",
        str(tmp_path / "runs" / "BionicAnkle-v0__ppo__*"),
        "--seeds",
        "0",
        "--env-kwargs",
        "n_cycles=1",
        "--no-plots",
        "--out",
        str(tmp_path),
    ).stdout
    assert "| BionicAnkle-v0__ppo |" in out
    import csv

    rows = list(csv.DictReader((tmp_path / "BionicAnkle-v0" / "compare.csv").open()))
    assert {int(r["n"]) for r in rows} == {2}  # both seeds' runs pooled into one policy


def sweep_args(tmp_path, timesteps=256, *extra):
    space = tmp_path / "space.yml"
    space.write_text(yaml.safe_dump({"ppo": {
        "learning_rate": {"type": "float", "low": 1e-4, "high": 1e-3, "log": True},
        "n_steps": {"type": "categorical", "choices": [64, 128]},
    }}))  # fmt: skip
    return ["sweep", "--env", ID, "--algo", "ppo", "--timesteps", str(timesteps), "--eval-freq", "128", "--n-eval-episodes", "1",
            "--hyperparams", str(tiny_yaml(tmp_path, "ppo")), "--space", str(space), "--runs", str(tmp_path / "runs"), *extra]  # fmt: skip


def study_trials(storage: str, name: str = "BionicAnkle-v0__ppo"):
    import optuna

    return optuna.load_study(study_name=name, storage=storage).get_trials(deepcopy=False)


def test_sweep_runs_trials_in_an_sqlite_study(tmp_path):
    args = sweep_args(tmp_path)
    out = cli(*args, "--trials", "2").stdout
    assert "2 trials" in out
    assert (tmp_path / "runs" / "sweeps" / "optuna.db").is_file()
    best = yaml.safe_load((tmp_path / "runs" / "sweeps" / "BionicAnkle-v0__ppo" / "best.yaml").read_text())
    assert set(best["params"]) == {"learning_rate", "n_steps"}
    out = cli(*args, "--trials", "1").stdout
    assert "3 trials" in out  # a second process joins the same study
    trials = study_trials(f"sqlite:///{tmp_path / 'runs' / 'sweeps' / 'optuna.db'}")
    assert len({t.params["learning_rate"] for t in trials}) == 3  # the second worker did not repeat the first's trials
    best_trial = tmp_path / "runs" / "sweeps" / "BionicAnkle-v0__ppo" / f"trial_{best['trial']}"
    assert f"| {best_trial.name} |" in cli("eval", "--env", ID, "--policy", str(best_trial), "--seeds", "0", "--no-plots",
                                           "--env-kwargs", "n_cycles=1", "--out", str(tmp_path)).stdout  # fmt: skip


def test_two_workers_can_create_a_fresh_sqlite_study_at_once(tmp_path):
    for attempt in range(3):
        folder = tmp_path / f"try{attempt}"
        folder.mkdir()
        args = [sys.executable, "-m", "gaitgym.training.cli", *sweep_args(folder, 128), "--trials", "1"]
        workers = [subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True) for _ in range(2)]
        for w in workers:
            out, err = w.communicate(timeout=300)
            assert w.returncode == 0, err[-3000:]
        assert len(study_trials(f"sqlite:///{folder / 'runs' / 'sweeps' / 'optuna.db'}")) == 2


def test_a_killed_workers_trial_is_failed_and_retried(tmp_path):
    import optuna

    storage = f"sqlite:///{tmp_path / 'runs' / 'sweeps' / 'optuna.db'}"
    log = tmp_path / "worker.log"
    with log.open("w") as sink:
        worker = subprocess.Popen([sys.executable, "-m", "gaitgym.training.cli", *sweep_args(tmp_path, 1_000_000, "--heartbeat", "1"),
                                   "--trials", "1"], stdout=sink, stderr=subprocess.STDOUT)  # fmt: skip

    def running():  # a trial running with its parameters drawn (on a loaded machine a kill can come in between)
        try:
            return any(t.state == optuna.trial.TrialState.RUNNING and t.params for t in study_trials(storage))
        except (KeyError, Exception):  # noqa: BLE001  (no database or study yet)
            return False

    wait_for(worker, log, running, "running trial with its parameters", timeout=120)
    time.sleep(2.0)  # a few heartbeats
    worker.kill()
    worker.wait()
    time.sleep(3.0)  # past the grace period (two heartbeats)
    cli(*sweep_args(tmp_path, 256, "--heartbeat", "1"), "--trials", "1")
    trials = study_trials(storage)
    states = [t.state for t in trials]
    assert optuna.trial.TrialState.RUNNING not in states and optuna.trial.TrialState.FAIL in states
    failed = next(t for t in trials if t.state == optuna.trial.TrialState.FAIL)
    retried = [t for t in trials if t.system_attrs.get("failed_trial") == failed.number]
    assert retried and retried[0].params == failed.params  # the next worker retried it with the same parameters


@pytest.fixture
def postgres(tmp_path):
    """A throwaway PostgreSQL server (Debian's binaries) on a free port; yields (url, env)."""
    import glob
    import os
    import shutil
    import socket
    import tempfile

    bins = sorted(glob.glob("/usr/lib/postgresql/*/bin"))
    if not bins:
        if os.environ.get("GAITGYM_REQUIRE_POSTGRES"):
            pytest.fail("PostgreSQL's server binaries are not installed (apt-get install postgresql)")
        pytest.skip("PostgreSQL's server binaries are not installed (apt-get install postgresql)")
    bindir = Path(bins[-1])
    as_user = ["runuser", "-u", "postgres", "--"] if os.geteuid() == 0 else []  # initdb refuses to run as root
    data = Path(tempfile.mkdtemp(prefix="gaitgym-pg-"))
    if as_user:
        shutil.chown(data, "postgres")
    (data / "pw").write_text("sweep-secret\n")
    if as_user:
        shutil.chown(data / "pw", "postgres")
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    subprocess.run([*as_user, str(bindir / "initdb"), "-D", str(data / "db"), "-U", "gaitgym", "--auth=scram-sha-256",
                    f"--pwfile={data / 'pw'}"], check=True, capture_output=True)  # fmt: skip
    options = f"-p {port} -k {data} -c listen_addresses=127.0.0.1"
    subprocess.run([*as_user, str(bindir / "pg_ctl"), "-D", str(data / "db"), "-o", options, "-w", "-l", str(data / "log"), "start"],
                   check=True, capture_output=True)  # fmt: skip
    try:
        yield f"postgresql://gaitgym@127.0.0.1:{port}/postgres", {**os.environ, "PGPASSWORD": "sweep-secret"}
    finally:
        subprocess.run([*as_user, str(bindir / "pg_ctl"), "-D", str(data / "db"), "-m", "immediate", "stop"], capture_output=True)
        shutil.rmtree(data, ignore_errors=True)


def test_two_workers_share_a_postgresql_study(tmp_path, postgres):
    url, env = postgres
    args = [sys.executable, "-m", "gaitgym.training.cli", *sweep_args(tmp_path, 256), "--storage", url, "--study-name", "shared",
            "--trials", "1"]  # fmt: skip
    workers = [subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env) for _ in range(2)]
    for w in workers:
        out, err = w.communicate(timeout=300)
        assert w.returncode == 0, err[-3000:]
    import os

    os.environ["PGPASSWORD"] = env["PGPASSWORD"]
    try:
        trials = study_trials(url, "shared")
    finally:
        del os.environ["PGPASSWORD"]
    assert len(trials) == 2 and all(t.state.name == "COMPLETE" for t in trials)
    assert trials[0].params != trials[1].params  # distinct trials, not one repeated


def test_unknown_algorithm_and_bad_resume_are_clear_errors(tmp_path):
    r = cli("train", "--resume", str(tmp_path), check=False)
    assert r.returncode == 2 and "not a run directory" in r.stderr
    r = cli("train", "--env", ID, "--algo", "dqn", check=False)
    assert r.returncode == 2 and "invalid choice" in r.stderr


def test_batched_training_reproduces_dummy_vec_env_training(tmp_path):
    """``--vec-env batch`` steps the same physics as single envs, so a seeded PPO run learns the
    same weights: bit for bit on one CPU, and within float32 rounding on any (the two paths'
    observations agree to 1e-9, tests/agreement.py, so their float32 casts differ by at most an
    ulp, 6e-8, which a few PPO updates carry into the weights far below 1e-5)."""
    import io
    import zipfile

    import torch

    weights = []
    for vec_env in ("dummy", "batch"):
        (tmp_path / vec_env).mkdir()
        cli(*train_args(tmp_path / vec_env, "ppo", 512, "--vec-env", vec_env))
        (run,) = run_dirs(tmp_path / vec_env)
        with zipfile.ZipFile(run / "final_model.zip") as z:
            weights.append(torch.load(io.BytesIO(z.read("policy.pth")), weights_only=True))
    assert weights[0].keys() == weights[1].keys()
    for name, value in weights[0].items():
        torch.testing.assert_close(value, weights[1][name], rtol=1e-5, atol=1e-6, msg=name)


def test_a_residual_run_records_its_base_and_evaluates_as_base_plus_correction(tmp_path):
    """``--residual smc``: the run's record names the base, and evaluation rebuilds the composition
    (the learned part sees the observation with the base action appended)."""
    import gymnasium as gym

    from gaitgym.policies import make_policy
    from gaitgym.policies.residual import ResidualPolicy

    cli(*train_args(tmp_path, "ppo", 256, "--residual", "smc", "--residual-scale", "0.1", "--vec-env", "batch"))
    (run,) = run_dirs(tmp_path)
    config = yaml.safe_load((run / "config.yaml").read_text())
    assert config["residual"] == "smc" and config["residual_scale"] == 0.1
    env = gym.make(ID, n_cycles=1)
    policy = make_policy(str(run), env)
    assert isinstance(policy, ResidualPolicy) and policy.scale == 0.1
    obs, _ = env.reset(seed=0)
    base = make_policy("smc", env).predict(obs)[0]
    assert np.all(np.abs(policy.predict(obs)[0] - base) <= 0.1 + 1e-6)  # a correction spans at most the scale


def test_rl_zoo3_trains_our_ids_with_the_installed_yaml(tmp_path):
    """The README's rl-baselines3-zoo recipe: ``--gym-packages gaitgym`` and the installed YAML."""
    pytest.importorskip("rl_zoo3", reason="the [zoo] extra is not installed")
    from gaitgym.training.run_config import hyperparams_path

    args = ["--algo", "ppo", "--env", ID, "--gym-packages", "gaitgym", "--conf-file", str(hyperparams_path("ppo")), "-n", "256",
            "--hyperparams", "n_envs:2", "n_steps:128", "batch_size:64", "n_epochs:1", "--env-kwargs", "n_cycles:1", "preview_times:[0.1]",
            "--eval-freq", "-1", "-f", str(tmp_path / "logs"), "--seed", "0"]  # fmt: skip
    out = subprocess.run([sys.executable, "-m", "rl_zoo3.train", *args], cwd=tmp_path, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr[-3000:]
    enjoy = subprocess.run([sys.executable, "-m", "rl_zoo3.enjoy", "--help"], capture_output=True, text=True)
    assert enjoy.returncode == 0, enjoy.stderr[-2000:]  # the [zoo] extra covers what rl-zoo's scripts import (requests)
    (run,) = (tmp_path / "logs" / "ppo").glob("gaitgym-BionicAnkle-v0_*")
    assert (run / "gaitgym-BionicAnkle-v0.zip").is_file()
    assert "gaitgym" in (run / "gaitgym-BionicAnkle-v0" / "args.yml").read_text()  # the package rl-zoo3 imported
    # the YAML's residual (rl-zoo's env_wrapper) travels with the run: gaitgym evaluates it as base + correction
    import gymnasium as gym

    from gaitgym.policies import make_policy
    from gaitgym.policies.residual import ResidualPolicy, from_env_wrapper

    base_name, scale = from_env_wrapper(yaml.safe_load(hyperparams_path("ppo").read_text())[ID]["env_wrapper"])  # the YAML's recipe
    env = gym.make(ID, n_cycles=1, preview_times=[0.1])
    policy = make_policy(str(run / "gaitgym-BionicAnkle-v0.zip"), env, trust=True)  # (rl-zoo's statistics are a pickle)
    assert isinstance(policy, ResidualPolicy) and policy.base.name == base_name and policy.scale == scale
    obs, _ = env.reset(seed=0)
    assert np.all(np.abs(policy.predict(obs)[0] - make_policy(base_name, env).predict(obs)[0]) <= scale + 1e-6)
    # its statistics are a pickle: refused without --trust; with it, evaluated in an env made with the
    # interface arguments it was trained with (one preview horizon: 20 observations, not 22)
    base = ["eval", "--env", ID, "--policy", str(run), "--seeds", "0", "--no-plots", "--out", str(tmp_path / "results")]
    refused = cli(*base, check=False)
    assert refused.returncode == 2 and "vecnormalize.pkl" in refused.stderr and "--trust" in refused.stderr
    scored = cli(*base, "--trust").stdout
    assert f"| {run.name} |" in scored
    # scored in the env settings of the run's args.yml, as rl-zoo's enjoy scores it, and the table says so
    assert "Env settings scored: n_cycles=1, preview_times=[0.1]." in scored
    assert "Env settings scored: preview_times=[0.1]." in cli(*base, "--trust", "--default-settings").stdout
    clash = cli(*base, "--trust", "--env-kwargs", "preview_times=[0.05]", check=False)
    assert clash.returncode == 2 and "preview_times=[0.05] (trained with [0.1])" in clash.stderr


def test_rl_zoo3_trains_observation_history_and_gaitgym_scores_it(tmp_path):
    """rl-zoo's ``frame_stack`` and the past-action wrapper in its ``env_wrapper`` (after the
    residual): the zoo's model is rebuilt with the same stacked inputs (its zip's observation space
    says their size; a policy rebuilt without them is refused for it)."""
    pytest.importorskip("rl_zoo3", reason="the [zoo] extra is not installed")
    from gaitgym.policies.history import WRAPPER as PAST_ACTION
    from gaitgym.training.run_config import hyperparams_path

    entry = yaml.safe_load(hyperparams_path("ppo").read_text())[ID]
    entry.update(frame_stack=2, env_wrapper=[*entry["env_wrapper"], PAST_ACTION], n_envs=2, n_steps=128, batch_size=64, n_epochs=1)
    conf = tmp_path / "ppo.yml"
    conf.write_text(yaml.safe_dump({ID: entry}))
    args = ["--algo", "ppo", "--env", ID, "--gym-packages", "gaitgym", "--conf-file", str(conf), "-n", "256",
            "--env-kwargs", "n_cycles:1", "--eval-freq", "-1", "-f", str(tmp_path / "logs"), "--seed", "0"]  # fmt: skip
    out = subprocess.run([sys.executable, "-m", "rl_zoo3.train", *args], cwd=tmp_path, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr[-3000:]
    (run,) = (tmp_path / "logs" / "ppo").glob("gaitgym-BionicAnkle-v0_*")
    import gymnasium as gym

    from gaitgym.policies import make_policy

    env = gym.make(ID, n_cycles=1)
    policy = make_policy(str(run / "gaitgym-BionicAnkle-v0.zip"), env, trust=True)
    history = policy.learned.history
    assert (history.frame_stack, history.past_action) == (2, True)
    obs, _ = env.reset(seed=0)
    for _ in range(3):
        obs, *_ = env.step(policy.predict(obs)[0])
    scored = cli("eval", "--env", ID, "--policy", str(run), "--seeds", "0", "--no-plots", "--trust", "--out", str(tmp_path / "r")).stdout
    assert f"| {run.name} |" in scored
