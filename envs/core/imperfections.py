"""Sensing and actuation imperfections shared by every env (fields of :class:`GaitConfig`).

* ``observation_noise`` -- zero-mean Gaussian noise of the given std (in the group's units) added
  to the named observation groups at every step, drawn from the env's seeded generator;
* ``sensor_bias`` -- a constant offset per observation group (per episode when randomized);
* ``action_latency`` -- the actuators receive the action of ``action_latency`` control periods
  ago (zeros at the start of an episode);
* ``actuator_strength`` -- the controlled actuators' gain, bias and force limit scaled (a motor's
  torque, a servo's stiffness and damping): applied to the model by the env.

The policy -- learned or classical -- sees the imperfect observation; rewards and metrics are
computed from the true state.  With the defaults (no noise, no bias, no latency, strength 1)
nothing is drawn and nothing changes.
"""

from __future__ import annotations

import numpy as np

from gaitgym.envs.core.config import group_values
from gaitgym.envs.core.layout import Layout

__all__ = ["ActionDelay", "Sensing"]


class Sensing:
    """Noise and bias vectors of a config over an observation layout."""

    def __init__(self, config, layout: Layout):
        slices = layout.slices
        self.noise, self.bias = np.zeros(layout.size), np.zeros(layout.size)
        for field, target in (("observation_noise", self.noise), ("sensor_bias", self.bias)):
            for group, value in group_values(getattr(config, field)).items():
                if group not in slices:
                    raise ValueError(f"{type(config).__name__}.{field}: no observation group {group!r}; groups: {list(slices)}")
                target[slices[group]] = value
        for name, _, _ in config.randomize:  # a drawn group must exist too: refused at construction, not at the first reset
            field, _, group = name.partition(".")
            if field in ("observation_noise", "sensor_bias") and group not in slices:
                raise ValueError(f"{type(config).__name__}.randomize: {name!r} names no observation group; groups: {list(slices)}")
        self.noisy, self.biased = bool(self.noise.any()), bool(self.bias.any())

    def observe(self, obs: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        """What the policy sees of the true observation ``obs`` (one env)."""
        if self.biased:
            obs = obs + self.bias
        if self.noisy:
            obs = obs + self.noise * rng.standard_normal(obs.shape[-1])
        return obs


class ActionDelay:
    """A queue of ``latency`` actions: ``push(a)`` returns the action of ``latency`` steps ago.

    ``buffer`` has a leading batch shape (``()`` for one env, ``(N,)`` for a batch)."""

    def __init__(self, latency: int, nu: int, batch: tuple[int, ...] = ()):
        self.latency = int(latency)
        self.buffer = np.zeros(batch + (self.latency, nu))

    def reset(self, ids=None) -> None:
        if ids is None:
            self.buffer[...] = 0.0
        else:
            self.buffer[ids] = 0.0

    def push(self, action: np.ndarray) -> np.ndarray:
        if self.latency == 0:
            return action
        out = self.buffer[..., 0, :].copy()
        self.buffer[..., :-1, :] = self.buffer[..., 1:, :]
        self.buffer[..., -1, :] = action
        return out
