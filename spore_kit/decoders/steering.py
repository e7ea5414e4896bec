"""Lane-following decoder (paper Sec. 3.1.2): two populations pull the steering their way.

a_L = sum of the first N/2 motor activities, a_R = sum of the others (Hz, low-pass tau). The
paper writes r = (a_L - a_R)/(a_L + a_R) but gives decision boundaries r = {-10, -2.5, 2.5, 10},
which a normalised ratio in [-1, 1] never reaches, and also calls the command "the difference
of activity between these two populations". Default `mode=difference`: r = a_L - a_R (Hz)
with those boundaries; `mode=ratio` uses the normalised ratio with `ratio_boundaries`.
r is discretised into `commands_deg` (five, from below the first boundary to above the
last); a positive angle turns left, so the first population steers left.
"""

from __future__ import annotations

import bisect
import dataclasses
from collections.abc import Iterator
from typing import ClassVar, Literal

import numpy as np

from spore_kit.decoders.activity import Activity
from spore_kit.decoders.base import Decoder, DecoderConfig
from spore_kit.errors import Violation
from spore_kit.registry import register
from spore_kit.schema import Schema, positive

__all__ = ["Steering", "SteeringDecoder"]



@register("decoder", "steering")
@dataclasses.dataclass(frozen=True)
class Steering(Schema, DecoderConfig):
    """Configuration of the steering decoder."""

    action: ClassVar[str] = "steering_deg"

    tau_ms: float = 100.0  # ms, low-pass time constant of the motor activities a_L, a_R
    mode: Literal["difference", "ratio"] = "difference"  # r = a_L - a_R (Hz), or the ratio (a_L - a_R)/(a_L + a_R)
    boundaries: list[float] = dataclasses.field(default_factory=lambda: [-10.0, -2.5, 2.5, 10.0])  # Hz, decision boundaries of r (difference mode; the paper's)
    ratio_boundaries: list[float] = dataclasses.field(default_factory=lambda: [-0.5, -0.1, 0.1, 0.5])  # decision boundaries of r in ratio mode
    commands_deg: list[float] = dataclasses.field(default_factory=lambda: [-30.0, -15.0, 0.0, 15.0, 30.0])  # degrees, steering per interval of r (positive: left)

    def check(self) -> Iterator[Violation]:
        yield from positive(self, "tau_ms")
        for key in ("boundaries", "ratio_boundaries"):
            b = list(getattr(self, key))
            if len(b) != len(self.commands_deg) - 1 or b != sorted(b):
                yield Violation(key, b, f"must be {len(self.commands_deg) - 1} increasing values (one fewer than commands_deg)")

    def check_motors(self, n_motor: int) -> Iterator[Violation]:
        if n_motor < 2 or n_motor % 2:
            yield Violation("network.n_motor", n_motor, "must be even: the first half steers left, the second right")

    def build(self, n_motor: int, dt_s: float, steps: int) -> "SteeringDecoder":
        return SteeringDecoder(self, n_motor, dt_s, steps)


class SteeringDecoder(Decoder):
    """Motor spikes of one control interval -> steering angle (deg)."""

    def __init__(self, cfg: Steering, n_motor: int, dt_s: float, steps: int):
        self.cfg, self.half = cfg, n_motor // 2
        self.activity = Activity(n_motor, cfg.tau_ms * 1e-3, dt_s, steps)
        # plain lists: bisect on 4 floats costs a tenth of numpy's searchsorted, every control step
        self.bounds = [float(b) for b in (cfg.boundaries if cfg.mode == "difference" else cfg.ratio_boundaries)]
        self.commands = [float(c) for c in cfg.commands_deg]

    def signal(self, a: np.ndarray) -> float:
        """The decision variable r from the activities a."""
        left, right = a[: self.half].sum(), a[self.half :].sum()
        if self.cfg.mode == "difference":
            return float(left - right)
        return float((left - right) / (left + right)) if left + right > 0 else 0.0

    def command(self, r: float) -> float:
        """The steering angle (deg) of decision value r; a boundary value takes the upper class."""
        return self.commands[bisect.bisect_right(self.bounds, r)]

    def motors_for(self, action: np.ndarray) -> np.ndarray:
        """How much each motor neuron serves steering angle `action[0]` (deg, + left): the left
        population |angle|/max for a left turn, the right one for a right turn."""
        angle, top = float(np.asarray(action).reshape(-1)[0]), max(abs(c) for c in self.commands) or 1.0
        m = np.zeros(self.activity.a.size)
        m[: self.half] = np.clip(angle / top, 0, 1)
        m[self.half :] = np.clip(-angle / top, 0, 1)
        return m

    def decode(self, spikes: np.ndarray) -> np.ndarray:
        return np.array([self.command(self.signal(self.activity.update(spikes)))])
