"""Replay a policy from a run's `synapses.parquet` snapshot, frozen, or learning on from it (`learn`).

`keep` < 1 is a lesion study: only that fraction of the synapses, the strongest (largest theta),
keep their theta; the others are retracted (theta = RETRACTED, w = 0 by Eq. 8). How few
synapses a learned policy needs says how much a prior that weakens most of them can cost it.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow.dataset as pq_dataset

from spore_kit.errors import ConfigError, Violation
from spore_kit.policies.base import Policy, PolicyContext
from spore_kit.registry import register

__all__ = ["File"]

COLUMNS = ("t_s", "pre", "post", "k", "theta")
RETRACTED = -1.0  # theta of a lesioned synapse: w = 0; a frozen replay keeps it where theta_min <= -1 (the paper: -2)


@register("policy", "file")
@dataclasses.dataclass(frozen=True)
class File(Policy):
    """theta of the snapshot at `t_s` (None: the last one) in the table at `path`: a run's
    synapses.parquet, or a collected snapshots.parquet (`spore-kit-collect`; theta as float32)
    with the `job` to read."""

    path: str = ""  # a synapses.parquet written by spore-kit, or a collected snapshots.parquet
    t_s: float | None = None  # snapshot time (s); None: the last snapshot
    job: int | None = None  # a collected table's job (its `job` column); None: a run's own table
    learn: bool = False  # true: learning on from the snapshot (does learning keep a good policy?)
    keep: float = 1.0  # fraction of synapses kept, the strongest; the others retracted (a lesion study)

    @property
    def learns(self) -> bool:
        return self.learn

    def check(self) -> Iterator[Violation]:
        if not 0.0 <= self.keep <= 1.0:
            yield Violation("keep", self.keep, "must be a fraction in [0, 1]")
        path = Path(self.path).expanduser()
        if not path.exists():
            yield Violation("path", self.path, "must be an existing synapses.parquet (policy=file)")
            return
        try:
            names = pq_dataset.dataset(path, format="parquet").schema.names  # a part-file directory or one file
        except Exception as err:  # not Parquet at all
            yield Violation("path", self.path, f"is not a Parquet table ({type(err).__name__})")
            return
        missing = [c for c in COLUMNS if c not in names]
        if missing:
            yield Violation("path", self.path, f"has no column {', '.join(missing)} (not a synapses.parquet)")
            return
        collected = "job" in names
        if collected and self.job is None:
            yield Violation("job", None, f"must name one of the jobs: {self.path} is a collected table (a job column)")
            return
        if not collected and self.job is not None:
            yield Violation("job", self.job, f"must be null: {self.path} is one run's table (no job column)")
            return
        times = self._times(path)
        if self.job is not None and times.size == 0:  # no row of that job
            yield Violation("job", self.job, f"is not a job of {self.path}")
            return
        if self._chosen(times) is None:
            shown = ", ".join(f"{t:g}" for t in sorted(times)[:8]) + (", ..." if times.size > 8 else "")
            yield Violation("t_s", self.t_s, f"is not a snapshot time of {self.path} ({shown})")

    def _chosen(self, times: np.ndarray) -> float | None:
        """The snapshot time among `times` that `t_s` selects (the last if None), or None."""
        if self.t_s is None:
            return float(np.max(times))
        close = times[np.isclose(times, self.t_s, rtol=0, atol=1e-6)]
        return float(close[0]) if close.size else None

    def _job_filter(self) -> list[tuple]:
        """The Parquet filter of the chosen job (none for a run's own table)."""
        return [] if self.job is None else [("job", "==", self.job)]

    def _times(self, path: Path) -> np.ndarray:
        return pd.read_parquet(path, columns=["t_s"], filters=self._job_filter() or None).t_s.unique()

    def snapshot(self) -> pd.DataFrame:
        """The rows of the chosen snapshot (only those are read), sorted by pair (pre, post), then k."""
        path = Path(self.path).expanduser()
        t = self._chosen(self._times(path))
        table = pd.read_parquet(path, columns=list(COLUMNS), filters=[("t_s", "==", t), *self._job_filter()])
        return table.sort_values(["pre", "post", "k"])

    def theta(self, context: PolicyContext) -> np.ndarray:
        rows = self.snapshot()
        shape = (context.n_pairs, context.n_parallel)
        if len(rows) != shape[0] * shape[1] or rows.pre.max() >= context.n_input or rows.post.max() >= context.n_motor:
            found = f"{rows.pre.max() + 1} inputs x {rows.post.max() + 1} motors x {rows.k.max() + 1} parallel"
            want = f"{context.n_input} x {context.n_motor} x {context.n_parallel}"
            raise ConfigError([Violation("policy.path", self.path, f"holds {found} synapses; this network has {want}")])
        theta = rows.theta.to_numpy().reshape(shape)
        if not np.all(np.isfinite(theta)):
            bad = int(np.count_nonzero(~np.isfinite(theta)))
            raise ConfigError([Violation("policy.path", self.path, f"holds {bad} theta values that are NaN or infinite")])
        if self.keep < 1.0:
            flat = theta.reshape(-1).copy()
            lesioned = np.argsort(-flat, kind="stable")[round(self.keep * flat.size) :]  # all but the strongest
            flat[lesioned] = np.minimum(flat[lesioned], RETRACTED)
            theta = flat.reshape(shape)
        return theta
