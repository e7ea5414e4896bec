"""A sensor: an event camera that loses each event with probability 1 - keep."""

import dataclasses

import numpy as np

from spore_kit.registry import register
from spore_kit.sensors.base import Events, Sensor
from spore_kit.sensors.dvs import DVS


@register("sensor", "dropout_dvs")
@dataclasses.dataclass(frozen=True)
class DropoutDVS(DVS):
    keep: float = 0.5  # probability that an event reaches the encoder

    def build(self) -> Sensor:
        return Dropout(super().build(), self.keep)


class Dropout(Sensor):
    def __init__(self, camera: Sensor, keep: float):
        self.camera, self.keep, self.rng = camera, keep, None

    def reset(self, frame: np.ndarray, rng: np.random.Generator | None = None) -> None:
        self.camera.reset(frame, rng)
        self.rng = rng  # the sensor's own generator, seeded from the run's seed

    def events(self, frame: np.ndarray, t0_s: float, t1_s: float) -> Events:
        e = self.camera.events(frame, t0_s, t1_s)
        kept = self.rng.random(len(e)) < self.keep
        return Events(e.x[kept], e.y[kept], e.polarity[kept], e.t_s[kept])
