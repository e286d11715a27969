"""Hyperparameter sweeps with Optuna: TPE sampling, median pruning on the EvalCallback metric.

The study lives in an Optuna storage: by default an embedded SQLite file
``runs/sweeps/optuna.db``; with ``--storage postgresql://user:password@host/db`` every machine
that runs ``gaitgym sweep`` with the same ``--study-name`` joins the same study (Optuna hands out
trials through the database; there is no scheduler of ours).  Each trial trains in its own run
directory ``runs/sweeps/<study>/trial_<n>/`` with the sampled values on top of the env's entry in
``<algo>.yml``; search spaces are in ``training/hyperparams/sweep.yml``.
"""

from __future__ import annotations

from pathlib import Path

import yaml

from gaitgym.training.run_config import HYPERPARAMS_DIR, RunConfig, resolve

__all__ = ["sample", "sweep"]


def _optuna():
    try:
        import optuna
    except ImportError as exc:
        raise ValueError("gaitgym sweep needs Optuna: pip install 'gaitgym[sweep]'") from exc
    return optuna


def load_space(algo: str, path: Path | None = None) -> tuple[dict, dict]:
    table = yaml.safe_load((Path(path) if path else HYPERPARAMS_DIR / "sweep.yml").read_text())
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
        from stable_baselines3.common.vec_env import VecNormalize

        from gaitgym.training.callbacks import EpisodeInfoCallback, TrialEvalCallback
        from gaitgym.training.train import _algo_kwargs, _eval_env, _policy_kwargs, algorithm_class, make_venv

        cfg: RunConfig = cfg_for(trial)
        run_dir = root / f"trial_{trial.number}"
        run_dir.mkdir(parents=True, exist_ok=True)
        cfg.save(run_dir / "config.yaml")
        venv = make_venv(cfg, cfg.n_envs, cfg.seed, run_dir / "monitor")
        if cfg.normalize is not None:
            venv = VecNormalize(venv, **cfg.normalize)
        model = algorithm_class(cfg.algo)(
            cfg.policy,
            venv,
            seed=cfg.seed,
            device=cfg.device,
            verbose=0,
            tensorboard_log=str(run_dir / "logs"),
            policy_kwargs=_policy_kwargs(cfg.policy_kwargs),
            **_algo_kwargs(cfg.algo_kwargs, venv.action_space.shape[0]),
        )
        evaluation = TrialEvalCallback(
            _eval_env(cfg),
            trial,
            eval_freq=max(cfg.eval_freq // cfg.n_envs, 1),
            n_eval_episodes=cfg.n_eval_episodes,
            deterministic=True,
            best_model_save_path=str(run_dir),
        )
        try:
            model.learn(cfg.n_timesteps, callback=[EpisodeInfoCallback(), evaluation])
        finally:
            venv.close()
        if evaluation.pruned:
            raise optuna.TrialPruned()
        return evaluation.best_mean_reward

    return objective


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
    **settings,
):
    """Run ``n_trials`` trials of a (possibly shared) study; returns the Optuna study."""
    optuna = _optuna()
    space, net_arch = load_space(algo, space)
    study_name = study_name or f"{env_id.split('/')[-1]}__{algo}"
    folder = Path(root) / "sweeps"
    folder.mkdir(parents=True, exist_ok=True)
    storage = storage or f"sqlite:///{(folder / 'optuna.db').resolve()}"
    study = optuna.create_study(
        study_name=study_name,
        storage=storage,
        load_if_exists=True,
        direction="maximize",
        sampler=optuna.samplers.TPESampler(seed=seed),
        pruner=optuna.pruners.MedianPruner(n_startup_trials=2, n_warmup_steps=1),
    )

    def cfg_for(trial):
        return resolve(env_id, algo, seed=seed, timesteps=timesteps, overrides=sample(trial, space, net_arch), **settings)

    study.optimize(_objective(cfg_for, folder / study_name), n_trials=n_trials, gc_after_trial=True, show_progress_bar=progress)
    completed = [t for t in study.trials if t.state == optuna.trial.TrialState.COMPLETE]
    if completed:
        best = {"value": study.best_value, "params": study.best_params, "trial": study.best_trial.number}
        (folder / study_name / "best.yaml").write_text(yaml.safe_dump(best, sort_keys=False))
    return study
