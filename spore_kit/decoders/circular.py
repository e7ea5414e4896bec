"""Reaching decoder (paper Eq. 9): motor neurons on a circle push the ball their way.

v = gain * sum_k a_k (cos beta_k, sin beta_k), beta_k = 2 k pi / N for neuron k = 1..N, where
a_k is the neuron's activity low-pass filtered with tau (Hz). v is in m/s.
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
from spore_kit.schema import Schema, nonnegative, positive

__all__ = ["Circular", "CircularDecoder", "directions"]


def directions(n_motor: int) -> np.ndarray:
    """Unit vectors (2, N) of the motor neurons: beta_k = 2 k pi / N for k = 1..N."""
    beta = 2 * np.pi * np.arange(1, n_motor + 1) / n_motor
    return np.stack([np.cos(beta), np.sin(beta)])


@register("decoder", "circular")
@dataclasses.dataclass(frozen=True)
class Circular(Schema, DecoderConfig):
    """Configuration of the circular velocity decoder."""

    action: ClassVar[str] = "velocity_xy"

    tau_ms: float = 100.0  # low-pass time constant of the motor activities
    gain: float = 1.6  # m/s of velocity per Hz of activity (see conf/decoder/circular.yaml)

    def check(self) -> Iterator[Violation]:
        yield from positive(self, "tau_ms")
        yield from nonnegative(self, "gain")

    def build(self, n_motor: int, dt_s: float, steps: int) -> "CircularDecoder":
        return CircularDecoder(self, n_motor, dt_s, steps)


class CircularDecoder(Decoder):
    """Motor spikes of one control interval -> planar velocity (m/s)."""

    def __init__(self, cfg: Circular, n_motor: int, dt_s: float, steps: int):
        self.cfg = cfg
        self.activity = Activity(n_motor, cfg.tau_ms * 1e-3, dt_s, steps)
        self.directions = directions(n_motor)

    def motors_for(self, action: np.ndarray) -> np.ndarray:
        """How much each motor neuron serves velocity direction `action`: max(0, cos) of the
        angle between its direction and the action's (for hand-set policies)."""
        norm = float(np.hypot(*action[:2]))
        return np.maximum(0.0, self.directions.T @ np.asarray(action[:2]) / norm) if norm > 0 else np.zeros(self.directions.shape[1])

    def decode(self, spikes: np.ndarray) -> np.ndarray:
        """Spikes (steps, n_motor) of the last interval -> velocity (vx, vy)."""
        return self.cfg.gain * self.directions @ self.activity.update(spikes)
