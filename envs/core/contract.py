"""What every gaitgym env promises, MuJoCo-based or analytic (DESIGN.md, "Errors and bad input").

* ``check_action``: a normalized action of the right shape, finite, clipped to [-1, 1]; otherwise a
  ValueError naming the actuators and the allowed range;
* ``RewardComposer``: weights the task's unweighted terms, checks at construction that weights and
  terms match, and reports every weighted term as ``info["reward/<term>"]`` (their sum is the
  reward).
"""

from __future__ import annotations

import numpy as np

from gaitgym.envs.core.kernels import clip_finite

__all__ = ["RewardComposer", "check_action"]


def check_action(action, shape: tuple[int, ...], names) -> np.ndarray:
    try:
        a = np.array(action, dtype=float)  # a copy: clipped in place
    except (TypeError, ValueError):
        raise ValueError(f"action must be an array of {shape[0]} numbers, got {action!r}") from None
    if a.shape != shape:
        raise ValueError(f"action must have shape {shape} ({', '.join(names)}, normalized to [-1, 1]), got shape {a.shape}")
    if not clip_finite(a):
        raise ValueError(f"action must be finite, got {np.asarray(action, dtype=float).tolist()} for {list(names)}")
    return a


class RewardComposer:
    """Weights for ``terms`` from a RewardWeights config; ``weigh(terms) -> (reward, info)``."""

    def __init__(self, weights_config, terms: tuple[str, ...], owner: str):
        weights = weights_config.as_dict()
        if set(weights) != set(terms):
            raise ValueError(f"{type(weights_config).__name__} has weights {sorted(weights)} but {owner} computes terms {sorted(terms)}")
        self.terms = tuple(terms)
        self.weights = np.array([weights[k] for k in terms])
        self.keys = tuple(f"reward/{k}" for k in terms)

    def weigh(self, unweighted) -> tuple[float, dict[str, float], np.ndarray]:
        weighted = self.weights * np.asarray(unweighted, dtype=float)
        return float(np.add.reduce(weighted)), dict(zip(self.keys, weighted.tolist())), weighted  # (add.reduce: sum's arithmetic)

    def zeros(self) -> dict[str, float]:
        return {key: 0.0 for key in self.keys}
