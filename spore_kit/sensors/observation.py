"""The observation sensor: a task's state vector, read as it is (task=gym's vector route).

A task whose frame is its observation (1 x D floats) has nothing for a camera to see; this
sensor hands the observation at the end of each control interval to an encoder that codes
values into spikes (`encoder=population`). It gives no address events.
"""

from __future__ import annotations

import dataclasses
from typing import ClassVar

import numpy as np

from spore_kit.registry import register
from spore_kit.schema import Schema
from spore_kit.sensors.base import Sensor, SensorConfig

__all__ = ["Observation", "ObservationReader", "Sample"]


@dataclasses.dataclass(frozen=True)
class Sample:
    """The observation (D values) at the end of a control interval."""

    values: np.ndarray

    def __len__(self) -> int:
        return 0  # no address events (the metric `events` counts those)


@register("sensor", "observation")
@dataclasses.dataclass(frozen=True)
class Observation(Schema, SensorConfig):
    """No parameters: the task's frame holds its observation."""

    gives: ClassVar[str] = "observation"  # what its events() returns: Samples, not address events

    def build(self) -> "ObservationReader":
        return ObservationReader()


class ObservationReader(Sensor):
    """Passes the frame on as a `Sample`."""

    def reset(self, frame: np.ndarray, rng: np.random.Generator | None = None) -> None:
        """Stateless."""

    def events(self, frame: np.ndarray, t0_s: float, t1_s: float) -> Sample:
        return Sample(np.asarray(frame, np.float64).reshape(-1))
