"""Hyperparameter sweeps with Optuna: TPE sampling, median pruning on the EvalCallback metric.

The study lives in an Optuna storage: by default an embedded SQLite file
``runs/sweeps/optuna.db``; with ``--storage postgresql://user@host/db`` (password from
``PGPASSWORD`` or ``~/.pgpass``, as for every libpq client) every machine that runs ``gaitgym
sweep`` with the same ``--study-name`` joins the same study: Optuna hands out trials through the
database, there is no scheduler of ours.  What makes that safe:

* each worker's TPE sampler has its own seed (``--seed`` mixed with the host, the process and 64
  random bits, so that containers sharing a host name and a PID differ too; printed), with the
  constant-liar heuristic, so workers never repeat each other's trials;
* workers send a heartbeat (``heartbeat``: whole seconds, at least 1); a trial whose worker died is
  failed after two missed beats by the next worker that starts a trial, and retried once with the
  same parameters.  A live worker that a busy database made miss its beats finds its trial failed
  when it reports it: it says so and goes on with its next trial (the retry runs the parameters
  again) instead of crashing;
* a study's trial folders ``runs/sweeps/<study>/`` belong to one storage (``storage.yaml``, the URL
  without its password): a study of the same name in another storage is refused there, rather
  than overwriting its ``trial_<n>/`` and ``best.yaml``;
* an SQLite database is created under a file lock (two workers starting a fresh study at once
  would race to create its tables);
* study names are plain names (letters, digits, ``_.-``), so a trial folder never leaves ``--runs``.

Each trial trains in its own run directory ``runs/sweeps/<study>/trial_<n>/`` with the sampled
values on top of the env's entry in ``<algo>.yml``; search spaces are in
``training/hyperparams/sweep.yml``.
"""

from __future__ import annotations

import os
import re
import secrets
import socket
import sys
import time
import warnings
import zlib
from contextlib import contextmanager, nullcontext
from pathlib import Path

import yaml

from gaitgym.training.run_config import HYPERPARAMS_DIR, RunConfig, resolve

__all__ = ["check_heartbeat", "check_study_name", "sample", "sweep", "worker_seed"]

_STUDY_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.-]{0,127}")


def _progress(total: int):
    from tqdm.auto import tqdm

    return tqdm(total=total, desc="trials", unit="trial")


def _optuna():
    try:
        import optuna
    except ImportError as exc:
        raise ValueError("gaitgym sweep needs Optuna: pip install 'gaitgym[sweep]'") from exc
    return optuna


def load_space(algo: str, path: Path | None = None) -> tuple[dict, dict]:
    path = Path(path) if path else HYPERPARAMS_DIR / "sweep.yml"
    try:
        table = yaml.safe_load(path.read_text())  # plain data only: a tag such as !!python/name is refused
    except (OSError, yaml.YAMLError) as exc:
        raise ValueError(f"cannot read the search space {path} as plain YAML data: {str(exc).splitlines()[0]}") from None
    if not isinstance(table, dict) or not all(isinstance(k, str) for k in table):
        raise ValueError(f"the search space {path} must map algorithm names to their spaces, got {type(table).__name__}")
    if algo not in table:
        raise ValueError(f"no search space for {algo!r} in sweep.yml; available: {[k for k in table if k != 'net_arch']}")
    return table[algo], table.get("net_arch", {})


def sample(trial, space: dict, net_arch: dict) -> dict:
    """Hyperparameter overrides for one trial from a search-space table."""
    out = {}
    for name, spec in space.items():
        kind = spec.get("type")
        if kind == "float":
            value = trial.suggest_float(name, spec["low"], spec["high"], log=spec.get("log", False))
        elif kind == "int":
            value = trial.suggest_int(name, spec["low"], spec["high"], log=spec.get("log", False))
        elif kind == "categorical":
            value = trial.suggest_categorical(name, spec["choices"])
        else:
            raise ValueError(f"search space entry {name}: type must be float, int or categorical, got {kind!r}")
        if name == "net_arch":
            out["policy_kwargs"] = {"net_arch": net_arch[value]}
        else:
            out[name] = value
    return out


def _objective(cfg_for, root: Path):
    optuna = _optuna()

    def objective(trial):
        from gaitgym.training.callbacks import EpisodeInfoCallback, SaveBestCallback, TrialEvalCallback
        from gaitgym.training.train import _eval_env, make_model, make_venv, model_venv, say_rounding

        cfg: RunConfig = cfg_for(trial)
        run_dir = root / f"trial_{trial.number}"
        run_dir.mkdir(parents=True, exist_ok=True)
        cfg.save(run_dir / "config.yaml")
        venv = model_venv(cfg, make_venv(cfg, cfg.n_envs, cfg.seed, run_dir / "monitor"))
        model = make_model(cfg, venv, tensorboard_log=str(run_dir / "logs"))
        evaluation = TrialEvalCallback(
            _eval_env(cfg),
            trial,
            eval_freq=max(cfg.eval_freq // cfg.n_envs, 1),
            n_eval_episodes=cfg.n_eval_episodes,
            deterministic=True,
            callback_on_new_best=SaveBestCallback(run_dir / "best_model.zip"),
        )
        say_rounding(model, cfg.n_timesteps, f"trial {trial.number}: --timesteps")
        try:
            model.learn(cfg.n_timesteps, callback=[EpisodeInfoCallback(), evaluation])
        finally:
            venv.close()
        if evaluation.pruned:
            raise optuna.TrialPruned()
        return evaluation.best_mean_reward

    return objective


def check_study_name(name: str) -> str:
    """A study name is also a folder under ``<runs>/sweeps``: plain names only."""
    if not isinstance(name, str) or not _STUDY_NAME.fullmatch(name) or ".." in name:
        raise ValueError(f"study name {name!r} must be letters, digits and _ . - (no path, no '..'), at most 128 characters")
    return name


def worker_seed(seed: int) -> int:
    """This worker's sampler seed: ``seed`` mixed with the host name, the process id and 64 random
    bits (workers in containers can share both the host name and the PID)."""
    mixed = f"{socket.gethostname()}:{os.getpid()}:{secrets.randbits(64)}"
    return (int(seed) * 1_000_003 + zlib.crc32(mixed.encode())) % 2**32


def check_heartbeat(heartbeat) -> int:
    """Seconds between a worker's heartbeats: a whole number >= 1 (Optuna counts whole seconds;
    0, negative, nan or inf would silently become 1 s or crash)."""
    if isinstance(heartbeat, bool) or not isinstance(heartbeat, (int, float)) or heartbeat != heartbeat or heartbeat < 1 \
            or heartbeat == float("inf") or int(heartbeat) != heartbeat:  # fmt: skip
        raise ValueError(f"heartbeat must be a whole number of seconds >= 1, got {heartbeat!r}")
    return int(heartbeat)


def _bind_to_storage(folder: Path, study_name: str, storage_url: str) -> None:
    """Record which storage the study folder's trials belong to; refuse a folder of another's."""
    from sqlalchemy.engine import make_url

    shown = make_url(storage_url).render_as_string(hide_password=True)
    record = folder / "storage.yaml"
    if record.is_file():
        try:
            owner = (yaml.safe_load(record.read_text()) or {}).get("storage")
        except yaml.YAMLError:
            owner = None
        if owner != shown:
            raise ValueError(f"{folder} holds the trials of study {study_name!r} in storage {owner!r}, not in {shown!r}: "
                             "give this sweep another --runs folder or --study-name")  # fmt: skip
        return
    folder.mkdir(parents=True, exist_ok=True)
    record.write_text(yaml.safe_dump({"study": study_name, "storage": shown}, sort_keys=False))


def _file_lock(path: Path):
    """A blocking inter-process lock (``filelock``: POSIX and Windows)."""
    from filelock import FileLock

    return FileLock(path)


@contextmanager
def _quiet_optuna(optuna):
    """Optuna warns that heartbeats and the constant liar are experimental at every worker start:
    nothing a user can act on (the features are what a shared sweep needs), so not shown."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
        yield


def _open_study(optuna, storage_url: str, study_name: str, sampler, pruner, heartbeat: float, lock: Path | None):
    """Create or join the study; concurrent creators are serialized (SQLite) or retried (servers)."""
    from optuna.storages import RDBStorage, RetryHeartbeatStaleTrialCallback
    from sqlalchemy.exc import IntegrityError, OperationalError, ProgrammingError

    for attempt in range(5):
        try:
            with _file_lock(lock) if lock is not None else nullcontext(), _quiet_optuna(optuna):
                storage = RDBStorage(
                    storage_url,
                    heartbeat_interval=heartbeat,
                    grace_period=2 * heartbeat,
                    heartbeat_stale_trial_callback=RetryHeartbeatStaleTrialCallback(max_retry=1),
                )
                return optuna.create_study(study_name=study_name, storage=storage, load_if_exists=True, direction="maximize",
                                           sampler=sampler, pruner=pruner)  # fmt: skip
        except ImportError as exc:  # SQLAlchemy has no driver for the URL's database
            scheme = storage_url.split("://", 1)[0]
            raise ValueError(f"--storage {scheme}://...: no database driver for it is installed ({exc}); gaitgym installs "
                             "SQLite's and PostgreSQL's (sqlite:///file.db, postgresql://user@host/db)") from None  # fmt: skip
        except (OperationalError, ProgrammingError, IntegrityError, optuna.exceptions.DuplicatedStudyError):
            if attempt == 4:
                raise
            time.sleep(0.5 * (attempt + 1))  # another worker is creating the same tables or study
    raise AssertionError("unreachable")


def sweep(
    env_id: str,
    algo: str,
    n_trials: int,
    storage: str | None = None,
    study_name: str | None = None,
    timesteps: int | None = None,
    root: Path | str = "runs",
    seed: int = 0,
    space: Path | None = None,
    progress: bool = True,
    heartbeat: int = 60,
    **settings,
):
    """Run ``n_trials`` trials of a (possibly shared) study; returns the Optuna study."""
    optuna = _optuna()
    heartbeat = check_heartbeat(heartbeat)
    space, net_arch = load_space(algo, space)
    study_name = check_study_name(study_name or f"{env_id.split('/')[-1]}__{algo}")
    resolve(env_id, algo, seed=seed, timesteps=timesteps, **settings)  # a bad env id or argument fails before any database work
    folder = Path(root) / "sweeps"
    folder.mkdir(parents=True, exist_ok=True)
    lock = None
    if storage is None:
        storage, lock = f"sqlite:///{(folder / 'optuna.db').resolve()}", folder / ".optuna.lock"
    elif storage.startswith("sqlite:///"):
        lock = Path(storage[len("sqlite:///") :] + ".lock")
    _bind_to_storage(folder / study_name, study_name, storage)
    sampler_seed = worker_seed(seed)
    print(f"sweep worker {socket.gethostname()}:{os.getpid()}: TPE sampler seed {sampler_seed}", file=sys.stderr)
    with _quiet_optuna(optuna):
        sampler = optuna.samplers.TPESampler(seed=sampler_seed, constant_liar=True)
    pruner = optuna.pruners.MedianPruner(n_startup_trials=2, n_warmup_steps=1)
    study = _open_study(optuna, storage, study_name, sampler, pruner, heartbeat, lock)

    def cfg_for(trial):
        return resolve(env_id, algo, seed=seed, timesteps=timesteps, overrides=sample(trial, space, net_arch), **settings)

    objective = _objective(cfg_for, folder / study_name)
    bar = _progress(n_trials) if progress else None
    for _ in range(n_trials):  # one trial a call: a trial failed by another worker must not end this one
        try:
            study.optimize(objective, n_trials=1, gc_after_trial=True)
        except ValueError as exc:
            if not str(exc).startswith("Cannot tell a FAIL trial"):
                raise
            print("warning: another worker took this one for dead (its heartbeats came late) and failed its trial, which is "
                  "retried with the same parameters; this result is dropped, the next trial starts", file=sys.stderr)  # fmt: skip
        if bar is not None:
            bar.update()
    if bar is not None:
        bar.close()
    completed = [t for t in study.trials if t.state == optuna.trial.TrialState.COMPLETE]
    if completed:
        best = {"value": study.best_value, "params": study.best_params, "trial": study.best_trial.number}
        (folder / study_name).mkdir(parents=True, exist_ok=True)
        (folder / study_name / "best.yaml").write_text(yaml.safe_dump(best, sort_keys=False))
    return study
