"""Compiled-code caches held by one job at a time: a slot directory under an exclusive lock.

Parallel jobs (a joblib or Slurm sweep, two terminals) never write into the same cache; a
finished job's slot is taken by the next one, so a sweep compiles each model once per
parallel worker, not once per job. The lock is `flock`: a killed job releases it.
"""

from __future__ import annotations

import contextlib
import fcntl
import itertools
from collections.abc import Iterator
from pathlib import Path

__all__ = ["cache_root", "locked_slot"]


def cache_root(cache_dir: str | None) -> Path:
    """Where spore-kit keeps compiled code: `cache_dir`, or ~/.cache/spore_kit."""
    return Path(cache_dir) if cache_dir else Path.home() / ".cache" / "spore_kit"


@contextlib.contextmanager
def locked_slot(parent: Path, key: str) -> Iterator[Path]:
    """The first directory `parent/<key>-<slot>` no other process holds, held for the block."""
    for slot in itertools.count():
        directory = parent / f"{key}-{slot}"
        directory.mkdir(parents=True, exist_ok=True)
        lock = open(directory / ".lock", "w")
        try:
            fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            lock.close()
            continue
        try:
            yield directory
        finally:
            lock.close()
        return
