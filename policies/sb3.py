"""Stable-Baselines3 models behind the policy interface, with frozen VecNormalize statistics."""

from __future__ import annotations

import json
import pickle
import zipfile
from pathlib import Path

import numpy as np

__all__ = ["ALGORITHMS", "SB3Policy", "algorithm_of", "run_config", "trained_env_kwargs"]


def _algorithms():
    import stable_baselines3 as sb3

    algos = {"ppo": sb3.PPO, "sac": sb3.SAC, "td3": sb3.TD3, "a2c": sb3.A2C, "ddpg": sb3.DDPG}
    try:
        import sb3_contrib

        algos["tqc"] = sb3_contrib.TQC
    except ImportError:
        pass
    return algos


ALGORITHMS = ("ppo", "sac", "td3", "tqc", "a2c", "ddpg")


_SIGNATURES = (  # parameters stored in the zip's "data" that only one algorithm has
    ("tqc", "top_quantiles_to_drop_per_net"),
    ("td3", "policy_delay"),
    ("sac", "target_entropy"),
    ("ppo", "clip_range"),
    ("a2c", "normalize_advantage"),
)


def run_config(path: Path) -> dict:
    """The training configuration saved with a model ``.zip``: the run's ``config.yaml`` (beside
    the model or one folder up, for checkpoints) or a shipped model's ``card.yaml``; ``{}`` if none."""
    import yaml

    path = Path(path)
    for folder in (path.parent, path.parent.parent):
        if (folder / "config.yaml").is_file():
            return yaml.safe_load((folder / "config.yaml").read_text()) or {}
    card = path.parent / "card.yaml"
    if card.is_file():
        return (yaml.safe_load(card.read_text()) or {}).get("hyperparameters") or {}
    return {}


def trained_env_kwargs(path: Path) -> dict:
    """The env arguments a saved model was trained with (from :func:`run_config`)."""
    return dict(run_config(path).get("env_kwargs") or {})


def algorithm_of(path: Path) -> str:
    """The algorithm that saved an SB3 ``.zip``: from its run configuration or its stored parameters."""
    path = Path(path)
    algo = run_config(path).get("algo")
    if algo in ALGORITHMS:
        return algo
    try:
        with zipfile.ZipFile(path) as z:
            data = json.loads(z.read("data"))
    except (OSError, KeyError, zipfile.BadZipFile, json.JSONDecodeError) as exc:
        raise ValueError(f"{path} is not a Stable-Baselines3 model zip: {exc}") from None
    for name, key in _SIGNATURES:
        if key in data:
            return name
    raise ValueError(f"cannot tell which algorithm saved {path}; known: {list(ALGORITHMS)}")


def _statistics_for(path: Path) -> Path | None:
    """VecNormalize statistics saved with a model: ``<stem>_vecnormalize.pkl``, the checkpoint
    naming ``model_vecnormalize_<n>_steps.pkl``, or ``vecnormalize.pkl`` in the same folder."""
    candidates = [
        path.with_name(f"{path.stem}_vecnormalize.pkl"),
        path.with_name(path.name.replace("model_", "model_vecnormalize_", 1)).with_suffix(".pkl"),
        path.with_name("vecnormalize.pkl"),
    ]
    return next((c for c in candidates if c.is_file()), None)


class SB3Policy:
    """An SB3 model; observations are normalized with saved VecNormalize statistics (not updated)."""

    def __init__(self, model, normalizer=None, name: str = "sb3"):
        self.model = model
        self.normalizer = normalizer
        self.name = name

    @classmethod
    def load(cls, path, name: str | None = None, device: str = "cpu") -> SB3Policy:
        """Load ``model.zip``; ``vecnormalize.pkl`` beside it (if present) supplies the statistics."""
        path = Path(path)
        if not path.is_file():
            raise FileNotFoundError(f"no model file {path}")
        algo = algorithm_of(path)
        model = _algorithms()[algo].load(path, device=device)
        normalizer = None
        stats = _statistics_for(path)
        if stats is not None:
            with stats.open("rb") as f:
                normalizer = pickle.load(f)
            normalizer.training = False
        return cls(model, normalizer, name or path.parent.name)

    def reset(self, seed: int | None = None) -> None:
        pass

    def predict(self, obs, state=None, episode_start=None, deterministic: bool = True):
        obs = np.asarray(obs, dtype=np.float32)
        if self.normalizer is not None and self.normalizer.norm_obs:
            obs = self.normalizer.normalize_obs(obs).astype(np.float32)
        return self.model.predict(obs, state=state, episode_start=episode_start, deterministic=deterministic)
