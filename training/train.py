"""Stable-Baselines3 training runs: one directory per run, resumable, and nothing lost on a signal.

``runs/<EnvName>__<algo>__<seed>__<UTC time>/`` holds:

* ``config.yaml`` (resolved :class:`~gaitgym.training.run_config.RunConfig`, the env's whole
  resolved config included), ``versions.yaml`` (python, library versions, gaitgym's own commit:
  :mod:`gaitgym.training.provenance`), ``status.yaml`` (completed / interrupted, steps, best score);
* ``logs/from_<step>/`` -- TensorBoard events and ``progress.csv`` (SB3 scalars plus the
  per-episode ``episode/reward/*`` terms and physical metrics), one folder per (re)start
  (``from_<step>_2``, ``_3``, ... for a second resume from the same checkpoint: no segment is
  ever overwritten);
* ``monitor/from_<step>/`` -- SB3 Monitor CSVs; ``eval/from_<step>/evaluations.npz`` (the same segments);
* ``checkpoints/model_<n>_steps.zip`` (+ a rolling ``replay_buffer.npz`` for off-policy algorithms);
* ``best_model.zip`` (EvalCallback's best, with the score it was saved for) and ``final_model.zip``.

Every model zip carries its normalization statistics as plain numbers and is written atomically
(:mod:`gaitgym.training.storage`); nothing a run writes is a pickle.  SIGINT and SIGTERM save a
checkpoint and return ``status="interrupted"``.  A run is locked while a process trains it.
:func:`resume` continues from the newest checkpoint that restores completely (a torn or bad one
is skipped, with a message) with the same config and statistics, keeps the best model and its score, and never
unpickles anything: the model is rebuilt from the config and only its tensors are read.  A run
stopped before its first checkpoint starts again from step 0; a completed run ends with a
checkpoint of its last step, so a longer ``--timesteps`` continues from there.  A full disk stops
training with a message (``status.yaml``'s ``reason``), the partial file removed and every complete
checkpoint kept.
"""

from __future__ import annotations

import errno
import json
import re
import signal
import sys
import threading
import zipfile
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path

import yaml

from gaitgym.training.callbacks import EpisodeInfoCallback, MetricEvalCallback, RollingCheckpointCallback, SaveBestCallback, save_checkpoint
from gaitgym.training.provenance import versions
from gaitgym.training.run_config import RunConfig
from gaitgym.training.storage import (
    INTERFACE_ATTRIBUTE,
    RunLock,
    atomic_write,
    load_replay_buffer,
    read_record,
    remove_leftovers,
    save_model,
    valid_checkpoint,
)

__all__ = [
    "TrainResult",
    "algorithm_class",
    "usable_checkpoint",
    "make_model",
    "eval_seed",
    "make_venv",
    "model_venv",
    "new_run_dir",
    "resume",
    "say_rounding",
    "train",
    "trained_steps",
    "versions",
]

# the counters of an SB3 model's state besides its tensors (plain numbers in the zip's JSON "data")
_COUNTERS = ("num_timesteps", "_n_updates", "_episode_num")


@dataclass(frozen=True)
class TrainResult:
    run_dir: Path
    status: str  # "completed" | "interrupted"
    timesteps: int
    signal: int | None = None  # the signal that interrupted the run
    reason: str | None = None  # why it stopped, where not a signal (a full disk)


class Interrupted(KeyboardInterrupt):
    """SIGINT or SIGTERM arrived while training."""

    def __init__(self, signum: int):
        super().__init__(signal.Signals(signum).name)
        self.signum = signum


def algorithm_class(name: str):
    import stable_baselines3 as sb3

    contrib = {"tqc": "TQC", "ppo_lstm": "RecurrentPPO"}  # sb3-contrib's (rl-zoo's names)
    if name in contrib:
        try:
            import sb3_contrib
        except ImportError as exc:
            raise ValueError(f"{name} ({contrib[name]}) needs sb3-contrib: pip install sb3-contrib") from exc
        return getattr(sb3_contrib, contrib[name])
    classes = {"ppo": sb3.PPO, "sac": sb3.SAC, "td3": sb3.TD3}
    if name not in classes:
        raise ValueError(f"unknown algorithm {name!r}; allowed: {[*classes, *contrib]}")
    return classes[name]


def _algo_kwargs(kwargs: dict, action_dim: int) -> dict:
    """Algorithm kwargs; rl-zoo's ``noise_type: normal`` + ``noise_std`` become a NormalActionNoise."""
    import numpy as np
    from stable_baselines3.common.noise import NormalActionNoise

    out = dict(kwargs)
    noise_type, noise_std = out.pop("noise_type", None), out.pop("noise_std", None)
    if noise_type is not None:
        if noise_type != "normal":
            raise ValueError(f"noise_type must be 'normal', got {noise_type!r}")
        out["action_noise"] = NormalActionNoise(np.zeros(action_dim), float(noise_std or 0.1) * np.ones(action_dim))
    return out


def make_model(cfg: RunConfig, venv, verbose: int = 0, **extra):
    """A fresh SB3 model of ``cfg`` on ``venv`` (training, resuming and sweeps build it alike)."""
    import torch

    from gaitgym.policies.sb3 import policy_kwargs_for_sb3

    try:
        torch.device(cfg.device)
    except (RuntimeError, TypeError) as exc:
        raise ValueError(f"device {cfg.device!r} is not a torch device (e.g. cpu, cuda, cuda:0): {exc}") from None
    try:
        model = algorithm_class(cfg.algo)(
            cfg.policy,
            venv,
            seed=cfg.seed,
            device=cfg.device,
            verbose=verbose,
            policy_kwargs=policy_kwargs_for_sb3(cfg.policy_kwargs),
            **_algo_kwargs(cfg.algo_kwargs, venv.action_space.shape[0]),
            **extra,
        )
    except TypeError as exc:
        raise ValueError(f"bad hyperparameters for {cfg.algo}: {exc}") from None
    setattr(model, INTERFACE_ATTRIBUTE, cfg.model_record())  # every zip of it carries what it was trained with
    return model


def trained_steps(model, steps: int) -> int:
    """How many environment steps ``model.learn(steps)`` runs from where the model stands: SB3 stops
    only between rollouts (on-policy: ``n_steps`` x ``n_envs`` each) or vector steps (``n_envs``),
    so a total that is no multiple of them is rounded up."""
    chunk = int(getattr(model, "n_steps", 1)) * int(model.n_envs)
    done = int(model.num_timesteps)
    return done + -(-(steps - done) // chunk) * chunk if steps > done else done


def say_rounding(model, steps: int, what: str = "--timesteps") -> None:
    """Tell the user where SB3 will train past ``steps`` (rather than overshooting without a word)."""
    end = trained_steps(model, steps)
    if end != steps:
        chunk = f"{model.n_steps} steps x {model.n_envs} envs" if hasattr(model, "n_steps") else f"{model.n_envs} envs"
        print(f"{what} {steps} is no whole number of {type(model).__name__} rollouts ({chunk}): trains {end} steps", file=sys.stderr)


def make_venv(cfg: RunConfig, n_envs: int, seed: int, monitor_dir: Path | None = None):
    """SB3 VecEnv of ``cfg.env_id``: ``dummy``, ``subproc`` or ``batch`` (``mujoco.batch`` physics),
    wrapped in a :class:`~gaitgym.policies.residual.ResidualVecEnv` for a residual policy and a
    :class:`~gaitgym.policies.history.PastActionVecEnv` where observations carry the past action
    (below normalization; the frame stack goes above it: :func:`model_venv`).

    Subprocess workers get the ``gaitgym:`` form of the id so that they register it themselves.  An
    env without a batch-ready task (no ``task_class``) falls back to DummyVecEnv, saying so.
    """
    import gymnasium as gym
    from gymnasium.envs.registration import load_env_creator
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv, VecMonitor

    import gaitgym  # noqa: F401

    env_id = cfg.env_id if ":" in cfg.env_id else f"gaitgym:{cfg.env_id}"
    venv = None
    if cfg.vec_env == "batch":
        env_class = load_env_creator(gym.spec(env_id.split(":", 1)[1]).entry_point)
        if getattr(env_class, "task_class", None) is not None:
            from gaitgym.training.vec_env import BatchVecEnv

            venv = BatchVecEnv(env_class, n_envs, cfg.env_kwargs, seed=seed)
            if monitor_dir is not None:
                monitor_dir.mkdir(parents=True, exist_ok=True)
            venv = VecMonitor(venv, str(monitor_dir / "batch") if monitor_dir else None)
        else:
            print(f"{cfg.env_id} has no batch-ready task: using DummyVecEnv instead of --vec-env batch", file=sys.stderr)
    if venv is None:
        vec_cls = SubprocVecEnv if cfg.vec_env == "subproc" and n_envs > 1 else DummyVecEnv
        venv = make_vec_env(
            env_id,
            n_envs=n_envs,
            seed=seed,
            vec_env_cls=vec_cls,
            env_kwargs=cfg.env_kwargs,
            monitor_dir=str(monitor_dir) if monitor_dir else None,
        )
    if cfg.residual is not None:  # the learned part corrects a baseline's actions
        from gaitgym.policies.residual import ResidualVecEnv, make_base

        base = make_base(cfg.residual, gym.make(cfg.env_id.split(":", 1)[-1], **cfg.env_kwargs), cfg.env_id, cfg.residual_params)
        venv = ResidualVecEnv(venv, base, cfg.residual_scale)
    if cfg.past_action:
        from gaitgym.policies.history import PastActionVecEnv

        venv = PastActionVecEnv(venv)
    return venv


def model_venv(cfg: RunConfig, venv, statistics=None, training: bool = True):
    """What the model steps: ``venv`` (:func:`make_venv`) normalized as ``cfg`` says (fresh, or
    from ``statistics``), then its last ``cfg.frame_stack`` observations stacked (SB3's
    ``VecFrameStack``, above normalization as rl-zoo stacks: :mod:`gaitgym.policies.history`)."""
    from stable_baselines3.common.vec_env import VecFrameStack, VecNormalize

    if statistics is not None:
        venv = statistics.to_vecnormalize(venv, training=training)
    elif cfg.normalize is not None and training:
        venv = VecNormalize(venv, **cfg.normalize)
    elif cfg.normalize is not None:  # an evaluation env: its statistics are the training env's (EvalCallback syncs them)
        keep = {k: v for k, v in cfg.normalize.items() if k in ("norm_obs", "clip_obs", "epsilon")}
        venv = VecNormalize(venv, training=False, norm_reward=False, **keep)
    return VecFrameStack(venv, cfg.frame_stack) if cfg.frame_stack > 1 else venv


def new_run_dir(root: Path, env_id: str, algo: str, seed: int) -> Path:
    """A fresh ``<EnvName>__<algo>__<seed>__<UTC time>`` folder; never reuses an existing one."""
    stamp = datetime.now(timezone.utc).strftime("%Y%m%dT%H%M%SZ")
    base = Path(root) / f"{env_id.split('/')[-1]}__{algo}__{seed}__{stamp}"
    base.parent.mkdir(parents=True, exist_ok=True)
    for i in range(1000):
        path = base if i == 0 else base.with_name(f"{base.name}-{i}")
        try:
            path.mkdir()
            return path
        except FileExistsError:
            continue
    raise RuntimeError(f"cannot create a new run directory next to {base}")


def _write_status(run_dir: Path, status: str, model, reason: str | None = None) -> None:
    """``status.yaml``; its best score is the one ``best_model.zip`` carries (None without one), so
    the record and the file never disagree -- even where a signal cut the best model's write."""
    best = _previous_best(run_dir)
    data = {"status": status, "timesteps": int(model.num_timesteps), "best_mean_reward": None if best == -float("inf") else float(best)}
    if reason is not None:
        data["reason"] = reason
    atomic_write(run_dir / "status.yaml", yaml.safe_dump(data).encode())


def _previous_best(run_dir: Path) -> float:
    """The score ``best_model.zip`` was saved for (it carries it), so a resumed run only replaces
    it with a better one -- even after ``kill -9``, when ``status.yaml`` is stale or missing."""
    record = read_record(run_dir / "best_model.zip") if (run_dir / "best_model.zip").is_file() else None
    if record is not None and "mean_reward" in record:
        return float(record["mean_reward"])
    if (run_dir / "best_model.zip").is_file():  # written by an older gaitgym: the best evaluation on disk
        import numpy as np

        scores = [np.load(p)["results"].mean(axis=1).max() for p in (run_dir / "eval").glob("from_*/evaluations.npz")]
        return float(max(scores)) if scores else float("inf")  # unknown: keep the file rather than risk it
    return -float("inf")


def eval_seed(cfg: RunConfig) -> int:
    """The seed of a run's evaluation episodes: its eval env is reseeded with it before every
    evaluation (MetricEvalCallback), so each evaluation scores the same episodes."""
    return cfg.seed + 10_000


def _eval_env(cfg: RunConfig):
    env = make_venv(cfg, 1, eval_seed(cfg))
    return model_venv(cfg, env, training=False)


class _Signals:
    """SIGINT and SIGTERM raise :class:`Interrupted` in the main thread while training; while the
    final checkpoint is written they are held off.  (A non-interactive shell starts background
    jobs with SIGINT ignored, and Python keeps it so: the handler is installed regardless.)"""

    NAMES = (signal.SIGINT, signal.SIGTERM)

    def __enter__(self):
        self.active = threading.current_thread() is threading.main_thread()
        self.previous = {s: signal.signal(s, self._raise) for s in self.NAMES} if self.active else {}
        return self

    @staticmethod
    def _raise(signum, frame):
        raise Interrupted(signum)

    def hold(self) -> None:
        for s in self.previous:
            signal.signal(s, signal.SIG_IGN)

    def __exit__(self, *exc):
        for s, handler in self.previous.items():
            signal.signal(s, handler)


def _segment(run_dir: Path, steps: int) -> str:
    """The log segment of a (re)start at ``steps``: ``from_<steps>``, or ``from_<steps>_<k>`` where
    an earlier start from the same steps (a resume from the same checkpoint) wrote that one."""
    name, k = f"from_{steps}", 1
    while any((run_dir / kind / name).exists() for kind in ("logs", "monitor", "eval")):
        k += 1
        name = f"from_{steps}_{k}"
    return name


def _learn(model, cfg: RunConfig, run_dir: Path, steps: int, reset: bool, quiet: bool, progress: bool, segment: str) -> TrainResult:
    from stable_baselines3.common.logger import configure

    # every (re)start writes its own logs (segment: _segment): nothing is overwritten
    formats = ["csv", "tensorboard"] + ([] if quiet else ["stdout"])
    model.set_logger(configure(str(run_dir / "logs" / segment), formats))
    eval_env = _eval_env(cfg)
    n = cfg.n_envs
    evaluation = MetricEvalCallback(
        eval_env,
        eval_seed=eval_seed(cfg),
        best_model_save_path=None,  # SaveBestCallback writes it, with its statistics and score, atomically
        log_path=str(run_dir / "eval" / segment),
        eval_freq=max(cfg.eval_freq // n, 1),
        n_eval_episodes=cfg.n_eval_episodes,
        deterministic=True,
        verbose=0,
        callback_on_new_best=SaveBestCallback(run_dir / "best_model.zip"),
    )
    evaluation.best_mean_reward = _previous_best(run_dir)
    callbacks = [
        EpisodeInfoCallback(),
        RollingCheckpointCallback(max(cfg.checkpoint_freq // n, 1), str(run_dir / "checkpoints"), name_prefix="model"),
        evaluation,
    ]
    say_rounding(model, steps + (0 if reset else int(model.num_timesteps)))
    status, signum, reason = "completed", None, None
    with _Signals() as signals:
        try:
            model.learn(total_timesteps=steps, callback=callbacks, progress_bar=progress and not quiet, reset_num_timesteps=reset)
        except KeyboardInterrupt as exc:
            status, signum = "interrupted", getattr(exc, "signum", signal.SIGINT)
        except OSError as exc:
            if exc.errno not in _DISK_FULL:
                raise
            status, reason = "interrupted", _disk_full(run_dir, model, exc)
        signals.hold()
        try:
            if reason is None:  # the state at the stop (or the end: a longer --resume continues from it) as a checkpoint
                save_checkpoint(model, run_dir / "checkpoints")
            if status == "completed":
                save_model(model, run_dir / "final_model.zip")
            _write_status(run_dir, status, model, reason)
        except OSError as exc:
            if exc.errno not in _DISK_FULL:
                raise
            status, reason = "interrupted", reason or _disk_full(run_dir, model, exc)
            try:
                _write_status(run_dir, status, model, reason)
            except OSError:  # not even status.yaml fits: the old one (or none) stays, whole
                pass
    for env in (eval_env, model.get_env()):
        try:
            env.close()
        except (EOFError, BrokenPipeError, ConnectionResetError, OSError):  # workers gone after Ctrl-C; a full disk's monitor files
            pass
    return TrainResult(run_dir, status, int(model.num_timesteps), signum, reason)


_DISK_FULL = (errno.ENOSPC, errno.EDQUOT)


def _disk_full(run_dir: Path, model, exc: OSError) -> str:
    """What to tell the user when the disk holding a run filled up: what failed, what was kept."""
    kept = _checkpoints(run_dir)
    last = f"the last complete checkpoint, checkpoints/{kept[-1][1].name}, is kept" if kept else "no checkpoint had been written yet"
    return (
        f"the disk holding {run_dir} is full ({exc.strerror or exc} writing {exc.filename or 'a log file'}): training stopped at step "
        f"{int(model.num_timesteps)}; the partial file was removed and {last}. Free space, then continue with "
        f"`gaitgym train --resume {run_dir}`"
    )


def train(cfg: RunConfig, root: Path | str = "runs", quiet: bool = False, progress: bool = True) -> TrainResult:
    """Train ``cfg`` in a new run directory under ``root``."""
    algorithm_class(cfg.algo)
    # a bad device or hyperparameter fails here, before any folder is made
    probe = model_venv(cfg, make_venv(cfg, 1, cfg.seed), training=False)
    try:
        make_model(cfg, probe)
    finally:
        probe.close()
    run_dir = new_run_dir(Path(root), cfg.env_id, cfg.algo, cfg.seed)
    with RunLock(run_dir):
        cfg.save(run_dir / "config.yaml")
        atomic_write(run_dir / "versions.yaml", yaml.safe_dump(versions(), sort_keys=False).encode())
        return _start(cfg, run_dir, cfg.n_timesteps, quiet, progress, "from_0")


def _start(cfg: RunConfig, run_dir: Path, steps: int, quiet: bool, progress: bool, segment: str) -> TrainResult:
    """Train a fresh model of ``cfg`` for ``steps`` in ``run_dir`` (a new run, or one stopped
    before its first checkpoint), logging to ``segment``."""
    venv = model_venv(cfg, make_venv(cfg, cfg.n_envs, cfg.seed, run_dir / "monitor" / segment))
    try:
        model = make_model(cfg, venv, verbose=0 if quiet else 1)
    except ValueError:
        venv.close()
        raise
    return _learn(model, cfg, run_dir, steps, True, quiet, progress, segment)


_CHECKPOINT = re.compile(r"model_(\d+)_steps\.zip$")


def _checkpoints(run_dir: Path) -> list[tuple[int, Path]]:
    """A run's checkpoints ``model_<n>_steps.zip`` as (n, path), oldest first."""
    found = Path(run_dir, "checkpoints").glob("model_*_steps.zip")
    return sorted((int(m.group(1)), p) for p in found if (m := _CHECKPOINT.search(p.name)))


def usable_checkpoint(cfg: RunConfig, run_dir: Path, trust: bool = False) -> Path:
    """The newest checkpoint of a run that restores completely -- its zip whole, its ``data`` JSON
    and counters readable, its statistics (where the run normalizes) valid and of the env's
    observation shape, every weight and optimizer state there and of the model's shapes -- tried
    newest first on a model built from ``cfg``; each one skipped says why, and the one used is named
    where any was skipped.  A checkpoint that needs ``--trust`` is not skipped: it is refused."""
    from gaitgym.policies.sb3 import TrustRequired

    normalized = cfg.normalize is not None
    folder = Path(run_dir) / "checkpoints"
    found = _checkpoints(run_dir)
    if not found:
        raise FileNotFoundError(f"no checkpoint in {folder} (expected model_<n>_steps.zip)")
    reference, skipped = None, 0
    try:
        for _, path in reversed(found):
            problem = valid_checkpoint(path, normalized and not _legacy_statistics(path).is_file())
            if problem is None:
                try:
                    if reference is None:
                        probe = make_venv(cfg, 1, cfg.seed)
                        want = probe.observation_space.shape  # what the statistics normalize (below the frame stack)
                        reference = make_model(cfg, model_venv(cfg, probe, training=False), verbose=0)
                    if normalized:
                        shape = _statistics_of(path, trust).obs_mean.shape
                        if shape != want:
                            raise ValueError(f"its statistics are for observations of shape {shape}, the env gives {want}")
                    _restore(reference, path)
                except TrustRequired:
                    raise
                except (ValueError, KeyError, TypeError, RuntimeError, OSError, zipfile.BadZipFile) as exc:
                    problem = f"{type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else exc!r}"
            if problem is None:
                if skipped:
                    print(f"resuming from checkpoint {path.name}", file=sys.stderr)
                return path
            skipped += 1
            print(f"skipping checkpoint {path.name}: {problem}", file=sys.stderr)
    finally:
        if reference is not None:
            reference.get_env().close()
    raise FileNotFoundError(f"no usable checkpoint in {folder}: all {len(found)} are damaged")


def _restore(model, checkpoint: Path) -> None:
    """Weights, optimizer states and counters of ``checkpoint`` into a freshly built ``model``:
    tensors through ``torch.load(weights_only=True)``, counters from the zip's plain JSON."""
    from stable_baselines3.common.save_util import load_from_zip_file

    _, params, variables = load_from_zip_file(checkpoint, load_data=False, device=model.device)
    model.set_parameters(params, exact_match=True, device=model.device)
    for name, tensor in (variables or {}).items():
        target = model
        *parents, leaf = name.split(".")
        for part in parents:
            target = getattr(target, part)
        getattr(target, leaf).data.copy_(tensor.data)
    with zipfile.ZipFile(checkpoint) as z:
        data = json.loads(z.read("data"))
    for key in _COUNTERS:
        if isinstance(data.get(key), int):
            setattr(model, key, data[key])


def resume(
    run_dir: Path | str, quiet: bool = False, progress: bool = True, timesteps: int | None = None, trust: bool = False
) -> TrainResult:
    """Continue a run from its newest complete checkpoint up to ``timesteps`` (default: the config's).

    ``trust=True`` also accepts a run written by an older gaitgym (pickled statistics or replay
    buffer), whose files can only be loaded by unpickling them."""
    run_dir = Path(run_dir)
    if not (run_dir / "config.yaml").is_file():
        raise FileNotFoundError(f"{run_dir} is not a run directory (no config.yaml)")
    if timesteps is not None and (isinstance(timesteps, bool) or not isinstance(timesteps, int) or timesteps < 1):
        raise ValueError(f"timesteps must be a positive integer, got {timesteps!r}")
    with RunLock(run_dir):
        for leftover in remove_leftovers(run_dir):  # what a kill -9 mid-write left: never read, now gone
            print(f"removed {leftover.relative_to(run_dir)}, a partial write of an earlier process", file=sys.stderr)
        cfg = RunConfig.load(run_dir / "config.yaml")
        normalized = cfg.normalize is not None
        target = int(timesteps or cfg.n_timesteps)
        done = _completed_steps(run_dir)
        if done is not None and done >= target:
            print(f"{run_dir} already completed {done} steps (final_model.zip); nothing to train", file=sys.stderr)
            return TrainResult(run_dir, "completed", done)
        if not (run_dir / "final_model.zip").is_file() and not _checkpoints(run_dir):
            # stopped before its first checkpoint (a signal or kill -9 while it was being set up): start it again
            print(f"{run_dir} has no checkpoint yet (it was stopped before its first one): training it from step 0", file=sys.stderr)
            return _start(cfg, run_dir, target, quiet, progress, _segment(run_dir, 0))
        checkpoint = usable_checkpoint(cfg, run_dir, trust)
        steps = int(_CHECKPOINT.search(checkpoint.name).group(1))
        if steps >= target:
            raise ValueError(
                f"{run_dir} was stopped at {steps} steps ({checkpoint.name}), which already reach --timesteps {target}: "
                f"pass more than {steps} to continue it"
            )
        # a resumed run's seed differs, so its episodes are new samples rather than a replay
        segment = _segment(run_dir, steps)
        venv = make_venv(cfg, cfg.n_envs, cfg.seed + steps, run_dir / "monitor" / segment)
        venv = model_venv(cfg, venv, _statistics_of(checkpoint, trust) if normalized else None)
        model = make_model(cfg, venv, verbose=0 if quiet else 1)
        _restore(model, checkpoint)
        if getattr(model, "replay_buffer", None) is not None:
            _restore_buffer(model, run_dir / "checkpoints", trust)
        return _learn(model, cfg, run_dir, target - steps, False, quiet, progress, segment)


def _completed_steps(run_dir: Path) -> int | None:
    """The steps of a completed run (``status.yaml`` says completed and ``final_model.zip`` is there), else None."""
    try:
        status = yaml.safe_load((run_dir / "status.yaml").read_text())
    except (OSError, yaml.YAMLError, UnicodeDecodeError):
        return None
    if not isinstance(status, dict) or status.get("status") != "completed" or not (run_dir / "final_model.zip").is_file():
        return None
    steps = status.get("timesteps")
    return steps if isinstance(steps, int) and not isinstance(steps, bool) else None


def _legacy_statistics(checkpoint: Path) -> Path:
    return checkpoint.with_name(checkpoint.name.replace("model_", "model_vecnormalize_", 1)).with_suffix(".pkl")


def _statistics_of(checkpoint: Path, trust: bool):
    from gaitgym.policies.normalization import load_pickled_statistics, zip_statistics
    from gaitgym.policies.sb3 import TrustRequired

    stats = zip_statistics(checkpoint)
    if stats is not None:
        return stats
    legacy = _legacy_statistics(checkpoint)
    if not legacy.is_file():
        raise FileNotFoundError(f"checkpoint {checkpoint.name} carries no normalization statistics and has none beside it")
    if not trust:
        raise TrustRequired(f"the statistics of checkpoint {checkpoint.name} are a pickle ({legacy.name}, an older gaitgym's)")
    return load_pickled_statistics(legacy)


def _restore_buffer(model, folder: Path, trust: bool) -> None:
    from gaitgym.policies.sb3 import TrustRequired

    if (folder / "replay_buffer.npz").is_file():
        load_replay_buffer(model, folder / "replay_buffer.npz")
    elif (folder / "replay_buffer.pkl").is_file():
        if not trust:
            raise TrustRequired(f"the replay buffer {folder / 'replay_buffer.pkl'} is a pickle (an older gaitgym's)")
        model.load_replay_buffer(folder / "replay_buffer.pkl")
