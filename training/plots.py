"""PNG plots of evaluation traces: reference vs actual for each tracked signal, and efforts."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

__all__ = ["plot_trace", "save_figure"]


def save_figure(fig, path: Path, legend_size: float | None = 7) -> Path:
    """Lay out ``fig`` (with its first axes' legend at ``legend_size``, None: none), write it as a
    PNG at ``path`` (its folder made) and close it."""
    if legend_size is not None:
        fig.axes[0].legend(fontsize=legend_size)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_trace(env, trace: dict, title: str, path: Path) -> Path:
    """One figure: tracked signals (reference dashed) then actuator efforts, against time."""
    u = env.unwrapped
    s = u.observation_structure
    tracked, efforts = u.tracked_signals, u.effort_signals
    rows = len(tracked) + len(efforts)
    fig, axes = plt.subplots(rows, 1, figsize=(8, 1.9 * rows + 0.6), sharex=True, squeeze=False)
    t, obs = trace["time"], trace["obs"]
    for ax, sig in zip(axes[:, 0], tracked):
        actual = obs[:, s[sig.actual[0]]][:, sig.actual[1]] * sig.scale
        ref = obs[:, s[sig.reference[0]]][:, sig.reference[1]] * sig.scale
        ax.plot(t, ref, "k--", lw=1.2, label="reference")
        ax.plot(t, actual, lw=1.4, label="actual")
        ax.set_ylabel(f"{sig.label} ({sig.unit})")
        ax.legend(loc="upper right", fontsize=8)
    for ax, (key, unit) in zip(axes[len(tracked) :, 0], efforts):
        ax.plot(t[1:], np.asarray(trace[key]), lw=1.2, color="tab:red")
        ax.set_ylabel(f"{key} ({unit})")
    axes[-1, 0].set_xlabel("time (s)")
    fig.suptitle(title)
    return save_figure(fig, path, legend_size=None)
