"""One interface for everything that acts: classical controllers and learned policies.

``reset(seed=None)`` and ``predict(obs, state=None, episode_start=None, deterministic=True)
-> (action, state)`` -- Stable-Baselines3's signature -- so one evaluation loop scores both.
Controllers are built from an env's published description (config, analytic model, reference,
``observation_structure``, ``action_scale``), never from its ``MjData``: a classical controller
sees exactly the observation a learned policy sees.
"""

from __future__ import annotations

import numpy as np

__all__ = ["Controller", "ZeroPolicy"]


class Controller:
    """Base of classical controllers: named observation access, physical -> normalized actions.

    Subclasses implement :meth:`command` mapping named observations (arrays with a leading batch
    axis) to physical actuator commands; ``predict`` accepts one observation or a batch.
    """

    name = "controller"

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
