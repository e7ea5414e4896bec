"""The contract of a policy: the initial theta of every plastic synapse, and whether it learns.

A policy is a config group (`policy=learn|random|ideal|file`). `learns = False` freezes the
synapses (the experiment runs the rule with beta = 0, so theta, and thus w, never change: no
drift, no prior, no sampling noise), which gives the reference policies of calibration.
`theta(context)` returns theta per synapse as an (n_pairs, n_parallel) array, pairs ordered
pre-major (pair = pre*n_motor + post), or None for the network's own seeded random draw.
An agent policy (`agent = True`, e.g. `policy=ppo`) is a learner of its own: it replaces the
network and trains on the task's gymnasium environment (`spore_kit.agent_run`), with the same
metrics table.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator
from typing import ClassVar

import numpy as np

from spore_kit.errors import Violation
from spore_kit.registry import contract
from spore_kit.schema import Schema

__all__ = ["Policy", "PolicyContext"]


@dataclasses.dataclass(frozen=True)
class PolicyContext:
    """What a policy may look at: the built task, encoder and decoder, and the network's config."""

    task: object  # tasks.base.Task, built
    encoder: object  # built encoder (`regions()`: the pixels each input neuron covers)
    decoder: object  # built decoder (`motors_for(action)`: the motor pattern of an action)
    network: object  # network.FeedforwardNetwork

    @property
    def n_input(self) -> int:
        return self.encoder.n_neurons

    @property
    def n_motor(self) -> int:
        return self.network.n_motor

    @property
    def n_parallel(self) -> int:
        """Synapses per pair."""
        return self.network.synapses_per_pair

    @property
    def n_pairs(self) -> int:
        return self.n_input * self.n_motor


@dataclasses.dataclass(frozen=True)
@contract("policy")
class Policy(Schema):
    """Base of the policy schemas."""

    learns: ClassVar[bool] = True
    agent: ClassVar[bool] = False  # True: `train(env, steps, seed, on_step)` runs instead of the network

    def check_task(self, task) -> Iterator[Violation]:
        """Violations of the task config `task` for this policy (checked before anything runs)."""
        return iter(())

    def theta(self, context: PolicyContext) -> np.ndarray | None:
        """theta (n_pairs, n_parallel), or None: the network's seeded N(mean, std) draw."""
        return None
