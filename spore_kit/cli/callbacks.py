"""Hydra callbacks of `spore-kit`: collect a multirun's tables when its last job has ended."""

from __future__ import annotations

import sys
from typing import Any

from hydra.experimental.callback import Callback
from omegaconf import DictConfig

from spore_kit.results.collect import collect_into

__all__ = ["CollectSweep"]


class CollectSweep(Callback):
    """Write `sweep.parquet` into the sweep directory; exit 1 if any job failed or is missing.

    `snapshots`: the snapshot times (s) to keep (`spore-kit-collect --snapshots`; None: up to 4,
    first to last), e.g. the paper's time points in an experiment preset
    (`hydra.callbacks.collect.snapshots`)."""

    def __init__(self, snapshots: list[float] | None = None) -> None:
        self.snapshots = None if snapshots is None else [float(t) for t in snapshots]

    def on_multirun_end(self, config: DictConfig, **kwargs: Any) -> None:
        if collect_into(config.hydra.sweep.dir, self.snapshots):
            sys.exit(1)  # after every job ran and the finished ones were collected
