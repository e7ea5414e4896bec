"""The random reference policy: the seeded initial weights of a learning run, frozen."""

from __future__ import annotations

import dataclasses
from typing import ClassVar

from spore_kit.policies.base import Policy
from spore_kit.registry import register

__all__ = ["Random"]


@register("policy", "random")
@dataclasses.dataclass(frozen=True)
class Random(Policy):
    """The same theta as `policy=learn` with the same seed draws at t = 0, never updated."""

    learns: ClassVar[bool] = False
