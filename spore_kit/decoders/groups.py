"""Readout by groups (the SPORE showcases): motor neuron i belongs to group i mod n_groups.

The action is each group's spike count in the control interval; the task turns counts into
rates over its own window (the pattern-matching task: 0.5 s, as the showcase's readout).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator
from typing import ClassVar

import numpy as np

from spore_kit.decoders.base import Decoder, DecoderConfig
from spore_kit.errors import Violation
from spore_kit.registry import register
from spore_kit.schema import Schema, positive

__all__ = ["Groups", "GroupsDecoder"]


@register("decoder", "groups")
@dataclasses.dataclass(frozen=True)
class Groups(Schema, DecoderConfig):
    """Number of readout groups."""

    action: ClassVar[str] = "group_counts"

    n_groups: int = 2  # readout groups: motor neuron i belongs to group i mod n_groups

    def check(self) -> Iterator[Violation]:
        yield from positive(self, "n_groups")

    def check_motors(self, n_motor: int) -> Iterator[Violation]:
        if n_motor < self.n_groups:
            yield Violation("network.n_motor", n_motor, f"must be at least decoder.n_groups={self.n_groups}")

    def check_task(self, task) -> Iterator[Violation]:
        classes = getattr(task, "n_classes", None)  # the labels or patterns the task's reward tells apart
        if classes is not None and classes > self.n_groups:
            yield Violation("decoder.n_groups", self.n_groups, f"must be at least the task's {classes} classes")

    def build(self, n_motor: int, dt_s: float, steps: int) -> "GroupsDecoder":
        return GroupsDecoder(self.n_groups, n_motor)


class GroupsDecoder(Decoder):
    """Motor spikes of one interval (steps, n_motor) -> spike counts per group."""

    def __init__(self, n_groups: int, n_motor: int):
        self.n_groups, self.group = n_groups, np.arange(n_motor) % n_groups

    def decode(self, spikes: np.ndarray) -> np.ndarray:
        return np.bincount(self.group, weights=np.asarray(spikes).sum(axis=0), minlength=self.n_groups)

    def motors_for(self, action: np.ndarray) -> np.ndarray:
        """How much each motor neuron serves `action` (a share per group, in [0, 1])."""
        return np.clip(np.asarray(action, float)[self.group], 0.0, 1.0)
