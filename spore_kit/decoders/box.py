"""Continuous actions: a linear readout of opponent groups into [-1, 1] per dimension (task=gym).

Motor neuron i serves dimension (i // 2) mod n_dims, pushing up if i is even and down if odd.
With a_+ and a_- the mean low-pass rates (Hz) of a dimension's two groups, its action is
clip((a_+ - a_-) / scale_hz, -1, 1); the task maps [-1, 1] linearly onto its action box.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator
from typing import ClassVar

import numpy as np

from spore_kit.decoders.activity import Activity
from spore_kit.decoders.base import Decoder, DecoderConfig
from spore_kit.errors import Violation
from spore_kit.registry import register
from spore_kit.schema import Schema, positive

__all__ = ["Box", "BoxDecoder"]


@register("decoder", "box")
@dataclasses.dataclass(frozen=True)
class Box(Schema, DecoderConfig):
    """Configuration of the continuous-action decoder."""

    action: ClassVar[str] = "box"

    n_dims: int = 1  # dimensions of the task's Box action space
    tau_ms: float = 50.0  # ms, low-pass time constant of the motor rates
    scale_hz: float = 20.0  # Hz, rate difference a_+ - a_- of a full action (+1)

    def check(self) -> Iterator[Violation]:
        yield from positive(self, "n_dims", "tau_ms", "scale_hz")

    def check_motors(self, n_motor: int) -> Iterator[Violation]:
        if n_motor % (2 * self.n_dims):
            yield Violation("network.n_motor", n_motor, f"must be a multiple of 2*decoder.n_dims={2 * self.n_dims} (an up and a down group per dimension)")

    def check_task(self, task) -> Iterator[Violation]:
        if task.action_size != self.n_dims:
            yield Violation("decoder.n_dims", self.n_dims, f"must equal the task's {task.action_size} action dimensions")

    def build(self, n_motor: int, dt_s: float, steps: int) -> "BoxDecoder":
        return BoxDecoder(self, n_motor, dt_s, steps)


class BoxDecoder(Decoder):
    """Motor spikes of one control interval -> n_dims values in [-1, 1]."""

    def __init__(self, cfg: Box, n_motor: int, dt_s: float, steps: int):
        i = np.arange(n_motor)
        self.n_dims, self.scale = cfg.n_dims, cfg.scale_hz
        self.sign = np.where(i % 2 == 0, 1.0, -1.0) / (n_motor // (2 * cfg.n_dims))  # a group's mean, signed
        self.dim = (i // 2) % cfg.n_dims
        self.activity = Activity(n_motor, cfg.tau_ms * 1e-3, dt_s, steps)

    def decode(self, spikes: np.ndarray) -> np.ndarray:
        a = self.activity.update(spikes)
        return np.clip(np.bincount(self.dim, weights=self.sign * a, minlength=self.n_dims) / self.scale, -1.0, 1.0)
