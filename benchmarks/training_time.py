"""Where a shipped recipe's training time goes: simulation, policy inference and gradient updates.

For each shipped card: its recipe (the card's own hyperparameters, the env its runs trained in,
the residual base and vector env included) trains ``--rollouts`` PPO rollouts with one torch
thread, and every second is put in one place: stepping the vector env (the physics, the env layer
and a residual base), the rest of the rollout (policy forward passes, the buffer), and the
gradient updates between rollouts; one evaluation (the recipe's ``n_eval_episodes``, as the
training callback runs it) is timed too.  The recipe's whole run is extrapolated from them (its
steps, its evaluation count) and set against the goal of 15 minutes on this machine.

    python benchmarks/training_time.py [--env ID ...] [--rollouts N]
"""

from __future__ import annotations

import argparse
import time

import yaml
from report import Report  # benchmarks/report.py (run as a script from the checkout)
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.vec_env import VecEnvWrapper

from gaitgym.envs import ALL_ENV_IDS
from gaitgym.policies import PRETRAINED_DIR
from gaitgym.training.run_config import RunConfig

GOAL_S = 15 * 60


class StepTimer(VecEnvWrapper):
    """Seconds spent in the wrapped vector env's ``step``."""

    def __init__(self, venv):
        super().__init__(venv)
        self.seconds = 0.0

    def reset(self):
        return self.venv.reset()

    def step_async(self, actions):
        self._start = time.perf_counter()
        self.venv.step_async(actions)

    def step_wait(self):
        out = self.venv.step_wait()
        self.seconds += time.perf_counter() - self._start
        return out


class PhaseTimer(BaseCallback):
    """Seconds inside rollouts (collection) and between them (updates)."""

    def __init__(self):
        super().__init__()
        self.rollout = self.updates = 0.0
        self._mark = None

    def _on_rollout_start(self):
        now = time.perf_counter()
        if self._mark is not None:
            self.updates += now - self._mark
        self._mark = now

    def _on_rollout_end(self):
        now = time.perf_counter()
        self.rollout += now - self._mark
        self._mark = now

    def _on_training_end(self):
        self.updates += time.perf_counter() - self._mark

    def _on_step(self):
        return True


def measure(env_id: str, rollouts: int) -> dict:
    import torch
    from stable_baselines3.common.evaluation import evaluate_policy

    from gaitgym.training.train import _eval_env, make_model, make_venv, model_venv

    torch.set_num_threads(1)
    card = yaml.safe_load((PRETRAINED_DIR / env_id.split("/")[-1] / "card.yaml").read_text())
    cfg = RunConfig(**card["hyperparameters"])
    timer = StepTimer(make_venv(cfg, cfg.n_envs, cfg.seed))
    model = make_model(cfg, model_venv(cfg, timer))
    chunk = model.n_steps * cfg.n_envs
    phases = PhaseTimer()
    model.learn(rollouts * chunk, callback=phases)
    start = time.perf_counter()
    evaluate_policy(model, _eval_env(cfg), n_eval_episodes=cfg.n_eval_episodes, deterministic=True)
    evaluation = time.perf_counter() - start
    steps = rollouts * chunk
    per_step = {"env": timer.seconds / steps, "inference": (phases.rollout - timer.seconds) / steps, "updates": phases.updates / steps}
    evaluations = cfg.n_timesteps // cfg.eval_freq
    total = {k: v * cfg.n_timesteps for k, v in per_step.items()} | {"evaluation": evaluation * evaluations}
    return {"cfg": cfg, "total": total, "evaluations": evaluations}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    shipped = [i for i in ALL_ENV_IDS if (PRETRAINED_DIR / i.split("/")[-1] / "card.yaml").is_file()]
    parser.add_argument("--env", nargs="+", default=shipped)
    parser.add_argument("--rollouts", type=int, default=3)
    args = parser.parse_args()
    report = Report("training_time")
    report.line(f"Each card's recipe, {args.rollouts} PPO rollouts timed with one torch thread, extrapolated to its steps "
                f"(minutes of one run alone on one core; goal {GOAL_S // 60} min):")  # fmt: skip
    report.line()
    report.line("| env | steps, envs, vec env | env steps (physics, env layer, base) | policy inference + buffer | gradient updates "
                "| evaluations | total | where the time goes |")  # fmt: skip
    report.line("|---|---|---|---|---|---|---|---|")
    for env_id in args.env:
        m = measure(env_id, args.rollouts)
        t, cfg = m["total"], m["cfg"]
        whole = sum(t.values())
        top = max(t, key=t.get)
        recipe = f"{cfg.n_timesteps / 1e3:.0f} k, {cfg.n_envs}, {cfg.vec_env}"
        report.line(f"| {env_id} | {recipe} | {t['env'] / 60:.1f} | {t['inference'] / 60:.1f} | {t['updates'] / 60:.1f} "
                    f"| {t['evaluation'] / 60:.1f} ({m['evaluations']}) | {whole / 60:.1f} "
                    f"| {top} {t[top] / whole:.0%}{'' if whole <= GOAL_S else ', over the goal'} |")  # fmt: skip
    report.save()


if __name__ == "__main__":
    main()
