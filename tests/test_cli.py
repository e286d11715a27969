"""The gaitgym CLI: eval/compare write tables and plots with every policy and metric."""

import csv
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from gaitgym.training.cli import main, parse_env_kwargs
from gaitgym.training.intervals import MIN_EPISODES

ID = "gaitgym/BionicAnkle-v0"
BASELINES = ["zero", "ik_playback", "pd", "smc", "computed_torque"]
METRICS = ["rmse_theta_x", "rmse_theta_y", "peak_arc_torque", "rms_arc_torque", "peak_slider_force", "rms_slider_force", "return"]


def test_compare_writes_markdown_csv_and_plots(tmp_path, capsys):
    seeds = [str(s) for s in range(MIN_EPISODES)]  # the fewest episodes that get an interval
    assert main(["compare", "--env", ID, "--seeds", *seeds, "--env-kwargs", "n_cycles=1", "--out", str(tmp_path)]) == 0
    folder = tmp_path / "BionicAnkle-v0"
    text = (folder / "compare.md").read_text()
    for name in BASELINES:
        assert f"| {name} |" in text
        assert (folder / "plots" / f"{name}.png").stat().st_size > 10_000
    header = text.splitlines()[[i for i, line in enumerate(text.splitlines()) if line.startswith("| policy")][0]]
    for metric in METRICS:
        assert metric in header
    rows = list(csv.DictReader((folder / "compare.csv").open()))
    assert {(r["policy"], r["metric"]) for r in rows} >= {(p, m) for p in BASELINES for m in METRICS}
    smc = {r["metric"]: r for r in rows if r["policy"] == "smc"}
    assert float(smc["rmse_theta_y"]["ci_low"]) <= float(smc["rmse_theta_y"]["mean"]) <= float(smc["rmse_theta_y"]["ci_high"])
    assert int(smc["return"]["n"]) == MIN_EPISODES
    err = capsys.readouterr().err
    assert "compare.md" not in err
    from gaitgym.policies import baseline_names

    total = MIN_EPISODES * (len(baseline_names(ID)) + 1)  # the baselines (tuned ones included) and the shipped policy, x the seeds
    assert "BionicAnkle-v0: 100%" in err and f"{total}/{total}" in err


def test_eval_one_baseline(tmp_path, capsys):
    assert main(["eval", "--env", ID, "--policy", "pd", "--seeds", "3", "--no-plots", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "| pd |" in out
    assert (tmp_path / "BionicAnkle-v0" / "eval_pd.md").is_file()


def test_unknown_policy_is_a_clear_error(tmp_path, capsys):
    assert main(["eval", "--env", ID, "--policy", "nonsense", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "unknown policy 'nonsense'" in err and "smc" in err


def test_missing_checkpoint_is_a_clear_error(tmp_path, capsys):
    assert main(["eval", "--env", ID, "--policy", str(tmp_path / "missing.zip"), "--out", str(tmp_path)]) == 2
    assert "no run directory or model file" in capsys.readouterr().err


def test_env_kwargs_parse_yaml_values_and_nesting():
    assert parse_env_kwargs(["robot_mass=70", "walking_speed=null", "reward_weights.effort=-0.2", "preview_times=[0.1, 0.2]"]) == {
        "robot_mass": 70,
        "walking_speed": None,
        "reward_weights": {"effort": -0.2},
        "preview_times": [0.1, 0.2],
    }
    with pytest.raises(SystemExit, match="name=value"):
        parse_env_kwargs(["robot_mass"])


def test_list_runs_as_a_module():
    out = subprocess.run([sys.executable, "-m", "gaitgym.training.cli", "list"], capture_output=True, text=True, check=True).stdout
    assert ID in out and "smc" in out


def test_hyperparams_path_points_at_the_installed_yaml(capsys):
    assert main(["hyperparams", "ppo", "--path"]) == 0
    path = Path(capsys.readouterr().out.strip())
    assert path.is_file() and path.name == "ppo.yml" and "gaitgym/BionicAnkle-v0:" in path.read_text()
    assert main(["hyperparams", "sac"]) == 0
    assert "gaitgym/BionicAnkle-v0:" in capsys.readouterr().out


def test_video_without_the_video_extra_fails_before_evaluating(tmp_path, capsys, monkeypatch):
    import importlib.util

    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec", lambda name, *a: None if name.startswith("imageio") else real(name, *a))
    code = main(["eval", "--env", ID, "--policy", "pd", "--seeds", "0", "--out", str(tmp_path), "--video", str(tmp_path / "v.mp4")])
    assert code == 2
    assert "pip install 'gaitgym[video]'" in capsys.readouterr().err
    assert not (tmp_path / "BionicAnkle-v0").exists()  # nothing was evaluated


@pytest.mark.parametrize(
    "argv, message",
    [
        (["eval", "--env", ID, "--policy", "pd", "--episodes", "0"], "--episodes: must be a positive integer"),
        (["eval", "--env", ID, "--policy", "pd", "--episodes", "-1"], "--episodes: must be a positive integer"),
        (["compare", "--env", ID, "--seeds", "-1"], "--seeds: seeds must be non-negative"),
        (["train", "--env", ID, "--algo", "ppo", "--timesteps", "0"], "--timesteps: must be a positive integer"),
        (["train", "--env", ID, "--algo", "ppo", "--n-envs", "0"], "--n-envs: must be a positive integer"),
    ],
)
def test_bad_counts_are_refused_by_the_parser(argv, message, capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(argv)
    assert exit_info.value.code == 2 and message in capsys.readouterr().err


def test_an_unknown_env_id_leaves_no_run_directory(tmp_path, capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(["train", "--env", "gaitgym/Nope-v0", "--algo", "ppo", "--runs", str(tmp_path / "runs"), "--quiet"])
    assert exit_info.value.code == 2 and "unknown env id 'gaitgym/Nope-v0'" in capsys.readouterr().err
    assert not (tmp_path / "runs").exists() or not any((tmp_path / "runs").iterdir())
    assert main(["train", "--env", ID, "--algo", "ppo", "--env-kwargs", "robot_mass=-1", "--runs", str(tmp_path / "runs")]) == 2
    assert "AnkleConfig.robot_mass = -1" in capsys.readouterr().err
    assert not (tmp_path / "runs").exists() or not any((tmp_path / "runs").iterdir())


def test_a_sweep_stays_inside_its_runs_folder_and_keeps_passwords_off_the_command_line(tmp_path, capsys):
    base = ["sweep", "--env", ID, "--algo", "ppo", "--trials", "1", "--runs", str(tmp_path / "runs")]
    assert main([*base, "--study-name", "../../x"]) == 2
    assert "study name '../../x' must be letters" in capsys.readouterr().err
    assert main([*base, "--storage", "postgresql://me:secret@db.example/gaitgym"]) == 2
    assert "must not contain a password" in capsys.readouterr().err
    assert not (tmp_path / "x").exists() and not (tmp_path.parent / "x").exists()


def test_sweep_workers_get_different_sampler_seeds():
    """Two workers of one study with the same --seed must not sample the same trials -- also two
    that share a host name and a PID (containers on the host network, each in its PID namespace)."""
    from gaitgym.training.sweep import worker_seed

    code = "from gaitgym.training.sweep import worker_seed; print(worker_seed(0))"
    seeds = {subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout for _ in range(2)}
    assert len(seeds) == 2
    assert len({worker_seed(0) for _ in range(8)}) == 8  # one host, one PID


def test_a_storage_without_a_driver_is_a_named_error(tmp_path, capsys):
    argv = ["sweep", "--env", ID, "--algo", "ppo", "--trials", "1", "--runs", str(tmp_path / "runs"), "--storage", "mysql://u@h/db"]
    assert main(argv) == 2
    assert "--storage mysql://...: no database driver for it is installed" in capsys.readouterr().err


def test_sweep_heartbeats_are_whole_seconds_of_at_least_one(tmp_path, capsys):
    """0, -1 and nan became 1 s without a word, inf crashed, 2.5 was cut to 2: all refused."""
    from gaitgym.training.sweep import check_heartbeat

    base = ["sweep", "--env", ID, "--algo", "ppo", "--trials", "1", "--runs", str(tmp_path / "runs")]
    for bad in ("0", "-1", "nan", "inf", "2.5"):
        with pytest.raises(SystemExit):
            main([*base, "--heartbeat", bad])
        assert "argument --heartbeat" in capsys.readouterr().err
    assert check_heartbeat(1) == 1 and check_heartbeat(60.0) == 60
    for bad in (0, -1, float("nan"), float("inf"), 2.5, True, "60"):
        with pytest.raises(ValueError, match="heartbeat must be a whole number of seconds >= 1"):
            check_heartbeat(bad)
    assert not (tmp_path / "runs").exists()


def test_a_study_folder_belongs_to_one_storage(tmp_path, capsys):
    """A second study of the same name in another storage is refused in the first one's folder
    (it overwrote its trial_0/ and best.yaml); its own storage passes, and the password never
    reaches the record."""
    from gaitgym.training.sweep import _bind_to_storage

    folder = tmp_path / "runs" / "sweeps" / "BionicAnkle-v0__ppo"
    _bind_to_storage(folder, "BionicAnkle-v0__ppo", "postgresql://me:secret@db.example/gaitgym")
    assert "secret" not in (folder / "storage.yaml").read_text()
    _bind_to_storage(folder, "BionicAnkle-v0__ppo", "postgresql://me:secret@db.example/gaitgym")  # the same storage
    argv = [
        "sweep",
        "--env",
        ID,
        "--algo",
        "ppo",
        "--trials",
        "1",
        "--runs",
        str(tmp_path / "runs"),
        "--storage",
        f"sqlite:///{tmp_path / 'b.db'}",
    ]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert "holds the trials of study 'BionicAnkle-v0__ppo' in storage 'postgresql://me:***@db.example/gaitgym'" in err
    assert sorted(p.name for p in folder.iterdir()) == ["storage.yaml"]


def test_a_trial_failed_by_another_worker_does_not_end_this_one(tmp_path, monkeypatch, capsys):
    """Under load a live worker's beats came late, another worker failed its trial, and reporting
    it raised "Cannot tell a FAIL trial": the worker says so and runs its remaining trials."""
    import gaitgym.training.sweep as sweep_module

    calls = []

    class Study:
        trials = []

        def optimize(self, objective, n_trials, gc_after_trial):
            calls.append(n_trials)
            if len(calls) == 1:
                raise ValueError("Cannot tell a FAIL trial.")

    monkeypatch.setattr(sweep_module, "_open_study", lambda *args: Study())
    sweep_module.sweep(ID, "ppo", 3, root=tmp_path / "runs", progress=False)
    assert calls == [1, 1, 1]
    assert "failed its trial, which is retried with the same parameters" in capsys.readouterr().err


def test_compare_under_mismatch_writes_the_primary_metric_per_condition(tmp_path, capsys):
    """``--vary`` / ``--randomize``: the controllers keep the nominal model while the episodes run
    with a heavier or lighter wearer; PD (no load model) tracks worse under the heavier load."""
    argv = ["compare", "--env", ID, "--policies", "pd", "smc", "--seeds", "0", "--env-kwargs", "n_cycles=1", "--out", str(tmp_path)]
    assert main([*argv, "--vary", "robot_mass=40,120", "--randomize", "walking_speed=0.8:1.6", "--draws", "3"]) == 0
    folder = tmp_path / "BionicAnkle-v0"
    text = (folder / "robustness.md").read_text()
    assert "| policy | nominal | robot_mass = 40 | robot_mass = 120 |" in text and "| policy | nominal | randomized |" in text
    rows = list(csv.DictReader((folder / "robustness.csv").open()))
    assert {r["condition"] for r in rows} == {"nominal", "robot_mass = 40", "robot_mass = 120", "randomized"}
    means = {p: [float(r["mean"]) for r in rows if r["policy"] == p and r["condition"] != "nominal"] for p in ("pd", "smc")}
    assert "## Suite summary" in text and f"| {sum(means['smc']) / 3:.3g} | {np.median(means['smc']):.3g} |" in text  # 3 mismatched
    assert "rmse_worst_axis, median / worst episode:" in text and "Safety events (episodes in which each happened, k/n):" in text
    for name in ("robot_mass=40", "robot_mass=120", "randomized"):
        assert (folder / "robustness" / f"{name}.csv").is_file()
    assert (folder / "plots" / "vary_robot_mass.png").stat().st_size > 10_000
    pd = {
        r["metric"]: float(r["mean"]) for r in csv.DictReader((folder / "robustness" / "robot_mass=120.csv").open()) if r["policy"] == "pd"
    }
    light = {
        r["metric"]: float(r["mean"]) for r in csv.DictReader((folder / "robustness" / "robot_mass=40.csv").open()) if r["policy"] == "pd"
    }
    assert pd["rmse_worst_axis"] > 1.5 * light["rmse_worst_axis"]
    capsys.readouterr()
    assert main([*argv, "--vary", "nope=1,2"]) == 2
    assert "'nope' is not a parameter; randomizable: [" in capsys.readouterr().err
    assert not (tmp_path / "nope").exists()


def test_two_policies_under_one_label_are_refused_not_pooled():
    from gaitgym.training.evaluate import evaluate, policy_label

    assert policy_label("runs/R/best_model.zip") == "R" and policy_label("runs/R/final_model.zip") == "R/final"
    with pytest.raises(ValueError, match="would both be reported as 'R'"):
        evaluate(ID, ["runs/R/model.zip", "runs/R/best_model.zip"])


def test_compile_caches_the_kernels_and_a_first_run_says_so_once(tmp_path):
    """``gaitgym compile`` (what ``make install`` runs) on an empty kernel cache: one line names the
    env whose kernels compile; the next process finds them cached and says nothing -- also where
    it steps batches of other sizes than compile did, one env among them (training's evaluation
    env: a one-row batch has other array layouts, which a first training run once compiled)."""
    import os

    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path / "cache")}
    command = [sys.executable, "-m", "gaitgym", "compile", "--env", "gaitgym/ProsthesisRig-v0"]
    first = subprocess.run(command, env=env, capture_output=True, text=True, check=True)
    assert first.stderr.count("compiling gaitgym kernels for gaitgym/ProsthesisRig-v0 (first run only") == 1, first.stderr
    assert "gaitgym/ProsthesisRig-v0: kernels cached" in first.stdout
    again = subprocess.run(command, env=env, capture_output=True, text=True, check=True)
    assert "compiling" not in again.stderr, again.stderr
    use = ("import gymnasium as gym, gaitgym\n"
           "e = gym.make('gaitgym/ProsthesisRig-v0'); e.reset(seed=1); e.step(e.action_space.sample())\n"
           "for n in (1, 3):\n"
           "    v = gym.make_vec('gaitgym/ProsthesisRig-v0', num_envs=n); v.reset(seed=1); v.step(v.action_space.sample())")  # fmt: skip
    later = subprocess.run([sys.executable, "-c", use], env=env, capture_output=True, text=True, check=True)
    assert "compiling" not in later.stderr, later.stderr
    bad = subprocess.run([sys.executable, "-m", "gaitgym", "compile", "--env", "gaitgym/Ankle-v0"], env=env, capture_output=True, text=True)
    assert bad.returncode == 2 and "unknown env id 'gaitgym/Ankle-v0'; " in bad.stderr and "gaitgym's ids:" in bad.stderr


def test_repeated_seeds_or_policies_are_refused_not_pooled(tmp_path, capsys):
    """``--seeds 0 0 0`` scored one episode three times and ``--policies pd pd`` one policy twice,
    each pooled as if independent (intervals three times too narrow): refused, naming the repeat."""
    base = ["--env", ID, "--env-kwargs", "n_cycles=1", "--no-plots", "--out", str(tmp_path)]
    assert main(["eval", "--policy", "pd", "--seeds", "0", "0", "1", *base]) == 2
    assert "seeds must be distinct: [0] repeat" in capsys.readouterr().err
    assert main(["compare", "--policies", "pd", "smc", "pd", "--seeds", "0", *base]) == 2
    assert "policy 'pd' is named twice" in capsys.readouterr().err


def test_a_bad_device_or_hyperparameter_fails_before_a_run_folder_is_made(tmp_path, capsys):
    """``--device bogus`` and an unknown algorithm keyword passed construction and failed at the first
    update, leaving a run directory without a checkpoint: both are refused before anything is written."""
    runs = tmp_path / "runs"
    base = ["train", "--env", ID, "--algo", "ppo", "--timesteps", "64", "--runs", str(runs), "--quiet"]
    assert main([*base, "--device", "bogus"]) == 2
    assert "device 'bogus' is not a torch device" in capsys.readouterr().err
    (tmp_path / "ppo.yml").write_text(f"{ID}:\n  n_steps: 64\n  bogus_keyword: 3\n")
    assert main([*base, "--hyperparams", str(tmp_path / "ppo.yml")]) == 2
    assert "unexpected keyword argument 'bogus_keyword'" in capsys.readouterr().err
    assert not runs.exists() or not any(runs.iterdir())


@pytest.mark.parametrize("command", ["eval", "compare", "train", "sweep", "compile"])
def test_a_typo_in_an_env_id_is_named_with_the_nearest_id(command, capsys):
    """``eval`` and ``compare`` reported a typo'd env id as an unknown policy (and a bare
    ``BionicAnkle-v0`` with a traceback): every command names it and suggests the nearest id."""
    argv = [command, "--env", "gaitgym/BionicAnkel-v0"] + (["--algo", "ppo"] if command in ("train", "sweep") else [])
    argv += ["--policy", "pd"] if command == "eval" else []
    with pytest.raises(SystemExit) as exit_info:
        main(argv)
    err = capsys.readouterr().err
    assert exit_info.value.code == 2 and "unknown env id 'gaitgym/BionicAnkel-v0'; did you mean 'gaitgym/BionicAnkle-v0'?" in err
    with pytest.raises(SystemExit):
        main(["compare", "--env", "BionicAnkle-v0"])
    assert "did you mean 'gaitgym/BionicAnkle-v0'?" in capsys.readouterr().err


def test_a_missing_file_is_told_from_an_unknown_name(tmp_path, capsys):
    assert main(["eval", "--env", ID, "--policy", "pdd", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "unknown policy 'pdd'" in err and "did you mean 'pd'?" in err and "0%" not in err  # refused before any progress bar
    assert main(["eval", "--env", ID, "--policy", "runs/nosuch", "--out", str(tmp_path)]) == 2
    assert "no run directory or model file runs/nosuch" in capsys.readouterr().err


def test_version_and_defaults_in_help(capsys):
    from importlib.metadata import version

    with pytest.raises(SystemExit):
        main(["--version"])
    assert capsys.readouterr().out.strip() == f"gaitgym {version('gaitgym')}"
    with pytest.raises(SystemExit):
        main(["compare", "--help"])
    out = " ".join(capsys.readouterr().out.split())
    assert "episodes per seed (default: 1)" in out and "the default 0 ... 19" in out and "output folder (default: results)" in out


@pytest.mark.parametrize("algo, kwargs, asked", [("ppo", {"n_envs": 2, "n_steps": 128, "batch_size": 64}, 300), ("sac", {"n_envs": 2}, 5)])
def test_a_timestep_budget_sb3_rounds_up_is_said_and_predicted(algo, kwargs, asked, tmp_path, capsys):
    """A sweep's ``--timesteps 4096`` trained 8192 steps without a word: SB3 stops only between
    rollouts (or vector steps); ``trained_steps`` predicts what ``learn`` then trains, and the run says so."""
    import yaml

    from gaitgym.training.run_config import resolve
    from gaitgym.training.train import make_model, make_venv, say_rounding, trained_steps

    hp = tmp_path / "hp.yml"
    hp.write_text(yaml.safe_dump({"gaitgym/CompassGait-v0": kwargs}))
    cfg = resolve("gaitgym/CompassGait-v0", algo, timesteps=asked, hyperparams=hp)
    model = make_model(cfg, make_venv(cfg, cfg.n_envs, 0))
    predicted = trained_steps(model, asked)
    say_rounding(model, asked)
    err = capsys.readouterr().err
    assert f"--timesteps {asked} is no whole number of" in err and f"trains {predicted} steps" in err
    model.learn(asked)
    assert model.num_timesteps == predicted > asked


def test_every_table_says_which_env_settings_it_scored(tmp_path, capsys):
    """Nothing said which settings a table scored: the header names the arguments that differ from
    the env's defaults (an explicit one, a trained policy's interface), or says "defaults"."""
    base = ["compare", "--env", "gaitgym/CompassGait-v0", "--policies", "hipswing", "--seeds", "0", "--no-plots", "--out", str(tmp_path)]
    assert main(base) == 0
    assert "Env settings scored: defaults." in capsys.readouterr().out
    assert main([*base, "--env-kwargs", "n_steps=5", "max_torque=0.2"]) == 0
    out = capsys.readouterr().out
    assert "Env settings scored: max_torque=0.2, n_steps=5." in out
    assert "Env settings scored: max_torque=0.2, n_steps=5." in (tmp_path / "CompassGait-v0" / "compare.md").read_text()


def test_terminal_tables_fit_the_terminal_and_files_keep_everything():
    """Terminal tables ran 363 characters wide: a table wider than the terminal loses its intervals
    there, and if still too wide is transposed; text that fits is left alone."""
    from gaitgym.training.cli import fit_tables

    row = "| pd | " + " | ".join(f"{k}.25 [{k}.1, {k}.4]" for k in range(8)) + " |"
    header = "| policy | " + " | ".join(f"metric_{k} (m)" for k in range(8)) + " |"
    text = "\n".join(["# title", "", header, "|" + "---|" * 9, row, row.replace("pd", "smc")])
    assert fit_tables(text, 400) == text
    means = fit_tables(text, 150)
    assert max(map(len, means.splitlines())) <= 150 and "| pd | 0.25 | 1.25 |" in means and "[" not in means.split("\n", 1)[1]
    narrow = fit_tables(text, 60)
    assert max(len(line) for line in narrow.splitlines() if line.startswith("|")) <= 60
    assert "| metric (unit) | pd | smc |" in narrow and "| metric_3 (m) | 3.25 | 3.25 |" in narrow
    assert narrow.endswith("(means only, to fit the terminal: the intervals are in the written .md file)")


@pytest.mark.parametrize("env_id, field, unit, nominal", [("gaitgym/BionicAnkle-v0", "robot_mass", "kg", 60.0),
                                                           ("gaitgym/CompassGait-v0", "leg_mass", "", 0.5)])  # fmt: skip
def test_robustness_plots_carry_the_fields_unit_and_its_nominal_value(env_id, field, unit, nominal, tmp_path, monkeypatch):
    """The mismatch plots lacked the varied field's unit and where the nominal model lies (the
    compass walker's leg mass is its preset's where the config leaves it None)."""
    import gymnasium as gym
    import matplotlib.figure

    from gaitgym.training.evaluate import Summary
    from gaitgym.training.robustness import field_unit_and_nominal, plot_vary

    u = gym.make(env_id).unwrapped
    got_unit, at = field_unit_and_nominal(u.config, field)
    at = at if at is not None else u.nominal_value(field)
    assert (got_unit, at) == (unit, nominal)
    figures = []
    monkeypatch.setattr(matplotlib.figure.Figure, "savefig", lambda self, *a, **k: figures.append(self))
    rows = [(v, [Summary("pd", "rmse", "deg", 1.0 + v, 0.9 + v, 1.1 + v, 3)]) for v in (0.8 * nominal, 1.2 * nominal)]
    plot_vary(field, rows, "rmse", "title", tmp_path / "p.png", got_unit, at)
    (ax,) = figures[0].axes
    assert ax.get_xlabel() == (f"{field} ({unit})" if unit else field) and ax.get_ylabel() == "rmse (deg)"
    dashed = [line for line in ax.get_lines() if line.get_linestyle() == "--"]
    assert len(dashed) == 1 and list(dashed[0].get_xdata()) == [nominal, nominal]


def test_a_glob_of_run_directories_passes_the_early_policy_check(tmp_path, capsys):
    """The check that refuses a missing file before the progress bar starts expands globs first
    (a glob of run directories is a policy), and refuses one that matches nothing."""
    from gaitgym.training.evaluate import check_policies

    for name in ("BionicAnkle-v0__ppo__0__x", "BionicAnkle-v0__ppo__1__x"):
        (tmp_path / name).mkdir()
        (tmp_path / name / "best_model.zip").write_bytes(b"")
    check_policies(["pd", str(tmp_path / "BionicAnkle-v0__ppo__*")], ID)
    with pytest.raises(FileNotFoundError, match="no run directory or model matches"):
        check_policies([str(tmp_path / "nothing__*")], ID)
