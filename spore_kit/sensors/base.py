"""The contract of a sensor: frames of a task -> address events of one control interval.

Config side: a sensor's schema (`@register("sensor", name)`) subclasses `SensorConfig`, which
declares what it gives (`gives`: address events, or observation samples for
`encoder=population`), whether the run records its events (`record`), what it asks of the
task's frame (`check_frame`) and `build()`. Built side: `Sensor`. A sensor is stateful (a DVS
keeps a per-pixel reference). `reset(frame, rng)` starts it on the task's first frame;
`events(frame, t0_s, t1_s)` gives the events of the interval that ends with `frame`, stamped
inside [t0_s, t1_s]. `rng` is the sensor's own generator (seeded from the run's seed) for
sensors with noise; deterministic sensors ignore it.
"""

from __future__ import annotations

import abc
import dataclasses
from collections.abc import Iterator
from typing import ClassVar, Literal

import numpy as np

from spore_kit.errors import Violation
from spore_kit.registry import contract

__all__ = ["Events", "NO_EVENTS", "SensorConfig", "Sensor", "Gives"]

Gives = Literal["events", "observation"]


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


@contract("sensor")
class SensorConfig(abc.ABC):
    """A sensor's configuration (see the module docstring): what others ask of it, declared."""

    gives: ClassVar[Gives] = "events"  # what its built sensor's events() returns (the encoder must read it)
    record: ClassVar[bool] = False  # the run writes its events to events/ (a field where a sensor can)

    def check_frame(self, shape: tuple[int, int]) -> Iterator[Violation]:
        """Violations of the task's frame (height, width) for this sensor (checked before anything runs)."""
        return iter(())

    @abc.abstractmethod
    def build(self) -> "Sensor":
        """The sensor, ready for `reset`."""


class Sensor(abc.ABC):
    """A built sensor (what a sensor schema's `build()` returns)."""

    @abc.abstractmethod
    def reset(self, frame: np.ndarray, rng: np.random.Generator | None = None) -> None:
        """Start on the task's first frame (it gives no events)."""

    @abc.abstractmethod
    def events(self, frame: np.ndarray, t0_s: float, t1_s: float) -> Events:
        """The events of the interval [t0_s, t1_s] that ends with `frame`."""
