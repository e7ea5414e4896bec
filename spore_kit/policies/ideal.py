"""The hand-set reference policy: every input neuron drives the motors of the right action.

theta[pre, post] = theta_on * m + theta_off * (1 - m), with m = decoder.motors_for(action) in
[0, 1] per motor and `action = task.desired_action(region)` the action a person would take
on seeing events in the pixels `region` of input neuron `pre` (reaching: move towards the
centre; lane following: steer back to the lane). All parallel synapses of a pair are equal;
theta_off = theta_min (-2) gives w = 0.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator
from typing import ClassVar

import numpy as np

from spore_kit.errors import Violation
from spore_kit.policies.base import Policy, PolicyContext
from spore_kit.registry import name_of, register
from spore_kit.schema import finite

__all__ = ["Ideal"]


@register("policy", "ideal")
@dataclasses.dataclass(frozen=True)
class Ideal(Policy):
    """theta of the wired (theta_on) and unwired (theta_off) pairs; w = exp(theta - 3)."""

    learns: ClassVar[bool] = False

    theta_on: float = 3.0  # w = 1 per synapse
    theta_off: float = -2.0  # w = 0 (theta < 0 retracts)

    def check(self) -> Iterator[Violation]:
        yield from finite(self, "theta_on", "theta_off")

    def check_task(self, task) -> Iterator[Violation]:
        if not task.hand_wired:
            yield Violation("policy", "ideal", f"needs a task with a hand-wired map; task={name_of('task', task)} has none")

    def theta(self, context: PolicyContext) -> np.ndarray:
        regions = context.encoder.regions()
        drive = np.stack([context.decoder.motors_for(context.task.desired_action(r)) for r in regions])
        pair = self.theta_on * drive + self.theta_off * (1 - drive)  # (n_input, n_motor)
        return np.repeat(pair.reshape(-1, 1), context.n_parallel, axis=1)
