"""Training smoke runs through the CLI (slow): every algorithm, resume, Ctrl-C, seeds, sweeps."""

import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

ID = "gaitgym/BionicAnkle-v0"
pytestmark = pytest.mark.slow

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


def run_dirs(tmp_path):
    return sorted((tmp_path / "runs").glob("BionicAnkle-v0__*"))


@pytest.mark.parametrize("algo", ["ppo", "sac", "td3", "tqc"])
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
    assert list((run / "logs" / "from_0").glob("events.out.tfevents.*"))
    out = cli(
        "eval", "--env", ID, "--policy", str(run), "--seeds", "0", "--env-kwargs", "n_cycles=1", "--no-plots", "--out", str(tmp_path)
    ).stdout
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


def test_interrupt_leaves_a_loadable_checkpoint(tmp_path):
    # the child's output goes to a file, not a pipe: a full pipe would block it
    log = tmp_path / "train.log"
    with log.open("w") as sink:
        proc = subprocess.Popen([sys.executable, "-m", "gaitgym.training.cli", *train_args(tmp_path, "sac", 1_000_000)],
                                stdout=sink, stderr=subprocess.STDOUT, text=True)  # fmt: skip
        deadline = time.time() + 180
        while time.time() < deadline and not list((tmp_path / "runs").glob("*/checkpoints/model_*_steps.zip")):
            assert proc.poll() is None, f"training exited early ({proc.returncode}):\n{log.read_text()[-3000:]}"
            time.sleep(0.5)
        time.sleep(1.0)
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout=120)
        except subprocess.TimeoutExpired:
            proc.kill()
            pytest.fail(f"training did not stop within 120 s of SIGINT; its output:\n{log.read_text()[-3000:]}")
    err = log.read_text()
    assert proc.returncode == 130, err[-3000:]
    (run,) = run_dirs(tmp_path)
    status = yaml.safe_load((run / "status.yaml").read_text())
    assert status["status"] == "interrupted" and status["timesteps"] > 0
    from stable_baselines3 import SAC

    from gaitgym.training.train import latest_checkpoint

    checkpoint, stats = latest_checkpoint(run)
    assert checkpoint.name == f"model_{status['timesteps']}_steps.zip" and stats is not None
    assert SAC.load(checkpoint).num_timesteps == status["timesteps"]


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


def test_sweep_runs_trials_in_an_sqlite_study(tmp_path):
    space = tmp_path / "space.yml"
    space.write_text(
        yaml.safe_dump(
            {
                "ppo": {
                    "learning_rate": {"type": "float", "low": 1e-4, "high": 1e-3, "log": True},
                    "n_steps": {"type": "categorical", "choices": [64, 128]},
                }
            }
        )
    )
    args = [
        "sweep",
        "--env",
        ID,
        "--algo",
        "ppo",
        "--timesteps",
        "256",
        "--eval-freq",
        "128",
        "--n-eval-episodes",
        "1",
        "--hyperparams",
        str(tiny_yaml(tmp_path, "ppo")),
        "--space",
        str(space),
        "--runs",
        str(tmp_path / "runs"),
    ]
    out = cli(*args, "--trials", "2").stdout
    assert "2 trials" in out
    assert (tmp_path / "runs" / "sweeps" / "optuna.db").is_file()
    best = yaml.safe_load((tmp_path / "runs" / "sweeps" / "BionicAnkle-v0__ppo" / "best.yaml").read_text())
    assert set(best["params"]) == {"learning_rate", "n_steps"}
    out = cli(*args, "--trials", "1").stdout
    assert "3 trials" in out  # a second process joins the same study


def test_unknown_algorithm_and_bad_resume_are_clear_errors(tmp_path):
    r = cli("train", "--resume", str(tmp_path), check=False)
    assert r.returncode == 2 and "not a run directory" in r.stderr
    r = cli("train", "--env", ID, "--algo", "dqn", check=False)
    assert r.returncode == 2 and "invalid choice" in r.stderr


def test_batched_training_reproduces_dummy_vec_env_training(tmp_path):
    """``--vec-env batch`` steps the same physics as single envs, so a seeded PPO run learns the
    same weights bit for bit (2M-step ankle runs agree too: README, Benchmarks)."""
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
        assert torch.equal(value, weights[1][name]), name


def test_rl_zoo3_trains_our_ids_with_the_installed_yaml(tmp_path):
    """The README's rl-baselines3-zoo recipe: ``--gym-packages gaitgym`` and the installed YAML."""
    pytest.importorskip("rl_zoo3", reason="the [zoo] extra is not installed")
    from gaitgym.training.run_config import hyperparams_path

    args = ["--algo", "ppo", "--env", ID, "--gym-packages", "gaitgym", "--conf-file", str(hyperparams_path("ppo")), "-n", "256",
            "--hyperparams", "n_envs:2", "n_steps:128", "batch_size:64", "n_epochs:1", "--env-kwargs", "n_cycles:1",
            "--eval-freq", "-1", "-f", str(tmp_path / "logs"), "--seed", "0"]  # fmt: skip
    out = subprocess.run([sys.executable, "-m", "rl_zoo3.train", *args], cwd=tmp_path, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr[-3000:]
    (run,) = (tmp_path / "logs" / "ppo").glob("gaitgym-BionicAnkle-v0_*")
    assert (run / "gaitgym-BionicAnkle-v0.zip").is_file()
    assert "gaitgym" in (run / "gaitgym-BionicAnkle-v0" / "args.yml").read_text()  # the package rl-zoo3 imported
