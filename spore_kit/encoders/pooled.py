"""Lane-following encoder (paper Sec. 3.1.2): one neuron per window x window block of pixels.

For a 128 x 32 sensor and 8 x 8 windows: 16 x 4 = 64 neurons, neuron (row//8)*16 + col//8.
Every event in a block (ON or OFF) is one spike of its neuron at its time stamp, so the rate
follows the block's event count.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator

import numpy as np

from spore_kit.encoders.base import Encoder, EncoderConfig
from spore_kit.errors import Violation
from spore_kit.registry import register
from spore_kit.schema import Schema, positive

__all__ = ["Pooled", "PooledEncoder"]


@register("encoder", "pooled")
@dataclasses.dataclass(frozen=True)
class Pooled(Schema, EncoderConfig):
    """Square pooling windows (pixels)."""

    window: int = 8  # pixels per side of a square pooling window: one input neuron per window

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


class PooledEncoder(Encoder):
    """Events -> spike counts of block neurons."""

    def __init__(self, frame_shape: tuple[int, int], window: int):
        (height, width), cols = frame_shape, frame_shape[1] // window
        self.shape, self.n_neurons = frame_shape, (height // window) * cols
        y, x = np.divmod(np.arange(height * width), width)
        self.neurons_of_pixel = ((y // window) * cols + x // window).astype(np.int32)[:, None]
