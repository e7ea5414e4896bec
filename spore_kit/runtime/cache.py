"""Standalone projects held by one job at a time: a slot directory under an exclusive lock.

Parallel jobs (a joblib or Slurm sweep, two terminals) never build in the same project; a
finished job's slot is taken by the next one, so a sweep compiles each model once per
parallel worker, not once per job. The lock is `flock`: a killed job releases it. (The
runtime device's Cython cache needs no slots: Brian2 locks each module it compiles.)

A new slot starts as a copy of the most recently used idle one (`seed_from`: globs in order
of preference, the closest models first), file times kept: Brian2 rewrites only the sources
whose text changed, so make compiles only those, not the whole project (a second worker of
a sweep, another seed or metrics bin, another model of the same network code).
"""

from __future__ import annotations

import contextlib
import fcntl
import itertools
import shutil
from collections.abc import Iterator
from pathlib import Path

__all__ = ["cache_root", "locked_slot"]


def cache_root(cache_dir: str | None) -> Path:
    """Where spore-kit keeps compiled code: `cache_dir`, or ~/.cache/spore_kit."""
    return Path(cache_dir) if cache_dir else Path.home() / ".cache" / "spore_kit"


LOCK = ".lock"
_NOT_COPIED = (LOCK, "results", "make.deps")  # a run's outputs; header dependencies are remade


@contextlib.contextmanager
def locked_slot(parent: Path, key: str, seed_from: tuple[str, ...] = ()) -> Iterator[Path]:
    """The first directory `parent/<key>-<slot>` no other process holds, held for the block;
    a new one is first filled from the latest idle slot matching the first glob of `seed_from`
    that matches one, else the next glob's."""
    for slot in itertools.count():
        directory = parent / f"{key}-{slot}"
        directory.mkdir(parents=True, exist_ok=True)
        lock = open(directory / LOCK, "w")
        try:
            fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            lock.close()
            continue
        try:
            if seed_from and not any(p.name != LOCK for p in directory.iterdir()):
                _seed(directory, [c for glob in seed_from for c in sorted(parent.glob(glob), key=_last_used, reverse=True)])
            yield directory
        finally:
            lock.close()
        return


def _last_used(directory: Path) -> float:
    lock = directory / LOCK
    return lock.stat().st_mtime if lock.exists() else 0.0


def _seed(directory: Path, candidates: list[Path]) -> None:
    """Copy the first candidate with content that no process holds (shared lock while copying)."""
    for source in candidates:
        if source == directory or not source.is_dir() or not (source / LOCK).exists():
            continue
        with open(source / LOCK) as lock:
            try:
                fcntl.flock(lock, fcntl.LOCK_SH | fcntl.LOCK_NB)
            except BlockingIOError:
                continue  # in use: its files may be half written
            if not any(p.name != LOCK for p in source.iterdir()):
                continue
            shutil.copytree(source, directory, dirs_exist_ok=True, ignore=lambda d, names: [
                n for n in names if d == str(source) and n in _NOT_COPIED])  # fmt: skip
            return
