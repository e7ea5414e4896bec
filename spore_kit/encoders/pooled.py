"""Lane-following encoder (paper Sec. 3.1.2): one neuron per window x window block of pixels.

For a 128 x 32 sensor and 8 x 8 windows: 16 x 4 = 64 neurons, neuron (row//8)*16 + col//8.
Every event in a block (ON or OFF) is one spike of its neuron at its time stamp, so the rate
follows the block's event count.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator

import numpy as np

from spore_kit.encoders.base import add_spikes, event_steps
from spore_kit.errors import Violation
from spore_kit.registry import register
from spore_kit.schema import Schema, positive
from spore_kit.sensors.base import Events

__all__ = ["Pooled", "PooledEncoder"]


@register("encoder", "pooled")
@dataclasses.dataclass(frozen=True)
class Pooled(Schema):
    """Square pooling windows (pixels)."""

    window: int = 8

    def check(self) -> Iterator[Violation]:
        yield from positive(self, "window")

    def check_frame(self, frame_shape: tuple[int, int]) -> Iterator[Violation]:
        """The sensor's resolution must be divisible by the window."""
        if any(n % self.window for n in frame_shape):
            yield Violation("encoder.window", self.window, f"must divide the sensor resolution {frame_shape[1]}x{frame_shape[0]}")

    def build(self, frame_shape: tuple[int, int]) -> "PooledEncoder":
        bad = list(self.check_frame(frame_shape))
        if bad:
            raise ValueError(str(bad[0]))
        return PooledEncoder(frame_shape, self.window)


class PooledEncoder:
    """Events -> spike counts of block neurons."""

    def __init__(self, frame_shape: tuple[int, int], window: int):
        self.window = window
        self.rows, self.cols = frame_shape[0] // window, frame_shape[1] // window
        self.n_neurons = self.rows * self.cols

    def regions(self) -> np.ndarray:
        """(n_neurons, height, width) bool: the block of pixels each neuron pools."""
        win = self.window
        out = np.zeros((self.n_neurons, self.rows * win, self.cols * win), bool)
        for n in range(self.n_neurons):
            r, c = divmod(n, self.cols)
            out[n, r * win : (r + 1) * win, c * win : (c + 1) * win] = True
        return out

    def encode(self, events: Events, t0_s: float, dt_s: float, counts: np.ndarray) -> None:
        """Overwrite `counts` (steps, n_neurons) with the spikes of `events`."""
        counts[:] = 0
        if len(events) == 0:
            return
        neuron = (events.y.astype(np.int64) // self.window) * self.cols + events.x // self.window
        add_spikes(counts, event_steps(events, t0_s, dt_s, counts.shape[0]), neuron)
