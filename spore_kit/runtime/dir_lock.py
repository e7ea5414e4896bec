"""One writer per output directory: a run holds an exclusive lock on its directory for its
whole life, so two runs (two terminals, or a sweep repeated while the first still runs) never
interleave their tables and checkpoints.

The lock is `flock` on `.spore-kit.lock` in the directory, which holds the holder's pid. The
kernel releases it when the process ends, however it ends, so the lock of a killed run never
blocks its resumption. Locks are re-entrant within a process (the CLI takes the directory's
lock before Hydra writes into it, the run takes it again).
"""

from __future__ import annotations

import contextlib
import fcntl
import os
from collections.abc import Iterator
from pathlib import Path

from spore_kit.errors import Error

__all__ = ["DirectoryLocked", "LOCK", "hold"]

LOCK = ".spore-kit.lock"
_held: set[Path] = set()  # the directories this process holds


class DirectoryLocked(Error):
    """Another live process is writing into the output directory."""


@contextlib.contextmanager
def hold(directory: str | Path) -> Iterator[Path]:
    """Hold `directory`'s lock (making the directory) while the block runs.

    Raises:
        DirectoryLocked: another process holds it; the message names the directory and its pid.
    """
    path = Path(directory).resolve()
    if path in _held:
        yield path
        return
    path.mkdir(parents=True, exist_ok=True)
    fd = os.open(path / LOCK, os.O_RDWR | os.O_CREAT, 0o644)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        holder = os.pread(fd, 32, 0).decode(errors="replace").strip() or "unknown"
        os.close(fd)
        raise DirectoryLocked(f"{path}: another run (pid {holder}) is writing into it; "
                              "wait for it to end, or choose another output directory") from None
    os.ftruncate(fd, 0)
    os.pwrite(fd, f"{os.getpid()}\n".encode(), 0)
    _held.add(path)
    try:
        yield path
    finally:
        _held.discard(path)
        fcntl.flock(fd, fcntl.LOCK_UN)
        os.close(fd)
