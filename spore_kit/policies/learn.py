"""The default: the network's seeded random initial theta, learning with the synapse rule."""

from __future__ import annotations

import dataclasses

from spore_kit.policies.base import Policy
from spore_kit.registry import register

__all__ = ["Learn"]


@register("policy", "learn")
@dataclasses.dataclass(frozen=True)
class Learn(Policy):
    """Learning on, from the initial distribution of `network` (theta_init_*)."""
