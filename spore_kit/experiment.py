"""One simulation run from typed configs to result tables: the library's entry point.

`Run` holds the top-level keys (duration, seed, dt, sampling, back end); `run_experiment`
takes it with the built config groups and writes the tables into an output directory.
Usable from Python without Hydra; the CLI only composes and validates.
"""

from __future__ import annotations

import dataclasses
import json
import logging
import math
from collections.abc import Iterator
from pathlib import Path

from spore_kit import backend
from spore_kit.errors import Violation, choice_error
from spore_kit.network import FeedforwardNetwork
from spore_kit.openloop import OpenLoop, run_open_loop
from spore_kit.rules.spore import SporeRule
from spore_kit.schema import Schema, positive
from spore_kit.tables import write_table

__all__ = ["Run", "run_experiment"]

logger = logging.getLogger(__name__)


def _multiple(value: float, of: float) -> bool:
    ratio = value / of
    return math.isclose(ratio, round(ratio), rel_tol=0, abs_tol=1e-9 * max(1.0, ratio))


@dataclasses.dataclass(frozen=True)
class Run(Schema):
    """Top-level keys of a run: simulated duration (s), seed of all randomness, dt (ms), ..."""

    duration: float = 20.0  # simulated seconds
    seed: int = 0  # seeds Brian2, numpy and the task
    dt: float = 1.0  # network time step h, ms
    snapshot_every: float = 10.0  # simulated seconds between synapse snapshots
    target: str = "cython"  # Brian2 code generation target: cython or numpy (debug only)
    cache_dir: str | None = None  # compiled-code cache (None: Brian2's default)

    def check(self) -> Iterator[Violation]:
        yield from positive(self, "duration", "dt", "snapshot_every")
        if self.target not in ("cython", "numpy"):
            yield choice_error("target", self.target, ("cython", "numpy"))
        for key in ("duration", "snapshot_every"):
            value = getattr(self, key)
            if value > 0 and self.dt > 0 and not _multiple(value * 1e3, self.dt):
                yield Violation(key, value, f"must be a multiple of dt={self.dt} ms")


def run_experiment(
    run: Run, task: OpenLoop, network: FeedforwardNetwork, synapse: SporeRule, out_dir: str | Path
) -> dict[str, Path]:
    """Simulate and write `metrics.parquet`, `synapses.parquet`, `timing.json` into `out_dir`."""
    out = Path(out_dir)
    backend.configure(run.target, run.cache_dir, run.seed)
    metrics, synapses, timing = run_open_loop(
        task, network, synapse, run.duration, run.dt, run.seed, run.snapshot_every
    )
    paths = {
        "metrics": write_table(metrics, out / "metrics.parquet"),
        "synapses": write_table(synapses, out / "synapses.parquet"),
    }
    (out / "timing.json").write_text(json.dumps(timing, indent=2))
    logger.info("simulated %.1f s at %.1fx real time", run.duration, timing["rtf"])
    return paths
