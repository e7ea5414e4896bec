"""The contract of a sensor: frames of a task -> address events of one control interval.

A sensor is stateful (a DVS keeps a per-pixel reference). `reset(frame, rng)` starts it on
the task's first frame; `events(frame, t0_s, t1_s)` gives the events of the interval that
ends with `frame`, stamped inside [t0_s, t1_s]. `rng` is the sensor's own generator (seeded
from the run's seed) for sensors with noise; deterministic sensors ignore it.
"""

from __future__ import annotations

import abc
import dataclasses

import numpy as np

__all__ = ["Events", "NO_EVENTS", "Sensor"]


@dataclasses.dataclass(frozen=True)
class Events:
    """Address events of one frame interval: pixel column x, row y, polarity, time (s).

    Not sorted by time: the encoders bin them into network steps.
    """

    x: np.ndarray
    y: np.ndarray
    polarity: np.ndarray
    t_s: np.ndarray

    def __len__(self) -> int:
        return int(self.x.size)


NO_EVENTS = Events(np.zeros(0, np.int64), np.zeros(0, np.int64), np.zeros(0, np.int8), np.zeros(0))


class Sensor(abc.ABC):
    """A built sensor (what a sensor schema's `build()` returns)."""

    @abc.abstractmethod
    def reset(self, frame: np.ndarray, rng: np.random.Generator | None = None) -> None:
        """Start on the task's first frame (it gives no events)."""

    @abc.abstractmethod
    def events(self, frame: np.ndarray, t0_s: float, t1_s: float) -> Events:
        """The events of the interval [t0_s, t1_s] that ends with `frame`."""
