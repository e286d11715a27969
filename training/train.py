"""Stable-Baselines3 training runs: one directory per run, resumable, interrupt-safe.

``runs/<EnvName>__<algo>__<seed>__<UTC time>/`` holds:

* ``config.yaml`` (resolved :class:`~gaitgym.training.run_config.RunConfig`), ``versions.yaml``
  (python, library versions, gaitgym's own commit: :mod:`gaitgym.training.provenance`), ``status.yaml`` (completed / interrupted, steps);
* ``logs/from_<step>/`` -- TensorBoard events and ``progress.csv`` (SB3 scalars plus the
  per-episode ``episode/reward/*`` terms and physical metrics), one folder per (re)start;
* ``monitor/from_<step>/`` -- SB3 Monitor CSVs; ``eval/from_<step>/evaluations.npz``;
* ``checkpoints/model_<n>_steps.zip`` + ``model_vecnormalize_<n>_steps.pkl``
  (+ a rolling ``replay_buffer.pkl`` for off-policy algorithms);
* ``best_model.zip`` + ``best_model_vecnormalize.pkl`` (EvalCallback), ``final_model.zip`` +
  ``final_model_vecnormalize.pkl``.

Ctrl-C saves a checkpoint and returns ``status="interrupted"``; :func:`resume` continues from the
latest checkpoint with the same config and normalization statistics.
"""

from __future__ import annotations

import re
import signal
import sys
import threading
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path

import yaml

from gaitgym.training.callbacks import EpisodeInfoCallback, RollingCheckpointCallback, SaveVecNormalizeCallback, save_checkpoint
from gaitgym.training.provenance import versions
from gaitgym.training.run_config import RunConfig

__all__ = ["TrainResult", "algorithm_class", "latest_checkpoint", "make_venv", "new_run_dir", "resume", "train", "versions"]


@dataclass(frozen=True)
class TrainResult:
    run_dir: Path
    status: str  # "completed" | "interrupted"
    timesteps: int


def algorithm_class(name: str):
    import stable_baselines3 as sb3

    if name == "tqc":
        try:
            from sb3_contrib import TQC
        except ImportError as exc:
            raise ValueError("TQC needs sb3-contrib: pip install sb3-contrib") from exc
        return TQC
    classes = {"ppo": sb3.PPO, "sac": sb3.SAC, "td3": sb3.TD3}
    if name not in classes:
        raise ValueError(f"unknown algorithm {name!r}; allowed: {[*classes, 'tqc']}")
    return classes[name]


def _policy_kwargs(kwargs: dict) -> dict:
    import torch.nn as nn

    out = dict(kwargs)
    if isinstance(out.get("activation_fn"), str):
        name = out["activation_fn"].lower()
        table = {"tanh": nn.Tanh, "relu": nn.ReLU, "elu": nn.ELU, "leaky_relu": nn.LeakyReLU}
        if name not in table:
            raise ValueError(f"unknown activation_fn {name!r}; allowed: {sorted(table)}")
        out["activation_fn"] = table[name]
    return out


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


def make_venv(cfg: RunConfig, n_envs: int, seed: int, monitor_dir: Path | None = None):
    """SB3 VecEnv of ``cfg.env_id``: ``dummy``, ``subproc`` or ``batch`` (``mujoco.batch`` physics).

    Subprocess workers get the ``gaitgym:`` form of the id so that they register it themselves.  An
    env without a batch-ready task (no ``task_class``) falls back to DummyVecEnv, saying so.
    """
    import gymnasium as gym
    from gymnasium.envs.registration import load_env_creator
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv, VecMonitor

    import gaitgym  # noqa: F401

    env_id = cfg.env_id if ":" in cfg.env_id else f"gaitgym:{cfg.env_id}"
    if cfg.vec_env == "batch":
        env_class = load_env_creator(gym.spec(env_id.split(":", 1)[1]).entry_point)
        if getattr(env_class, "task_class", None) is not None:
            from gaitgym.training.vec_env import BatchVecEnv

            venv = BatchVecEnv(env_class, n_envs, cfg.env_kwargs, seed=seed)
            if monitor_dir is not None:
                monitor_dir.mkdir(parents=True, exist_ok=True)
            return VecMonitor(venv, str(monitor_dir / "batch") if monitor_dir else None)
        print(f"{cfg.env_id} has no batch-ready task: using DummyVecEnv instead of --vec-env batch", file=sys.stderr)
    vec_cls = SubprocVecEnv if cfg.vec_env == "subproc" and n_envs > 1 else DummyVecEnv
    return make_vec_env(
        env_id,
        n_envs=n_envs,
        seed=seed,
        vec_env_cls=vec_cls,
        env_kwargs=cfg.env_kwargs,
        monitor_dir=str(monitor_dir) if monitor_dir else None,
    )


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


def _write_status(run_dir: Path, status: str, model, best: float) -> None:
    data = {"status": status, "timesteps": int(model.num_timesteps), "best_mean_reward": float(best)}
    (run_dir / "status.yaml").write_text(yaml.safe_dump(data))


def _previous_best(run_dir: Path) -> float:
    try:
        return float(yaml.safe_load((run_dir / "status.yaml").read_text())["best_mean_reward"])
    except (OSError, KeyError, TypeError, ValueError, yaml.YAMLError):
        return -float("inf")


def _eval_env(cfg: RunConfig):
    from stable_baselines3.common.vec_env import VecNormalize

    env = make_venv(cfg, 1, cfg.seed + 10_000)
    if cfg.normalize is not None:
        keep = {k: v for k, v in cfg.normalize.items() if k in ("norm_obs", "clip_obs", "epsilon")}
        env = VecNormalize(env, training=False, norm_reward=False, **keep)
    return env


def _learn(model, cfg: RunConfig, run_dir: Path, steps: int, reset: bool, quiet: bool, progress: bool) -> TrainResult:
    from stable_baselines3.common.callbacks import EvalCallback
    from stable_baselines3.common.logger import configure

    segment = f"from_{model.num_timesteps}"  # every (re)start writes its own logs: nothing is overwritten
    formats = ["csv", "tensorboard"] + ([] if quiet else ["stdout"])
    model.set_logger(configure(str(run_dir / "logs" / segment), formats))
    eval_env = _eval_env(cfg)
    n = cfg.n_envs
    evaluation = EvalCallback(
        eval_env,
        best_model_save_path=str(run_dir),
        log_path=str(run_dir / "eval" / segment),
        eval_freq=max(cfg.eval_freq // n, 1),
        n_eval_episodes=cfg.n_eval_episodes,
        deterministic=True,
        verbose=0,
        callback_on_new_best=SaveVecNormalizeCallback(run_dir / "best_model_vecnormalize.pkl"),
    )
    evaluation.best_mean_reward = _previous_best(run_dir)
    callbacks = [
        EpisodeInfoCallback(),
        RollingCheckpointCallback(max(cfg.checkpoint_freq // n, 1), str(run_dir / "checkpoints"), name_prefix="model"),
        evaluation,
    ]
    status = "completed"
    # SIGINT must interrupt with a checkpoint even where the launching shell ignored it (a
    # non-interactive shell's background jobs inherit SIGINT ignored, and Python then keeps it so)
    main_thread = threading.current_thread() is threading.main_thread()
    previous = signal.signal(signal.SIGINT, signal.default_int_handler) if main_thread else None
    try:
        model.learn(total_timesteps=steps, callback=callbacks, progress_bar=progress and not quiet, reset_num_timesteps=reset)
    except KeyboardInterrupt:
        status = "interrupted"
        save_checkpoint(model, run_dir / "checkpoints")
    finally:
        if main_thread:
            signal.signal(signal.SIGINT, previous)
    if status == "completed":
        model.save(run_dir / "final_model.zip")
        venv = model.get_vec_normalize_env()
        if venv is not None:
            venv.save(run_dir / "final_model_vecnormalize.pkl")
    _write_status(run_dir, status, model, evaluation.best_mean_reward)
    for env in (eval_env, model.get_env()):
        try:
            env.close()
        except (EOFError, BrokenPipeError, ConnectionResetError):  # workers already gone after Ctrl-C
            pass
    return TrainResult(run_dir, status, int(model.num_timesteps))


def train(cfg: RunConfig, root: Path | str = "runs", quiet: bool = False, progress: bool = True) -> TrainResult:
    """Train ``cfg`` in a new run directory under ``root``."""
    from stable_baselines3.common.vec_env import VecNormalize

    algo = algorithm_class(cfg.algo)
    run_dir = new_run_dir(Path(root), cfg.env_id, cfg.algo, cfg.seed)
    cfg.save(run_dir / "config.yaml")
    (run_dir / "versions.yaml").write_text(yaml.safe_dump(versions(), sort_keys=False))
    venv = make_venv(cfg, cfg.n_envs, cfg.seed, run_dir / "monitor" / "from_0")
    if cfg.normalize is not None:
        venv = VecNormalize(venv, **cfg.normalize)
    try:
        model = algo(
            cfg.policy,
            venv,
            seed=cfg.seed,
            device=cfg.device,
            verbose=0 if quiet else 1,
            policy_kwargs=_policy_kwargs(cfg.policy_kwargs),
            **_algo_kwargs(cfg.algo_kwargs, venv.action_space.shape[0]),
        )
    except TypeError as exc:
        venv.close()
        raise ValueError(f"bad hyperparameters for {cfg.algo}: {exc}") from None
    return _learn(model, cfg, run_dir, cfg.n_timesteps, True, quiet, progress)


_CHECKPOINT = re.compile(r"model_(\d+)_steps\.zip$")


def latest_checkpoint(run_dir: Path) -> tuple[Path, Path | None]:
    """(model zip, VecNormalize statistics or None) of the highest step count in a run."""
    folder = Path(run_dir) / "checkpoints"
    found = sorted((int(m.group(1)), p) for p in folder.glob("model_*_steps.zip") if (m := _CHECKPOINT.search(p.name)))
    if not found:
        raise FileNotFoundError(f"no checkpoint in {folder} (expected model_<n>_steps.zip)")
    steps, path = found[-1]
    stats = folder / f"model_vecnormalize_{steps}_steps.pkl"
    return path, stats if stats.is_file() else None


def resume(run_dir: Path | str, quiet: bool = False, progress: bool = True, timesteps: int | None = None) -> TrainResult:
    """Continue a run from its latest checkpoint up to ``timesteps`` (default: the config's)."""
    from stable_baselines3.common.vec_env import VecNormalize

    run_dir = Path(run_dir)
    if not (run_dir / "config.yaml").is_file():
        raise FileNotFoundError(f"{run_dir} is not a run directory (no config.yaml)")
    cfg = RunConfig.load(run_dir / "config.yaml")
    checkpoint, stats = latest_checkpoint(run_dir)
    steps = int(_CHECKPOINT.search(checkpoint.name).group(1))
    # a resumed run's seed differs, so its episodes are new samples rather than a replay
    venv = make_venv(cfg, cfg.n_envs, cfg.seed + steps, run_dir / "monitor" / f"from_{steps}")
    if cfg.normalize is not None:
        if stats is None:
            raise FileNotFoundError(f"checkpoint {checkpoint.name} has no VecNormalize statistics beside it")
        venv = VecNormalize.load(str(stats), venv)
        venv.training = True
    model = algorithm_class(cfg.algo).load(checkpoint, env=venv, device=cfg.device)
    buffer = run_dir / "checkpoints" / "replay_buffer.pkl"
    if getattr(model, "replay_buffer", None) is not None and buffer.is_file():
        model.load_replay_buffer(buffer)
    remaining = int(timesteps or cfg.n_timesteps) - int(model.num_timesteps)
    if remaining <= 0:
        venv.close()
        return TrainResult(run_dir, "completed", int(model.num_timesteps))
    return _learn(model, cfg, run_dir, remaining, False, quiet, progress)
