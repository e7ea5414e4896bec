"""Result files written atomically (temp file, then rename): tidy pandas frames as Parquet,
and small text files (markers, JSON). A reader or a kill never sees a partial file."""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path

import pandas as pd

__all__ = ["write_table", "write_text", "replacing"]


@contextlib.contextmanager
def replacing(path: str | os.PathLike) -> Iterator[str]:
    """A temp file next to `path` (same file system) to write in the block; renamed onto `path`
    when the block succeeds, removed when it fails. Permissions are a plain open()'s."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    umask = os.umask(0)
    os.umask(umask)
    os.fchmod(fd, 0o666 & ~umask)  # mkstemp makes it private
    os.close(fd)
    try:
        yield tmp
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def write_table(df: pd.DataFrame, path: str | os.PathLike) -> Path:
    """Write `df` to `path` as Parquet, atomically."""
    with replacing(path) as tmp:
        df.to_parquet(tmp, index=False)
    return Path(path)


def write_text(path: str | os.PathLike, text: str) -> Path:
    """Write a small text file atomically."""
    with replacing(path) as tmp:
        Path(tmp).write_text(text)
    return Path(path)
