"""A rule: fixed synapses at a fraction of SPORE's weights."""

import dataclasses

from spore_kit.registry import register
from spore_kit.rules.static import StaticRule


@register("synapse", "scaled_static")
@dataclasses.dataclass(frozen=True)
class ScaledStatic(StaticRule):
    w0: float = 0.25  # weight scale: a quarter of SPORE's
