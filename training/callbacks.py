"""SB3 callbacks: per-episode reward terms and physical metrics in TensorBoard, checkpoints that
keep VecNormalize statistics (and the replay buffer) with the model, and Optuna pruning."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback, CheckpointCallback, EvalCallback

__all__ = ["EpisodeInfoCallback", "RollingCheckpointCallback", "SaveVecNormalizeCallback", "TrialEvalCallback", "save_checkpoint"]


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
    """Model, VecNormalize statistics and (off-policy) replay buffer at the current step count."""
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{prefix}_{model.num_timesteps}_steps.zip"
    model.save(path)
    venv = model.get_vec_normalize_env()
    if venv is not None:
        venv.save(folder / f"{prefix}_vecnormalize_{model.num_timesteps}_steps.pkl")
    if getattr(model, "replay_buffer", None) is not None:
        model.save_replay_buffer(folder / "replay_buffer.pkl")  # one rolling copy (it can be large)
    return path


class RollingCheckpointCallback(CheckpointCallback):
    """Periodic checkpoints via :func:`save_checkpoint`."""

    def _on_step(self) -> bool:
        if self.n_calls % self.save_freq == 0:
            save_checkpoint(self.model, Path(self.save_path), self.name_prefix)
        return True


class SaveVecNormalizeCallback(BaseCallback):
    """On a new best evaluation, save the statistics that go with ``best_model.zip``."""

    def __init__(self, path: Path):
        super().__init__()
        self.path = Path(path)

    def _on_step(self) -> bool:
        venv = self.model.get_vec_normalize_env()
        if venv is not None:
            venv.save(self.path)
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
