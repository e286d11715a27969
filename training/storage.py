"""What a training run writes, written so that nothing is lost or half-written.

* :func:`atomic_write` -- write a temporary file beside the target, fsync, rename over it: a
  reader (or a ``--resume`` after ``kill -9``) sees the old file or the new one, never a torn one;
  an interrupted write removes its temporary file, and :func:`remove_leftovers` the ones a
  ``kill -9`` left (a resume calls it).
* :func:`save_model` -- an SB3 ``.zip`` with gaitgym's own entries added: the normalization
  statistics the model was trained with (``gaitgym/normalization.json``, plain numbers) and a
  small record (``gaitgym/record.json``: step count, env id, interface fields, the statistics'
  fingerprint, and for a best model the evaluation score it was saved for), so model,
  statistics and score can never disagree, and a loader refuses files beside it that do.
* :func:`save_replay_buffer` / :func:`load_replay_buffer` -- the off-policy replay buffer as
  arrays in ``.npz`` (no pickle).
* :func:`valid_checkpoint` -- whether a checkpoint zip is complete and readable.
* :class:`RunLock` -- an exclusive lock (``filelock``) on ``<run>/.lock`` while a process trains a
  run; the operating system releases it when the process dies, even by ``kill -9``.
"""

from __future__ import annotations

import io
import json
import os
import zipfile
from pathlib import Path

import numpy as np

from gaitgym.policies.normalization import RECORD_ENTRY, STATISTICS_ENTRY, Statistics, zip_record

__all__ = [
    "RunBusy",
    "RunLock",
    "atomic_write",
    "load_replay_buffer",
    "read_record",
    "remove_leftovers",
    "save_model",
    "save_replay_buffer",
    "valid_checkpoint",
]

_BUFFER_FIELDS = ("observations", "next_observations", "actions", "rewards", "dones", "timeouts")


def atomic_write(path: Path, data: bytes) -> None:
    """Replace ``path`` by ``data`` atomically (same-folder temporary file, fsync, rename)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        with open(tmp, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException as exc:  # a signal or a full disk mid-write: the old file stays, the partial one goes
        tmp.unlink(missing_ok=True)
        if isinstance(exc, OSError) and exc.errno is not None and exc.filename is None:  # name the file a write's error leaves unnamed
            raise OSError(exc.errno, exc.strerror, str(path)) from exc
        raise
    folder = os.open(path.parent, os.O_RDONLY)
    try:
        os.fsync(folder)
    finally:
        os.close(folder)


def remove_leftovers(run_dir: Path) -> list[Path]:
    """Delete the temporary files (``.<name>.<pid>.tmp``) that a ``kill -9`` mid-write left in a run
    -- call it holding the run's lock, when no process of the run writes -- and return them."""
    leftovers = sorted(p for p in Path(run_dir).rglob(".*.tmp") if p.is_file())
    for p in leftovers:
        p.unlink(missing_ok=True)
    return leftovers


INTERFACE_ATTRIBUTE = "gaitgym_interface"  # set on a model by make_model: {"env_id": ..., "interface": {...}}


def save_model(model, path: Path, record: dict | None = None) -> Path:
    """Save ``model`` to ``path`` (atomically) with its normalization statistics and a record of
    its steps, ``record``, the env id and interface fields it was trained with (where
    ``make_model`` noted them) and its statistics' fingerprint (``None``: trained on raw
    observations) -- so that the model's own file, not an editable ``config.yaml`` or a stray
    statistics file beside it, says what it needs."""
    buffer = io.BytesIO()
    model.save(buffer, exclude=[INTERFACE_ATTRIBUTE])
    venv = model.get_vec_normalize_env()
    statistics = Statistics.of(venv) if venv is not None else None
    own = {
        "timesteps": int(model.num_timesteps),
        **(getattr(model, INTERFACE_ATTRIBUTE, None) or {}),
        "normalization": None if statistics is None else statistics.fingerprint(),
        **(record or {}),
    }
    with zipfile.ZipFile(buffer, "a") as z:
        if statistics is not None:
            z.writestr(STATISTICS_ENTRY, statistics.to_json())
        z.writestr(RECORD_ENTRY, json.dumps(own))
    atomic_write(path, buffer.getvalue())
    return Path(path)


read_record = zip_record  # the gaitgym/record.json of a model zip (None if it has none or is unreadable)


def valid_checkpoint(path: Path, needs_statistics: bool) -> str | None:
    """``None`` if ``path`` is a complete checkpoint zip, else what is wrong with it."""
    try:
        with zipfile.ZipFile(path) as z:
            bad = z.testzip()
            names = set(z.namelist())
    except (OSError, zipfile.BadZipFile, EOFError) as exc:
        return f"unreadable ({exc})"
    if bad is not None:
        return f"corrupt entry {bad}"
    missing = {"data", "policy.pth"} - names
    if needs_statistics:
        missing |= {STATISTICS_ENTRY} - names
    return f"missing {sorted(missing)}" if missing else None


def save_replay_buffer(model, path: Path) -> None:
    """The replay buffer's arrays and position as ``.npz`` (atomically)."""
    buf = model.replay_buffer
    arrays = {name: getattr(buf, name) for name in _BUFFER_FIELDS if getattr(buf, name, None) is not None}
    arrays.update(pos=np.array(buf.pos), full=np.array(buf.full), timesteps=np.array(model.num_timesteps))
    out = io.BytesIO()
    np.savez(out, **arrays)
    atomic_write(path, out.getvalue())


def load_replay_buffer(model, path: Path) -> None:
    """Fill ``model``'s (fresh) replay buffer from :func:`save_replay_buffer`'s file (no pickle)."""
    buf = model.replay_buffer
    try:
        with np.load(path, allow_pickle=False) as data:
            for name in _BUFFER_FIELDS:
                if getattr(buf, name, None) is None:
                    continue
                if name not in data or data[name].shape != getattr(buf, name).shape:
                    got = data[name].shape if name in data else "nothing"
                    raise ValueError(f"{name} has shape {got}, the model's buffer {getattr(buf, name).shape}")
                getattr(buf, name)[...] = data[name]
            buf.pos, buf.full = int(data["pos"]), bool(data["full"])
    except (OSError, KeyError, ValueError, zipfile.BadZipFile, EOFError) as exc:
        raise ValueError(f"cannot restore the replay buffer from {path}: {exc}") from None


class RunBusy(ValueError):
    """Another process is training this run."""


class RunLock:
    """Exclusive lock on a run directory while this process trains it: ``filelock`` on
    ``<run>/.lock`` (``flock`` on POSIX, ``msvcrt`` on Windows), which the operating system releases
    when the process dies, even by ``kill -9``."""

    def __init__(self, run_dir: Path):
        from filelock import FileLock

        self.path = Path(run_dir) / ".lock"
        self._lock = FileLock(self.path)

    def __enter__(self) -> RunLock:
        from filelock import Timeout

        try:
            self._lock.acquire(timeout=0)
        except Timeout:
            raise RunBusy(f"{self.path.parent} is being trained by another process; wait for it or stop it first") from None
        return self

    def __exit__(self, *exc) -> None:
        self._lock.release()
