"""What every gaitgym env promises, MuJoCo-based or analytic (DESIGN.md, "Errors and bad input").

* ``check_action``: a normalized action of the right shape, finite, clipped to [-1, 1]; otherwise a
  ValueError naming the actuators and the allowed range;
* ``RewardComposer``: weights the task's unweighted terms, checks at construction that weights and
  terms match, and reports every weighted term as ``info["reward/<term>"]`` (their sum is the
  reward).
"""

from __future__ import annotations

import numpy as np

from gaitgym.envs.core.kernels import clip_finite, weigh_rows

__all__ = ["RewardComposer", "check_action", "check_reset"]


def check_action(action, shape: tuple[int, ...], names) -> np.ndarray:
    kind = action.dtype.kind if isinstance(action, np.ndarray) else np.asarray(action).dtype.kind
    if kind not in "fiu":  # booleans, strings, complex numbers (whose imaginary part a cast drops), objects
        raise ValueError(f"action must be an array of {shape[0]} real numbers, got {action!r}")
    a = np.array(action, dtype=float)  # a copy: clipped in place
    if a.shape != shape:
        raise ValueError(f"action must have shape {shape} ({', '.join(names)}, normalized to [-1, 1]), got shape {a.shape}")
    if not clip_finite(a):
        raise ValueError(f"action must be finite, got {np.asarray(action, dtype=float).tolist()} for {list(names)}")
    return a


def check_not_ended(ended: bool) -> None:
    """Gymnasium's contract: after ``terminated`` or ``truncated`` the episode is over and the next
    call is ``reset``; a step past the end (which simulated on from a finished episode) is refused."""
    if ended:
        from gymnasium.error import ResetNeeded

        raise ResetNeeded("the episode has ended (terminated or truncated): call reset() before stepping again")


def check_reset(seed, options) -> None:
    """A reset's ``seed`` is None or a non-negative integer (not ``True``, which Gymnasium would take
    as 1); gaitgym envs take no reset ``options`` (None or empty), so any given are refused rather
    than ignored."""
    if isinstance(seed, (bool, np.bool_)):
        raise ValueError(f"seed must be None or a non-negative integer, got {seed!r}")
    if options:
        raise ValueError(f"gaitgym envs take no reset options (episode settings are make() arguments), got {options!r}")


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
        """One env's (reward, ``{"reward/<term>": weighted}``, weighted terms)."""
        reward, weighted = self.weigh_batch(np.asarray(unweighted, dtype=float)[None])
        return float(reward[0]), dict(zip(self.keys, weighted[0].tolist())), weighted[0]

    def weigh_batch(self, terms: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(reward (N,), weighted terms (N, n_terms)) of a batch's ``(N, n_terms)`` terms: the same
        arithmetic as :meth:`weigh`, row by row (a compiled kernel: a NumPy reduction of a few
        numbers costs microseconds)."""
        weighted, reward = np.empty(terms.shape), np.empty(terms.shape[0])
        weigh_rows(self.weights, terms, weighted, reward)
        return reward, weighted

    def zeros(self) -> dict[str, float]:
        return {key: 0.0 for key in self.keys}
