"""The contract of the decoder group: motor spikes of one control interval -> the task's action.

A decoder's config (a `Schema` registered with `@register("decoder", name)`) subclasses
`DecoderConfig`: it names the kind of `action` it produces, which must equal the task's
(`tasks.base.TaskConfig.action`; checked before anything is built), and `build(n_motor, dt_s,
steps)` returns the decoder, whose `decode(spikes)` takes the interval's motor spikes
(steps, n_motor) and returns the action (a numpy array) the task holds for the next interval.

Action kinds so far: "velocity_xy" (vx, vy in m/s), "steering_deg" (one angle, positive turns
left), "group_counts" (spikes per readout group), "discrete" (an action index), "box" (values in
[-1, 1] per dimension). A decoder whose sizes must match the task's (`task.action_size`) says so
in `check_task`.
"""

from __future__ import annotations

import abc
from collections.abc import Iterator
from typing import ClassVar

import numpy as np

from spore_kit.errors import Violation
from spore_kit.registry import contract

__all__ = ["DecoderConfig", "Decoder"]


@contract("decoder")
class DecoderConfig(abc.ABC):
    """A decoder's configuration (see the module docstring)."""

    action: ClassVar[str]  # the kind of action it produces

    def check_motors(self, n_motor: int) -> Iterator[Violation]:
        """Violations of the network's `n_motor` for this decoder (checked before anything runs)."""
        return iter(())

    def check_task(self, task) -> Iterator[Violation]:
        """Violations of the task's configuration for this decoder (e.g. its number of actions)."""
        return iter(())

    @abc.abstractmethod
    def build(self, n_motor: int, dt_s: float, steps: int) -> "Decoder":
        """The decoder for `n_motor` neurons, network step `dt_s`, `steps` steps per interval."""


class Decoder(abc.ABC):
    """A built decoder (what a decoder schema's `build()` returns). A decoder that serves
    `policy=ideal` also maps an action to how much each motor neuron serves it, `motors_for`."""

    @abc.abstractmethod
    def decode(self, spikes: np.ndarray) -> np.ndarray:
        """The action of the interval's motor spikes (steps, n_motor)."""
