"""Reaching encoder (paper Sec. 3.1.1): one neuron per pixel plus one per row and per column.

Neuron layout for a W x H sensor: pixel (x, y) -> y*W + x; row y -> W*H + y; column x ->
W*H + H + x (16 x 16 + 2 x 16 = 288 for the paper). ON and OFF events are merged. Every event
is one spike of its pixel neuron, its row neuron and its column neuron, at the network step of
its time stamp.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from spore_kit.encoders.base import add_spikes, event_steps
from spore_kit.registry import register
from spore_kit.schema import Schema
from spore_kit.sensors.base import Events

__all__ = ["PixelAxis", "PixelAxisEncoder"]


@register("encoder", "pixel_axis")
@dataclasses.dataclass(frozen=True)
class PixelAxis(Schema):
    """Pixel neurons plus axis-feature neurons; no parameters beyond the sensor's shape."""

    def build(self, frame_shape: tuple[int, int]) -> "PixelAxisEncoder":
        return PixelAxisEncoder(*frame_shape)


class PixelAxisEncoder:
    """Events -> spike counts of pixel, row and column neurons."""

    def __init__(self, height: int, width: int):
        self.height, self.width = height, width
        self.n_neurons = width * height + height + width
        self.pixel_neurons = np.arange(width * height)

    def regions(self) -> np.ndarray:
        """(n_neurons, height, width) bool: the pixels whose events each neuron fires for."""
        h, w = self.height, self.width
        out = np.zeros((self.n_neurons, h, w), bool)
        out[np.arange(h * w), np.arange(h * w) // w, np.arange(h * w) % w] = True
        out[h * w + np.arange(h), np.arange(h), :] = True
        out[h * w + h + np.arange(w), :, np.arange(w)] = True
        return out

    def encode(self, events: Events, t0_s: float, dt_s: float, counts: np.ndarray) -> None:
        """Overwrite `counts` (steps, n_neurons) with the spikes of `events`."""
        counts[:] = 0
        if len(events) == 0:
            return
        step = event_steps(events, t0_s, dt_s, counts.shape[0])
        w, h = self.width, self.height
        y, x = events.y.astype(np.int64), events.x.astype(np.int64)
        add_spikes(counts, np.tile(step, 3), np.concatenate([y * w + x, w * h + y, w * h + h + x]))
