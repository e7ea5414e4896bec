"""Discrete actions: the readout group with the highest filtered rate wins (task=gym).

Motor neuron i belongs to group i mod n_actions; each group's activity is the mean of its
neurons' low-pass rates (`activity.Activity`, time constant tau_ms), and the action is the
index of the largest (the lowest index on a tie, e.g. before any spike).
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

__all__ = ["Argmax", "ArgmaxDecoder"]


@register("decoder", "argmax")
@dataclasses.dataclass(frozen=True)
class Argmax(Schema, DecoderConfig):
    """Configuration of the discrete-action decoder."""

    action: ClassVar[str] = "discrete"

    n_actions: int = 2  # actions of the task's Discrete space, one readout group each
    tau_ms: float = 20.0  # ms, low-pass time constant of the motor rates

    def check(self) -> Iterator[Violation]:
        yield from positive(self, "n_actions", "tau_ms")

    def check_motors(self, n_motor: int) -> Iterator[Violation]:
        if n_motor % self.n_actions:
            yield Violation("network.n_motor", n_motor, f"must be a multiple of decoder.n_actions={self.n_actions} (equal groups)")

    def check_task(self, task) -> Iterator[Violation]:
        if task.action_size != self.n_actions:
            yield Violation("decoder.n_actions", self.n_actions, f"must equal the task's {task.action_size} actions")

    def build(self, n_motor: int, dt_s: float, steps: int) -> "ArgmaxDecoder":
        return ArgmaxDecoder(self, n_motor, dt_s, steps)


class ArgmaxDecoder(Decoder):
    """Motor spikes of one control interval -> the index of the leading group."""

    def __init__(self, cfg: Argmax, n_motor: int, dt_s: float, steps: int):
        self.n_actions, self.group = cfg.n_actions, np.arange(n_motor) % cfg.n_actions
        self.activity = Activity(n_motor, cfg.tau_ms * 1e-3, dt_s, steps)
        self.size = np.bincount(self.group, minlength=cfg.n_actions)

    def group_rates(self, a: np.ndarray) -> np.ndarray:
        """Mean rate of each group (Hz)."""
        return np.bincount(self.group, weights=a, minlength=self.n_actions) / self.size

    def decode(self, spikes: np.ndarray) -> np.ndarray:
        return np.array([int(np.argmax(self.group_rates(self.activity.update(spikes))))])
