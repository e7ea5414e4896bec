"""Standalone projects held by one job at a time: a slot directory under an exclusive lock.

Parallel jobs (a joblib or Slurm sweep, two terminals) never build in the same project; a
finished job's slot is taken by the next one, so a sweep compiles each model once per
parallel worker, not once per job. The lock is `flock`: a killed job releases it. (The
runtime device's Cython cache needs no slots: Brian2 locks each module it compiles.)

A new slot starts as a copy of the most recently used idle one (`seed_from`: globs in order
of preference, the closest models first), file times kept: Brian2 rewrites only the sources
whose text changed, so make compiles only those, not the whole project (a second worker of
a sweep, another seed or metrics bin, another model of the same network code).

A slot of the same code that another job holds is copied too once that job's build is done
(`built`): parallel jobs of a model no cache holds yet compile it once, not once per worker;
the later ones wait for the first build and copy it.
"""

from __future__ import annotations

import contextlib
import fcntl
import itertools
import shutil
from collections.abc import Iterator
from pathlib import Path

__all__ = ["cache_root", "locked_slot", "built", "TRANSIENT"]


def cache_root(cache_dir: str | None) -> Path:
    """Where spore-kit keeps compiled code: `cache_dir`, or ~/.cache/spore_kit."""
    return Path(cache_dir) if cache_dir else Path.home() / ".cache" / "spore_kit"


LOCK = ".lock"
BUILDING = ".building"  # held by the slot's job until its build is done (`built`)
_NOT_COPIED = (LOCK, BUILDING, "results", "make.deps")  # a run's outputs; header dependencies are remade
TRANSIENT = ".transient-"  # a running job's files that come and go (a library's per-run copy): never copied
_building: dict[Path, object] = {}  # slot -> its open build lock, while this process builds there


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
        _building[directory] = building = open(directory / BUILDING, "w")
        fcntl.flock(building, fcntl.LOCK_EX)  # never waits: only the slot's holder takes it exclusively
        try:
            if seed_from and not _project_files(directory):
                candidates = [c for glob in seed_from for c in sorted(parent.glob(glob), key=_last_used, reverse=True)]
                _seed(directory, candidates, same_code=f"{key}-")
            yield directory
        finally:
            built(directory)
            lock.close()
        return


def built(directory: Path) -> None:
    """The build in `directory` is done: jobs of the same code may copy the slot from now on."""
    building = _building.pop(directory, None)
    if building is not None:
        building.close()


def _project_files(directory: Path) -> list[Path]:
    return [p for p in directory.iterdir() if p.name not in (LOCK, BUILDING) and not p.name.startswith(TRANSIENT)]


def _last_used(directory: Path) -> float:
    lock = directory / LOCK
    return lock.stat().st_mtime if lock.exists() else 0.0


def _seed(directory: Path, candidates: list[Path], same_code: str) -> None:
    """Copy the first candidate with content that no process holds (shared lock while copying),
    or that holds the same code (name starting `same_code`) once its build is done."""
    for source in candidates:
        if source == directory or not source.is_dir() or not (source / LOCK).exists():
            continue
        with open(source / LOCK) as lock:
            try:
                fcntl.flock(lock, fcntl.LOCK_SH | fcntl.LOCK_NB)
                done = None
            except BlockingIOError:  # in use: its files may be half written until its build is done
                if not source.name.startswith(same_code) or not _project_files(source):
                    continue  # another model, or a job still choosing its slot: never waited for
                try:
                    done = open(source / BUILDING)
                except FileNotFoundError:
                    continue  # held by a spore-kit without build locks
                fcntl.flock(done, fcntl.LOCK_SH)  # waits for that job's build
            try:
                if not _project_files(source):
                    continue
                shutil.copytree(source, directory, dirs_exist_ok=True, ignore=lambda d, names: [
                    n for n in names if (d == str(source) and n in _NOT_COPIED) or n.startswith(TRANSIENT)])  # fmt: skip
                return
            finally:
                if done is not None:
                    done.close()
