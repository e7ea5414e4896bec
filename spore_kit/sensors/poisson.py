"""Poisson spike source: a frame of rates (Hz per pixel) -> independent Poisson events.

For tasks that present firing-rate patterns rather than images (`task=pattern_matching`, the
SPORE module's showcase: its control node draws Poisson counts of the current rates each
cycle and spreads them uniformly over the cycle). Pixel (x, y) emits Poisson(rate*T) events
per interval of length T, at times uniform in [t0, t1), polarity +1.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from spore_kit.registry import register
from spore_kit.schema import Schema
from spore_kit.sensors.base import Events, Sensor, SensorConfig

__all__ = ["Poisson", "PoissonSource"]


@register("sensor", "poisson")
@dataclasses.dataclass(frozen=True)
class Poisson(Schema, SensorConfig):
    """No parameters: the task's frame holds the rates (Hz)."""

    def build(self) -> "PoissonSource":
        return PoissonSource()


class PoissonSource(Sensor):
    """Draws the events of each interval from the run's sensor generator."""

    def __init__(self):
        self.rng: np.random.Generator | None = None

    def reset(self, frame: np.ndarray, rng: np.random.Generator | None = None) -> None:
        if rng is None:
            raise ValueError("the Poisson sensor needs a random generator at reset")
        self.rng = rng

    def events(self, frame: np.ndarray, t0_s: float, t1_s: float) -> Events:
        if self.rng is None:
            raise RuntimeError("PoissonSource.events called before reset(frame, rng)")
        rates = np.asarray(frame, np.float64)
        if np.any(rates < 0) or not np.all(np.isfinite(rates)):
            raise ValueError("the Poisson sensor's frame must hold finite rates >= 0 (Hz)")
        counts = self.rng.poisson(rates.reshape(-1) * (t1_s - t0_s))
        pixels = np.repeat(np.arange(counts.size), counts)
        y, x = np.divmod(pixels, rates.shape[1])
        t_s = t0_s + self.rng.random(pixels.size) * (t1_s - t0_s)
        return Events(x, y, np.ones(pixels.size, np.int8), t_s)
