"""Scoring many episodes in one batch: the batched vector env steps them in C, the policy acts on them all at once.

:func:`run_batch` plays one policy's episodes for a list of seeds on
:class:`~gaitgym.envs.core.batch.BatchedSimulation` -- one simulation per seed, seeded as the single
env seeds its first reset (later episodes of a seed continue its generator, as
:func:`gaitgym.training.evaluate.run_episode` does) -- and reduces each episode to the env's
published ``episode_metrics`` exactly as the single-env loop does.  Every policy acts on a batch of
observations (the controllers and SB3's policies take a leading batch axis; a learned policy's
memory -- frames, past action, recurrent state -- is per row), so a step of N episodes costs one
policy call and one batched physics step.

The batch reproduces single envs within ``tests/agreement.py``'s tolerance (NumPy and torch on
(N, k) and on (k,) arrays may differ in the last bit): an episode that ends (a fall) is simply no
longer read while the others go on; every row of a round starts together, so a policy's memory,
reset once per round, is each row's own from its first step.  CompassGait-v0 has no batched form
and is scored by the single-env loop (:func:`has_batch`).
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np

__all__ = ["BATCH_SIZE", "has_batch", "run_batch"]

BATCH_SIZE = 64  # simulations per batch: beyond this a step's cost grows linearly, memory with it


def has_batch(env_id: str) -> bool:
    """Whether the env id has a batched form (a ``vector_entry_point`` of gaitgym's)."""
    from gaitgym.policies import canonical_id

    spec = gym.spec(canonical_id(env_id))
    return isinstance(spec.vector_entry_point, str) and spec.vector_entry_point.startswith("gaitgym.")


def run_batch(env_id: str, settings: dict, policy, seeds, episodes: int = 1, record: bool = False):
    """``[(seed, episode, metrics)]`` of ``policy`` in the env made with ``settings``, every seed
    one simulation of a batch, and (``record``) the trace of the first seed's first episode."""
    from gaitgym.envs.core.batch import BatchVectorEnv

    seeds = [int(s) for s in seeds]
    out, trace = [], None
    for start in range(0, len(seeds), BATCH_SIZE):
        chunk = seeds[start : start + BATCH_SIZE]
        vec = gym.make_vec(env_id, num_envs=len(chunk), vectorization_mode="vector_entry_point", **settings)
        sim = vec.unwrapped.sim if isinstance(vec.unwrapped, BatchVectorEnv) else None
        if sim is None:
            raise ValueError(f"{env_id} has no batched form: score it with the single-env loop")
        try:
            for episode in range(episodes):
                metrics, first = _round(sim, policy, chunk if episode == 0 else None, record and start == 0 and episode == 0)
                out += [(seed, episode, m) for seed, m in zip(chunk, metrics)]
                trace = first if first is not None else trace
        finally:
            vec.close()
    order = {s: i for i, s in enumerate(seeds)}
    out.sort(key=lambda r: (order[r[0]], r[1]))
    return out, trace


def _round(sim, policy, seeds, record: bool):
    """One episode per simulation, all started together; the metrics of each, and row 0's trace."""
    u = sim.env
    n = sim.num_envs
    keys = sorted({k for m in u.episode_metrics for k in m.inputs} | {k for k, _ in u.effort_signals})
    policy.reset(None)
    obs = sim.reset(seeds=seeds)
    columns = {k: [] for k in keys}  # per step: (n,) arrays
    rewards, unstable_steps, terminated_steps = [], [], []
    length = np.zeros(n, dtype=int)  # steps each episode lasted
    done = np.zeros(n, dtype=bool)
    observations = [obs[0].copy()] if record else None
    while not done.all():
        action, _ = policy.predict(obs, deterministic=True)
        obs, reward, terminated, truncated, weighted, metrics, unstable = sim.step(np.asarray(action, dtype=float))
        info = {**dict(zip(sim.reward_keys, weighted.T)), **metrics}
        live = ~done
        length[live] += 1
        for k in keys:
            columns[k].append(np.array(info[k], dtype=float))
        rewards.append(reward.copy())
        unstable_steps.append(unstable.copy())
        terminated_steps.append(np.asarray(terminated, dtype=bool).copy())
        if record and live[0]:
            observations.append(obs[0].copy())
        done |= np.asarray(terminated, dtype=bool) | np.asarray(truncated, dtype=bool)
    stacked = {k: np.stack(v) for k, v in columns.items()}  # (steps, n)
    rewards, unstable_steps, terminated_steps = np.stack(rewards), np.stack(unstable_steps), np.stack(terminated_steps)
    results = []
    for i in range(n):
        steps = length[i]
        values = {k: stacked[k][:steps, i] for k in keys}
        m = {metric.name: metric(values if callable(metric.reduce) else values[metric.key]) for metric in u.episode_metrics}
        m.update({"return": float(np.sum(rewards[:steps, i])), "steps": float(steps), "unstable": float(unstable_steps[:steps, i].any()),
                  "terminated": float(terminated_steps[steps - 1, i])})  # fmt: skip
        results.append(m)
    trace = None
    if record:
        trace = {"time": np.arange(len(observations)) * u.dt, "obs": np.array(observations)}
        trace.update({k: stacked[k][: length[0], 0] for k in keys})
    return results, trace
