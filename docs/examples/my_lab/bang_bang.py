"""A decoder: steer fully left or right, by which half of the motor neurons spiked more in the
control interval (straight on a tie)."""

import dataclasses
from collections.abc import Iterator
from typing import ClassVar

import numpy as np

from spore_kit.decoders.base import Decoder, DecoderConfig
from spore_kit.errors import Violation
from spore_kit.registry import register
from spore_kit.schema import Schema


@register("decoder", "bang_bang")
@dataclasses.dataclass(frozen=True)
class BangBang(Schema, DecoderConfig):
    action: ClassVar[str] = "steering_deg"  # the tasks it drives: lane following

    angle_deg: float = 30.0  # degrees of a full turn (positive: left)

    def check_motors(self, n_motor: int) -> Iterator[Violation]:
        if n_motor % 2:
            yield Violation("network.n_motor", n_motor, "must be even: the first half steers left")

    def build(self, n_motor: int, dt_s: float, steps: int) -> Decoder:
        return BangBangDecoder(n_motor // 2, self.angle_deg)


class BangBangDecoder(Decoder):
    def __init__(self, half: int, angle_deg: float):
        self.half, self.angle_deg = half, angle_deg

    def decode(self, spikes: np.ndarray) -> np.ndarray:
        left, right = spikes[:, : self.half].sum(), spikes[:, self.half :].sum()
        return np.array([self.angle_deg * float(np.sign(left - right))])
