"""Population code of a state vector (the SNN-RL literature's Gaussian receptive fields).

Each of the D observation dimensions drives `fields` input neurons with centres mu_j evenly
spaced over [low, high] and width sigma = width * (high - low)/(fields - 1). A value v (clipped
to [low, high], so that the edge fields keep firing beyond the range) gives neuron j the rate
r_j = max_rate_hz * exp(-(v - mu_j)^2 / (2 sigma^2)), held for the control interval; each
network step draws Poisson(r_j * dt) spikes from the encoder's own generator. It reads the
`Sample`s of `sensor=observation`.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator
from typing import ClassVar

import numpy as np

from spore_kit.encoders.base import Encoder, EncoderConfig
from spore_kit.errors import Violation
from spore_kit.registry import register
from spore_kit.schema import Schema, positive
from spore_kit.sensors.observation import Sample

__all__ = ["Population", "PopulationEncoder"]


@register("encoder", "population")
@dataclasses.dataclass(frozen=True)
class Population(Schema, EncoderConfig):
    """Receptive fields per observation dimension."""

    reads: ClassVar[str] = "observation"  # the sensor output it takes (sensor=observation)

    fields: int = 10  # input neurons per observation dimension
    low: list[float] = dataclasses.field(default_factory=lambda: [-1.0])  # lower end of each dimension's range (one value: every dimension)
    high: list[float] = dataclasses.field(default_factory=lambda: [1.0])  # upper end of each dimension's range (one value: every dimension)
    width: float = 1.0  # sigma of a field, in spacings between neighbouring centres
    max_rate_hz: float = 100.0  # Hz, a neuron's rate when the value sits at its centre

    def check(self) -> Iterator[Violation]:
        if self.fields < 2:
            yield Violation("fields", self.fields, "must be >= 2 (centres span [low, high])")
        yield from positive(self, "width", "max_rate_hz")
        for key in ("low", "high"):
            if not getattr(self, key):
                yield Violation(key, getattr(self, key), "must hold one value or one per observation dimension")
        if self.low and self.high and len(self.low) == len(self.high):
            if not all(lo < hi for lo, hi in zip(self.low, self.high)):
                yield Violation("low", self.low, f"must be below high={self.high}, dimension by dimension")

    def check_frame(self, frame_shape: tuple[int, int]) -> Iterator[Violation]:
        """One row of D values; low and high give one value or D."""
        if frame_shape[0] != 1:
            yield Violation("encoder", "population", f"codes a 1 x D observation, the task's frame is {frame_shape}")
            return
        bad = [Violation(f"encoder.{key}", getattr(self, key), f"must hold 1 or {frame_shape[1]} values (the observation's dimensions)")
               for key in ("low", "high") if len(getattr(self, key)) not in (1, frame_shape[1])]  # fmt: skip
        if bad:
            yield from bad
            return
        low, high = self._bounds(frame_shape[1])
        if not np.all(low < high):
            yield Violation("encoder.low", self.low, f"must be below encoder.high={self.high}, dimension by dimension")

    def _bounds(self, dims: int) -> tuple[np.ndarray, np.ndarray]:
        return np.broadcast_to(np.asarray(self.low, float), dims), np.broadcast_to(np.asarray(self.high, float), dims)

    def build(self, frame_shape: tuple[int, int]) -> "PopulationEncoder":
        return PopulationEncoder(self, frame_shape[1])


class PopulationEncoder(Encoder):
    """Neuron d*fields + j codes dimension d around centre j."""

    def __init__(self, cfg: Population, dims: int):
        low, high = cfg._bounds(dims)
        self.shape, self.n_neurons, self.max_rate = (1, dims), dims * cfg.fields, cfg.max_rate_hz
        self.low, self.high = low.copy(), high.copy()
        self.centres = low[:, None] + (high - low)[:, None] * np.linspace(0.0, 1.0, cfg.fields)[None, :]
        self.sigma = cfg.width * (high - low) / (cfg.fields - 1)
        self.neurons_of_pixel = np.arange(self.n_neurons, dtype=np.int32).reshape(dims, cfg.fields)

    def rates(self, values: np.ndarray) -> np.ndarray:
        """r (n_neurons,) in Hz for an observation of D values."""
        v = np.clip(np.asarray(values, float), self.low, self.high)
        return (self.max_rate * np.exp(-0.5 * ((v[:, None] - self.centres) / self.sigma[:, None]) ** 2)).reshape(-1)

    def encode(self, events: Sample, t0_s: float, dt_s: float, counts: np.ndarray) -> None:
        """Poisson spikes of the sample's rates in every step of the interval."""
        if self.rng is None:
            raise RuntimeError("PopulationEncoder.encode called before reset(rng)")
        counts[:] = self.rng.poisson(self.rates(events.values) * dt_s, size=counts.shape)
