"""Safety events counted beside the primary metric: falls, belt slips, scuffs, rail saturation.

A policy that wins on its primary metric while its foot slides over the belt in half of its
episodes has not won; every comparison table therefore says, per policy, in how many of its n
episodes each of the env's ``safety_events`` (``envs/core/metrics.py``) happened, plus
``diverged`` (the simulation diverged: the episode was truncated with ``sim_unstable``) for every
env.
"""

from __future__ import annotations

from gaitgym.envs.core.metrics import SafetyEvent

__all__ = ["DIVERGED", "count_events", "events_cell", "events_of", "events_table"]

DIVERGED = SafetyEvent("diverged", "unstable", 0.5, "the simulation diverged (the episode was truncated, flagged sim_unstable)")


def events_of(env) -> tuple[SafetyEvent, ...]:
    """The env's declared safety events, then ``diverged``."""
    return (*getattr(env.unwrapped, "safety_events", ()), DIVERGED)


def count_events(results, events) -> dict[str, dict[str, tuple[int, int]]]:
    """{policy: {event: (episodes in which it happened, episodes)}} of ``EpisodeResult`` s."""
    out: dict[str, dict[str, tuple[int, int]]] = {}
    for policy in dict.fromkeys(r.policy for r in results):
        mine = [r.metrics for r in results if r.policy == policy]
        out[policy] = {e.name: (sum(e.happened(m) for m in mine), len(mine)) for e in events}
    return out


def events_cell(counts: dict[str, tuple[int, int]]) -> str:
    """``belt_slip 9/20, scuff 1/20`` of the events that happened, ``none of 20`` where none did."""
    happened = [f"{name} {k}/{n}" for name, (k, n) in counts.items() if k]
    return ", ".join(happened) if happened else f"none of {next(iter(counts.values()))[1]}"


def events_table(results, events) -> str:
    """Policies as rows, one column per event: ``k/n`` episodes; what each event is, below."""
    counts = count_events(results, events)
    lines = ["| policy | " + " | ".join(e.name for e in events) + " |", "|" + "---|" * (len(events) + 1)]
    lines += [f"| {p} | " + " | ".join(f"{k}/{n}" for k, n in c.values()) + " |" for p, c in counts.items()]
    legend = "; ".join(f"`{e.name}`: {e.doc}" for e in events)
    return "Safety events, episodes in which each happened (k/n):\n\n" + "\n".join(lines) + f"\n\n{legend}."
