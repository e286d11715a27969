"""Compiled per-step task logic (Numba): one implementation for one env and for a batch.

A task's per-step arithmetic -- observation, reward terms, metrics, termination -- touches a few
dozen numbers per env.  In NumPy each operation is a ufunc call with a ~1 us floor, which made the
Python layer cost more than the physics.  A task may instead write that arithmetic as
:func:`kernel` functions that loop over the rows of ``(N, k)`` arrays: the single env passes its
``(k,)`` MjData views as one-row ``(1, k)`` views (:func:`rows`), the batched env its bound
``(N, k)`` fields, so both run the same compiled code.

Kernels are compiled on first use -- only those of the env being made, and a batched env's only
when one is made -- and cached on disk next to the source (Numba's ``cache=True``; a read-only
install falls back to the user's cache directory, or to ``NUMBA_CACHE_DIR``), so a later process
loads them in milliseconds; a first run says in one line on stderr that it compiles
(:func:`compiling_for` names the env), and ``gaitgym compile`` does it ahead.  Where no cache is
writable they compile in every process instead (a warning says so).  They use strict IEEE
arithmetic (no ``fastmath``, so no fused multiply-add): a sum or product rounds once, as
Python's and NumPy's do, and ``exp``/``sin``/``cos`` come from the C library -- whose last bits,
like NumPy's SIMD loops', differ by CPU, so a kernel and a NumPy reference of one formula agree
within a tolerance, not bit for bit (``tests/agreement.py``).

Constants reach a kernel as one int64 array of addresses (``k``) and float64 rows of values
(``p``: one row for every env, or one per env of a batch whose envs run different episode
configs, ``Task.stacked``; a row loop reads ``p[r % len(p)]``), read through index names
declared beside the kernel (cheaper to pass than many scalars or a tuple).
"""

from __future__ import annotations

import sys
import warnings

import numba
import numpy as np
from numba.core import event

__all__ = [
    "all_finite", "before_physics", "clip_finite", "compiling_for", "gather_steps", "kernel", "named", "not_terminated", "put", "rows",
    "settle", "weigh_rows",
]  # fmt: skip

_warned = False  # that the kernels cannot be cached


class _FirstRunNotice(event.Listener):
    """Says, once per process and env, that gaitgym's kernels are being compiled: Numba broadcasts
    ``numba:compile`` only where a kernel is not in the disk cache (a first run after an install or
    an edit), and a first run compiles for a few seconds."""

    def __init__(self):
        self.label, self.told = "gaitgym", set()

    def on_start(self, ev):
        dispatcher = ev.data.get("dispatcher")
        module = getattr(getattr(dispatcher, "py_func", None), "__module__", "") or ""
        if module.startswith("gaitgym.") and self.label not in self.told:
            self.told.add(self.label)
            print(f"compiling gaitgym kernels for {self.label} (first run only; cached for later runs) ...", file=sys.stderr, flush=True)

    def on_end(self, ev):
        pass


_notice = _FirstRunNotice()
event.register("numba:compile", _notice)


def compiling_for(label: str) -> None:
    """Name what the kernels compiled from now on are for (an env id), in the first-run notice."""
    _notice.label = label


def kernel(function=None, *, inline: bool = False, inner: bool = False):
    """``function`` compiled by Numba (no GIL), its machine code cached on disk where Numba finds a
    writable place; else compiled anew in every process, with a warning naming ``NUMBA_CACHE_DIR``.

    ``@kernel(inline=True)`` marks a small helper that kernels call with constant arguments (an
    offset, a joint index): Numba inlines it into each caller instead of compiling it once per
    distinct constant (a tenth of a second each, on a first run); ``@kernel(inner=True)`` one that
    only kernels call (a row function): it gets no Python entry point.

    Every kernel is compiled without the C-callable wrapper (first-class function use, which none
    needs) and with NumPy's error model (a division by zero gives inf or nan, as in NumPy, which
    the envs' divergence checks catch, instead of raising): both shorten a first run's compiling
    and leave every finite result as it was."""
    if function is None:
        return lambda f: kernel(f, inline=inline, inner=inner)
    options = {"nogil": True, "no_cfunc_wrapper": True, "error_model": "numpy"}
    if inline:
        options["inline"] = "always"
    if inner:
        options["no_cpython_wrapper"] = True
    try:
        return numba.njit(cache=True, **options)(function)
    except RuntimeError as error:  # Numba: "cannot cache function ...: no locator available for file ..."
        if "no locator available" not in str(error):
            raise
        global _warned
        if not _warned:
            _warned = True
            warnings.warn(f"gaitgym's kernels cannot be cached on disk ({error}); they compile in every process (about 15 s). "
                          "Set NUMBA_CACHE_DIR to a writable directory to cache them.", RuntimeWarning, stacklevel=2)  # fmt: skip
        return numba.njit(**options)(function)


def rows(x: np.ndarray, ndim: int = 1) -> np.ndarray:
    """``x`` as ``(N, ...)`` rows: a one-row view of one env's array of ``ndim`` dimensions (``(k,)``;
    ``(nbody, 6)`` for ``xfrc_applied``: ``ndim=2``), a batch's ``(N, ...)`` as is, more leading
    axes flattened into one (a view where the array's layout allows, else a copy: for inputs)."""
    if x.ndim == ndim:
        return x[None]
    return x if x.ndim == ndim + 1 else x.reshape((-1,) + x.shape[x.ndim - ndim :])


def not_terminated(lead: tuple[int, ...]):
    """``terminated`` of a task whose episodes only end by time: False for one env, zeros for a batch."""
    return False if lead == () else np.zeros(lead, dtype=bool)


def named(names: tuple[str, ...], values: np.ndarray) -> dict:
    """Metrics ``{name: value}`` from a kernel's ``(..., len(names))`` output: floats for one env's
    ``(k,)`` row, ``(N,)`` column views for a batch's."""
    if values.ndim == 1:
        return dict(zip(names, values.tolist()))
    return dict(zip(names, values.T if values.ndim == 2 else np.moveaxis(values, -1, 0)))


@kernel(inline=True)
def put(out, at, values, start, count):
    """``out[at : at + count] = values[start : start + count]`` in a kernel, element by element (a
    slice assignment there costs several times more)."""
    for j in range(count):
        out[at + j] = values[start + j]


@kernel
def weigh_rows(weights, terms, weighted, reward):
    """``weighted = weights * terms`` per row of ``(N, n_terms)`` terms, ``reward`` (N,) their sum in term order."""
    for r in range(terms.shape[0]):
        reward[r] = _weigh_row(weights, terms[r], weighted[r])


@kernel(inner=True)
def _weigh_row(weights, terms, weighted):
    total = 0.0
    for i in range(weights.size):
        w = weights[i] * terms[i]
        weighted[i] = w
        total += w
    return total


@kernel
def all_finite(x):
    """Whether every entry of the C-contiguous array ``x`` is finite."""
    for v in x.reshape(-1):
        if not np.isfinite(v):
            return False
    return True


@kernel
def gather_steps(tables, steps, lengths, advance, out):
    """``steps[r] += advance``, then ``out[r] = tables[steps[r], r]``: each simulation's row of its
    per-episode table, from the step-major ``(steps, N, k)`` tables, of which simulation ``r``'s
    holds ``lengths[r]`` steps.  False, with nothing gathered, if a simulation's step is past its
    table."""
    for r in range(steps.shape[0]):
        steps[r] += advance
    for r in range(steps.shape[0]):
        if steps[r] >= lengths[r]:
            return False
    for r in range(out.shape[0]):
        out[r] = tables[steps[r], r]
    return True


@kernel
def before_physics(actions, time, warning, first, count, time_before, counts_before):
    """Before a batch's physics: clip the C-contiguous ``(N, nu)`` actions to [-1, 1] in place (as
    :func:`clip_finite`) and note each simulation's time and bad-state warning count (for
    :func:`settle`).  False if an action is not finite."""
    for r in range(time.shape[0]):
        time_before[r] = time[r]
        counts_before[r] = _warning_count(warning[r], first, count)
    return _clip_finite(actions.reshape(-1))


@kernel
def settle(time, time_before, half_dt, counts_before, warning, first, count, obs, weights, terms, end_time,
           weighted, reward, truncated, unstable):  # fmt: skip
    """After a batch's physics: each simulation's weighted reward terms and reward (as
    :func:`weigh_rows`), whether its episode's time is up, and whether its step diverged (as
    :func:`_unstable_rows`).  Returns how many diverged."""
    for r in range(time.shape[0]):
        reward[r] = _weigh_row(weights, terms[r], weighted[r])
        truncated[r] = time[r] >= end_time[r]
    return _unstable_rows(time, time_before, half_dt, counts_before, warning, first, count, obs, unstable)


@kernel
def _unstable_rows(time, time_before, half_dt, counts_before, warning, first, count, obs, out):
    """``out[r]``: simulation ``r``'s step diverged -- MuJoCo reset it (time ran backwards, or its
    count of bad qpos/qvel/qacc warnings rose) or its observation is not finite.  Returns how many did."""
    n = 0
    for r in range(out.shape[0]):
        bad = time[r] < time_before[r] + half_dt or _warning_count(warning[r], first, count) != counts_before[r]
        if not bad:
            for v in obs[r]:
                if not np.isfinite(v):
                    bad = True
                    break
        out[r] = bad
        n += bad
    return n


@kernel
def _warning_count(warning, first, count):
    """One simulation's summed counts of the ``count`` MuJoCo warnings from ``first`` (its rows of a
    batch's ``warning`` field, (mjNWARNING, 2) of (lastinfo, number))."""
    total = 0
    for w in range(first, first + count):
        total += warning[w, 1]
    return total


@kernel
def _clip_finite(a):
    finite = True
    for i in range(a.size):
        v = a[i]
        if not np.isfinite(v):
            finite = False
        elif v > 1.0:
            a[i] = 1.0
        elif v < -1.0:
            a[i] = -1.0
    return finite


def clip_finite(a: np.ndarray) -> bool:
    """Clip the C-contiguous float64 array ``a`` to [-1, 1] in place (``np.clip``'s values for
    finite entries); False if any entry is not finite."""
    return _clip_finite(a.reshape(-1))
