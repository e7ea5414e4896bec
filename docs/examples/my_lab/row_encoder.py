"""An encoder: one input neuron per band of image rows; every event in a band is one spike of
its neuron (lane following's rows are distances ahead of the car)."""

import dataclasses

import numpy as np

from spore_kit.encoders.base import Encoder, EncoderConfig
from spore_kit.registry import register
from spore_kit.schema import Schema


@register("encoder", "rows")
@dataclasses.dataclass(frozen=True)
class Rows(Schema, EncoderConfig):
    band: int = 4  # image rows per input neuron

    def build(self, frame_shape: tuple[int, int]) -> Encoder:
        return RowEncoder(frame_shape, self.band)


class RowEncoder(Encoder):
    def __init__(self, shape: tuple[int, int], band: int):
        height, width = shape
        self.shape, self.n_neurons = shape, -(-height // band)
        rows = np.repeat(np.arange(height), width)  # the row of each pixel, row-major
        self.neurons_of_pixel = (rows // band).astype(np.int32)[:, None]  # one neuron per pixel
