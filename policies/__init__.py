"""Policies: classical baselines per env and adapters for learned (SB3) models.

``make_policy(spec, env)`` resolves a baseline name, a run directory or a model ``.zip``.
"""

from __future__ import annotations

from pathlib import Path

from policies.ankle import ComputedTorque, IKPlayback, SlidingMode, TaskSpacePD
from policies.base import Controller, ZeroPolicy
from policies.biped import BalancePD
from policies.biped import IKPlayback as BipedIKPlayback
from policies.compass import HipSwingPolicy
from policies.prosthesis import IndependentPD, ServoPlayback
from policies.prosthesis import SlidingMode as RigSlidingMode

__all__ = ["BASELINES", "Controller", "ZeroPolicy", "baseline_names", "canonical_id", "make_policy", "pretrained_path"]

BASELINES = {
    "gaitgym/BionicAnkle-v0": {
        "zero": ZeroPolicy,
        "ik_playback": IKPlayback,
        "pd": TaskSpacePD,
        "smc": SlidingMode,
        "computed_torque": ComputedTorque,
    },
    "gaitgym/Biped-v0": {
        "ik_playback": BipedIKPlayback,
        "pd": BalancePD,
    },
    "gaitgym/CompassGait-v0": {
        "zero": ZeroPolicy,
        "hipswing": HipSwingPolicy,
    },
    "gaitgym/ProsthesisRig-v0": {
        "zero": ZeroPolicy,
        "ik_playback": ServoPlayback,
        "pd": IndependentPD,
        "smc": RigSlidingMode,
    },
}

PRETRAINED_DIR = Path(__file__).resolve().parent / "pretrained"


def canonical_id(env_id: str) -> str:
    """``envs:gaitgym/X-v0`` -> ``gaitgym/X-v0``."""
    return env_id.split(":", 1)[1] if ":" in env_id else env_id


def baseline_names(env_id: str) -> list[str]:
    return list(BASELINES.get(canonical_id(env_id), {}))


def pretrained_path(env_id: str) -> Path | None:
    """The shipped trained model of an env, if any (``policies/pretrained/<name>/model.zip``)."""
    path = PRETRAINED_DIR / canonical_id(env_id).split("/")[-1] / "model.zip"
    return path if path.is_file() else None


def make_policy(spec: str, env, env_id: str | None = None):
    """A policy for ``env`` from a baseline name, ``pretrained``, a run directory or a ``.zip``."""
    env_id = canonical_id(env_id or env.spec.id)
    baselines = BASELINES.get(env_id, {})
    if spec in baselines:
        return baselines[spec](env)
    from policies.sb3 import SB3Policy

    if spec == "pretrained":
        path = pretrained_path(env_id)
        if path is None:
            raise ValueError(f"no pretrained policy is shipped for {env_id}")
        return SB3Policy.load(path, name="pretrained")
    path = Path(spec)
    if path.is_dir():
        for candidate in ("best_model.zip", "final_model.zip", "model.zip"):
            if (path / candidate).is_file():
                return SB3Policy.load(path / candidate, name=path.name)
        raise FileNotFoundError(f"run directory {path} holds no best_model.zip, final_model.zip or model.zip")
    if path.suffix == ".zip":
        return SB3Policy.load(path)
    allowed = [*baselines, "pretrained", "<run dir>", "<model.zip>"]
    raise ValueError(f"unknown policy {spec!r} for {env_id}; allowed: {allowed}")
