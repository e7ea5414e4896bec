"""Reaching encoder (paper Sec. 3.1.1): one neuron per pixel plus one per row and per column.

Neuron layout for a W x H sensor: pixel (x, y) -> y*W + x; row y -> W*H + y; column x ->
W*H + H + x (16 x 16 + 2 x 16 = 288 for the paper). ON and OFF events are merged. Every event
is one spike of its pixel neuron, its row neuron and its column neuron, at the network step of
its time stamp.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from spore_kit.encoders.base import Encoder, EncoderConfig
from spore_kit.registry import register
from spore_kit.schema import Schema

__all__ = ["PixelAxis", "PixelAxisEncoder"]


@register("encoder", "pixel_axis")
@dataclasses.dataclass(frozen=True)
class PixelAxis(Schema, EncoderConfig):
    """Pixel neurons plus axis-feature neurons; no parameters beyond the sensor's shape."""

    def build(self, frame_shape: tuple[int, int]) -> "PixelAxisEncoder":
        return PixelAxisEncoder(*frame_shape)


class PixelAxisEncoder(Encoder):
    """Events -> spike counts of pixel, row and column neurons."""

    def __init__(self, height: int, width: int):
        self.shape = (height, width)
        self.n_neurons = width * height + height + width
        self.pixel_neurons = np.arange(width * height)  # the visual inputs the exploration neuron sees
        y, x = np.divmod(np.arange(width * height), width)
        pixel, row, column = y * width + x, width * height + y, width * height + height + x
        self.neurons_of_pixel = np.stack([pixel, row, column], axis=1).astype(np.int32)
