"""One interface for everything that acts: classical controllers and learned policies.

``reset(seed=None)`` and ``predict(obs, state=None, episode_start=None, deterministic=True)
-> (action, state)`` -- Stable-Baselines3's signature -- so one evaluation loop scores both.
Controllers are built from an env's published description (config, analytic model, reference,
``observation_structure``, ``action_scale``), never from its ``MjData``: a classical controller
sees exactly the observation a learned policy sees.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

__all__ = ["Controller", "Tunable", "ZeroPolicy", "constructor_kwargs"]


@dataclass(frozen=True)
class Tunable:
    """A baseline parameter's search range for ``gaitgym tune`` (``log``: sampled on a log scale)."""

    low: float
    high: float
    log: bool = False

    def __post_init__(self):
        if not (self.low < self.high) or (self.log and self.low <= 0):
            raise ValueError(f"a tunable range needs low < high (and low > 0 on a log scale), got {self}")


def constructor_kwargs(params: dict) -> dict:
    """Tuned values as constructor arguments: ``name.0``, ``name.1`` ... (one per axis) become the
    tuple ``name``; plain names stay as they are."""
    out, axes = {}, {}
    for key, value in params.items():
        name, dot, index = key.partition(".")
        if dot:
            axes.setdefault(name, {})[int(index)] = float(value)
        else:
            out[key] = value
    for name, values in axes.items():
        if sorted(values) != list(range(len(values))):
            raise ValueError(f"tuned values {sorted(f'{name}.{i}' for i in values)} must number the axes 0, 1, ... without a gap")
        out[name] = tuple(values[i] for i in range(len(values)))
    return out


class Controller:
    """Base of classical controllers: named observation access, physical -> normalized actions.

    Subclasses implement :meth:`command` mapping named observations (arrays with a leading batch
    axis) to physical actuator commands; ``predict`` accepts one observation or a batch.
    """

    name = "controller"
    # what ``gaitgym tune`` may search: constructor arguments (``name.i``: axis i of a per-axis one)
    tunable: ClassVar[dict[str, Tunable]] = {}

    def __init__(self, env):
        env = env.unwrapped
        self.observation_structure = dict(env.observation_structure)
        self.action_scale = env.action_scale

    def reset(self, seed: int | None = None) -> None:
        """Clear internal state (stateless by default)."""

    def observe(self, obs: np.ndarray) -> dict[str, np.ndarray]:
        return {name: obs[..., s] for name, s in self.observation_structure.items()}

    def command(self, o: dict[str, np.ndarray]) -> np.ndarray:
        raise NotImplementedError

    def predict(self, obs, state=None, episode_start=None, deterministic: bool = True):
        obs = np.asarray(obs, dtype=float)
        single = obs.ndim == 1
        batch = obs[None] if single else obs
        action = self.action_scale.to_normalized(self.command(self.observe(batch))).astype(np.float32)
        return (action[0] if single else action), state


class ZeroPolicy(Controller):
    """Zero physical command (passive mechanism): the do-nothing reference point."""

    name = "zero"

    def command(self, o):
        n = next(iter(o.values())).shape[0]
        return np.broadcast_to(self.action_scale.centre * 0.0, (n, len(self.action_scale.names))).copy()
