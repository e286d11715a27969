"""SB3 callbacks: per-episode reward terms and physical metrics in TensorBoard, checkpoints and
best models that carry their normalization statistics (atomic writes, no pickles; the replay
buffer as arrays), and Optuna pruning."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback, CheckpointCallback, EvalCallback

from gaitgym.training.storage import save_model, save_replay_buffer

__all__ = ["EpisodeInfoCallback", "RollingCheckpointCallback", "SaveBestCallback", "TrialEvalCallback", "save_checkpoint"]


class EpisodeInfoCallback(BaseCallback):
    """Logs, per finished episode, the sum of every ``info["reward/*"]`` term and the env's
    ``episode_metrics`` (e.g. tracking RMSE, peak effort) as ``episode/<name>`` means."""

    def _on_training_start(self) -> None:
        env = self.training_env
        self.metrics = env.get_attr("episode_metrics", [0])[0]
        self.keys = sorted({k for m in self.metrics for k in m.inputs})
        self.buffers = [dict() for _ in range(env.num_envs)]

    def _on_step(self) -> bool:
        for i, (info, done) in enumerate(zip(self.locals["infos"], self.locals["dones"])):
            buf = self.buffers[i]
            for k, v in info.items():
                if k.startswith("reward/") or k in self.keys:
                    buf.setdefault(k, []).append(float(v))
            if done:
                for k, values in buf.items():
                    if k.startswith("reward/"):
                        self.logger.record_mean(f"episode/{k}", float(np.sum(values)))
                for m in self.metrics:
                    if all(k in buf for k in m.inputs):
                        self.logger.record_mean(f"episode/{m.name}_{m.unit.replace(' ', '')}", m(buf if callable(m.reduce) else buf[m.key]))
                self.logger.record_mean("episode/sim_unstable", float(info.get("sim_unstable", False)))
                self.buffers[i] = {}
        return True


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
