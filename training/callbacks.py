"""SB3 callbacks: per-episode reward terms and physical metrics in TensorBoard, checkpoints and
best models that carry their normalization statistics (atomic writes, no pickles; the replay
buffer as arrays), and Optuna pruning."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback, CheckpointCallback, EvalCallback

from gaitgym.training.storage import save_model, save_replay_buffer

__all__ = [
    "EpisodeInfoCallback",
    "MetricEvalCallback",
    "RollingCheckpointCallback",
    "SaveBestCallback",
    "TrialEvalCallback",
    "save_checkpoint",
]


class _Episodes:
    """Per-env buffers of the ``info`` values an env's reward terms and episode metrics read."""

    def __init__(self, metrics, num_envs: int):
        self.metrics = metrics
        self.keys = sorted({k for m in metrics for k in m.inputs})
        self.buffers = [dict() for _ in range(num_envs)]

    def add(self, i: int, info: dict, done: bool) -> dict[str, float] | None:
        """Adds one step of env ``i``; at the episode's end returns its reward-term sums and metrics."""
        buf = self.buffers[i]
        for k, v in info.items():
            if k.startswith("reward/") or k in self.keys:
                buf.setdefault(k, []).append(float(v))
        if not done:
            return None
        out = {k: float(np.sum(v)) for k, v in buf.items() if k.startswith("reward/")}
        for m in self.metrics:
            if all(k in buf for k in m.inputs):
                out[f"{m.name}_{m.unit.replace(' ', '')}"] = m(buf if callable(m.reduce) else buf[m.key])
        out["sim_unstable"] = float(info.get("sim_unstable", False))
        self.buffers[i] = {}
        return out


class EpisodeInfoCallback(BaseCallback):
    """Logs, per finished episode, the sum of every ``info["reward/*"]`` term and the env's
    ``episode_metrics`` (e.g. tracking RMSE, peak effort) as ``episode/<name>`` means."""

    def _on_training_start(self) -> None:
        env = self.training_env
        self.episodes = _Episodes(env.get_attr("episode_metrics", [0])[0], env.num_envs)

    def _on_step(self) -> bool:
        for i, (info, done) in enumerate(zip(self.locals["infos"], self.locals["dones"])):
            for k, v in (self.episodes.add(i, info, done) or {}).items():
                self.logger.record_mean(f"episode/{k}", v)
        return True


class MetricEvalCallback(EvalCallback):
    """EvalCallback that evaluates on the same episodes every time and also logs their metrics as
    ``eval/<name>`` (the deterministic policy's primary metric during training).

    The eval env is reseeded with ``eval_seed`` before each evaluation: with randomized episodes
    (``randomize``) or start noise, successive evaluations would otherwise score different draws,
    and the best model would be the luckiest draw rather than the best policy."""

    def __init__(self, eval_env, eval_seed: int | None = None, **kwargs):
        super().__init__(eval_env, **kwargs)
        self.eval_seed = eval_seed

    def _on_step(self) -> bool:
        if self.eval_seed is not None and self.eval_freq > 0 and self.n_calls % self.eval_freq == 0:
            self.eval_env.seed(self.eval_seed)
        return super()._on_step()

    def _init_callback(self) -> None:
        super()._init_callback()
        self.episodes = _Episodes(self.eval_env.get_attr("episode_metrics", [0])[0], self.eval_env.num_envs)

    def _log_success_callback(self, locals_, globals_) -> None:
        super()._log_success_callback(locals_, globals_)
        for k, v in (self.episodes.add(locals_["i"], locals_["info"], locals_["done"]) or {}).items():
            if not k.startswith("reward/"):
                self.logger.record_mean(f"eval/{k}", v)


def save_checkpoint(model, folder: Path, prefix: str = "model") -> Path:
    """``<prefix>_<n>_steps.zip`` (model + normalization statistics, one atomic file) and, for
    off-policy algorithms, one rolling ``replay_buffer.npz``; the buffer is written first, so
    the newest complete checkpoint never predates it by more than one period."""
    folder.mkdir(parents=True, exist_ok=True)
    if getattr(model, "replay_buffer", None) is not None:
        save_replay_buffer(model, folder / "replay_buffer.npz")
    return save_model(model, folder / f"{prefix}_{model.num_timesteps}_steps.zip")


class RollingCheckpointCallback(CheckpointCallback):
    """Periodic checkpoints via :func:`save_checkpoint`."""

    def _on_step(self) -> bool:
        if self.n_calls % self.save_freq == 0:
            save_checkpoint(self.model, Path(self.save_path), self.name_prefix)
        return True


class SaveBestCallback(BaseCallback):
    """EvalCallback's ``callback_on_new_best``: ``best_model.zip`` with its statistics and the
    score it was saved for, in one atomic write (a ``--resume`` reads the score back from it)."""

    def __init__(self, path: Path):
        super().__init__()
        self.path = Path(path)

    def _on_step(self) -> bool:
        score = float(self.parent.best_mean_reward)
        save_model(self.model, self.path, {"mean_reward": score, "n_eval_episodes": int(self.parent.n_eval_episodes)})
        return True


class TrialEvalCallback(EvalCallback):
    """EvalCallback that reports each evaluation to an Optuna trial and prunes bad trials."""

    def __init__(self, eval_env, trial, **kwargs):
        super().__init__(eval_env, **kwargs)
        self.trial = trial
        self.evaluations_done = 0
        self.pruned = False

    def _on_step(self) -> bool:
        if self.eval_freq > 0 and self.n_calls % self.eval_freq == 0:
            super()._on_step()
            self.evaluations_done += 1
            self.trial.report(self.last_mean_reward, self.evaluations_done)
            if self.trial.should_prune():
                self.pruned = True
                return False
        return True
