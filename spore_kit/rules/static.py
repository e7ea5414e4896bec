"""No plasticity: the weights a theta gives under SPORE's map (Eq. 8), fixed for the whole run.

What the frozen reference policies need without SPORE's machinery: no traces, no reward
accumulators, no noise, so the network costs only the transmission. theta comes from the
network's initial distribution or a policy, as for SPORE, and w_s = w0*exp(theta_s - theta0)
where theta_s >= 0, else 0. Since the network sets theta after building the synapses, w and W
are recomputed from the constant theta every `update_ms` (cheap: once per pair and synapse);
the first recomputation is at t = 0, before any spike.

`policy=random synapse=spore` (beta = 0) and `synapse=static` give the same weights, but not
the same run: SPORE's noise generator is seeded from Brian2's stream, shifting the neurons'
random numbers.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator

from brian2 import NeuronGroup, Synapses, ms

from spore_kit.errors import Violation
from spore_kit.registry import register
from spore_kit.rules.base import Rule, plastic_synapses, summed_weight
from spore_kit.rules.spore import WEIGHT_NAMESPACE, weight_constants, weight_of
from spore_kit.schema import Schema, finite, positive

__all__ = ["StaticRule"]


@register("synapse", "static")
@dataclasses.dataclass(frozen=True)
class StaticRule(Schema, Rule):
    """Fixed synapses; theta -> w as SPORE's module maps it."""

    theta0: float = 3.0  # mapping offset theta_0 (SPORE's parameter_mapping_offset)
    w0: float = 1.0  # weight scale w_0 (SPORE's weight_scale)
    update_ms: float = 100.0  # ms between recomputations of w from the constant theta

    period_key = "synapse.update_ms"

    def check(self) -> Iterator[Violation]:
        yield from positive(self, "w0", "update_ms")
        yield from finite(self, "theta0")

    @property
    def update_period_ms(self) -> float:
        return self.update_ms

    def learning_rate(self, t_s: float) -> float:
        return 0.0

    def frozen(self) -> "StaticRule":
        return self

    def reward_code(self, source: str, interval_ms: float) -> str:
        return f"r = {source}"  # kept for inspection; nothing reads it

    def build_synapses(self, source: NeuronGroup, target: NeuronGroup, *, on_pre: str | None, dt_ms: float,
                       name: str, n: int = 1, model_extra: str = "") -> Synapses:  # fmt: skip
        model = ["W : 1", "r : 1 (shared)", *(f"{v}_{s} : 1" for s in range(n) for v in ("theta", "w")), model_extra]
        syn = plastic_synapses(source, target, model, weight_constants(self.w0, self.theta0), WEIGHT_NAMESPACE,
                               on_pre=on_pre, name=name)  # fmt: skip
        code = [f"w_{s} = {weight_of(f'theta_{s}')}" for s in range(n)] + [f"W = {summed_weight(n)}"]
        syn.run_regularly("\n".join(code), dt=self.update_ms * ms, when="start", order=0, name=f"{name}_update")
        return syn
