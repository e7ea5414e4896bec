"""Result files written atomically (temp file, then rename): tidy pandas frames as Parquet,
and small text files (markers, JSON). A reader or a kill never sees a partial file.

A table that only grows (synapse snapshots) is a `PartedTable`: a directory of Parquet part
files that `pd.read_parquet(directory)` reads as one table, so that saving after every bin
costs the new rows, not the whole table again (which grows with the square of the run).
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path

import pandas as pd

from spore_kit.errors import WriteError

__all__ = ["PartedTable", "write_table", "write_text", "replacing", "at_times", "clear_interrupted_writes"]


@contextlib.contextmanager
def replacing(path: str | os.PathLike) -> Iterator[str]:
    """A temp file next to `path` (same file system) to write in the block; renamed onto `path`
    when the block succeeds, removed when it fails. Permissions are a plain open()'s.

    Raises:
        WriteError: the file system refused the write (full, a size limit, read-only), naming `path`.
    """
    path, tmp = Path(path), None
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
        umask = os.umask(0)
        os.umask(umask)
        os.fchmod(fd, 0o666 & ~umask)  # mkstemp makes it private
        os.close(fd)
        yield tmp
        os.replace(tmp, path)
    except OSError as err:
        reason = err.strerror or (os.strerror(err.errno) if err.errno else str(err).splitlines()[0])
        raise WriteError(f"cannot write {path}: {reason}") from err
    finally:
        if tmp is not None and os.path.exists(tmp):
            os.unlink(tmp)


def clear_interrupted_writes(directory: str | os.PathLike) -> None:
    """Remove the temp files that `replacing` leaves when its process is killed mid-write."""
    for tmp in Path(directory).glob(".*.tmp"):
        tmp.unlink(missing_ok=True)


def write_table(df: pd.DataFrame, path: str | os.PathLike, compact: bool = False) -> Path:
    """Write `df` to `path` as Parquet, atomically.

    Float columns are not dictionary-encoded: for theta and w (nearly all values distinct)
    pyarrow's dictionary attempt made a snapshot 4x slower to write and 10% larger.
    `compact`: zstd, floats byte-stream-split, for files kept in `results/` (a collected
    snapshot 15% smaller than with the default snappy), not for a run's per-bin parts.
    """
    floats = [c for c in df.columns if pd.api.types.is_float_dtype(df[c])]
    coded = [c for c in df.columns if c not in floats]
    extra = {"compression": "zstd", "use_byte_stream_split": floats} if compact and floats else {}
    with replacing(path) as tmp:
        df.to_parquet(tmp, index=False, use_dictionary=coded, **extra)
    return Path(path)


def at_times(times, *also: tuple) -> list[list[tuple]]:
    """A Parquet read filter: rows with t_s in `times` (and the conditions `also`).

    Written as one equality per time (OR of ANDs): pyarrow 26's `("t_s", "in", [0.0, ...])`
    drops the rows of a part file that holds only t = 0 (min = max = 0 in its statistics)."""
    return [[*also, ("t_s", "==", float(t))] for t in times]


def write_text(path: str | os.PathLike, text: str) -> Path:
    """Write a small text file atomically."""
    with replacing(path) as tmp:
        Path(tmp).write_text(text)
    return Path(path)


class PartedTable:
    """A directory `path` of parts `part-<index>.parquet`, read in index order as one table
    (parts of another format, e.g. `.npy` event arrays, with `suffix`; `append` writes Parquet).

    `index` is the position of the part's first row block in the writer's sequence, so that
    a run resumed from a checkpoint rewrites exactly the parts it wrote before.
    """

    def __init__(self, path: str | os.PathLike, suffix: str = ".parquet"):
        self.path, self.suffix = Path(path), suffix

    def part(self, index: int) -> Path:
        return self.path / f"part-{index:08d}{self.suffix}"  # zero-padded: names sort as indices

    def keep(self, below: int) -> None:
        """Remove every part from `index` = `below` on (all with 0; a whole-file table of the
        old layout too) and any part a kill left half-written, so that no stale rows of an
        earlier run remain; make the directory."""
        if self.path.is_file():
            self.path.unlink()
        self.path.mkdir(parents=True, exist_ok=True)
        clear_interrupted_writes(self.path)
        for part in self.path.glob(f"part-*{self.suffix}"):
            if int(part.stem.split("-")[1]) >= below:
                part.unlink()

    def append(self, df: pd.DataFrame, index: int) -> Path:
        """Write the rows `df` as part `index`, atomically."""
        return write_table(df, self.part(index))
