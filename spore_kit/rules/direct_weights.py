"""What the rules that learn w itself share (R-STDP, MSTDP, MSTDPET): the weight bounds, and
the initial w as SPORE's map of the network's initial theta (Eq. 8), so that every rule starts
from the same weights. Such a rule has no theta of its own (the tables' theta: NaN)."""

from __future__ import annotations

import abc
import dataclasses
from collections.abc import Iterator, Sequence
from typing import ClassVar

import numpy as np
import pandas as pd
from brian2 import Network, NeuronGroup, StateMonitor, Synapses, ms

from spore_kit.errors import Violation
from spore_kit.rules.base import Rule, plastic_synapses, summed_weight
from spore_kit.rules.spore import WEIGHT_NAMESPACE, weight_constants, weight_of
from spore_kit.runtime.vector_loops import element_wise
from spore_kit.schema import finite, ordered, positive

__all__ = ["DirectWeights", "probe"]


@dataclasses.dataclass(frozen=True)
class DirectWeights(Rule):
    """The bounds and the initial map of a rule that learns w (mixed into its schema)."""

    Wmin: float = 0.0  # lower weight bound
    Wmax: float = 7.39  # upper weight bound: SPORE's largest weight, w0*exp(theta_max - theta0)
    theta0: float = 3.0  # initial w = w0*exp(theta - theta0) for theta >= 0, else 0 (SPORE's map)
    w0: float = 1.0  # weight scale of the initial map w0*exp(theta - theta0)

    exports = ("w",)
    period_key = "dt"
    rate_key = ""  # the field of the rule's learning rate: 0 freezes the weights (`frozen`)
    state: ClassVar[tuple[str, ...]] = ()  # per-pair variables of its synapses besides theta_<s>, w_<s> and W
    shared_state: ClassVar[tuple[str, ...]] = ()  # variables shared by all its synapses besides the reward r

    @property
    def update_period_ms(self) -> None:
        return None  # every step

    def learning_rate(self, t_s: float) -> float:
        return getattr(self, self.rate_key)

    def frozen(self) -> "DirectWeights":
        return dataclasses.replace(self, **{self.rate_key: 0.0})

    def check_weights(self) -> Iterator[Violation]:
        """The bounds' and the map's rules (a rule's `check` yields them with its own)."""
        yield from positive(self, "w0")
        yield from finite(self, "theta0", "Wmin", "Wmax")
        yield from ordered(self, "Wmin", "Wmax")

    def initialise(self, synapses: Synapses, values: Sequence[str | np.ndarray]) -> None:
        super().initialise(synapses, values)
        for s in range(len(values)):
            setattr(synapses, f"w_{s}", weight_of(f"theta_{s}"))
        synapses.W = summed_weight(len(values))

    def weight_run_values(self) -> dict[str, float]:
        """The run values the clipped update and the initial map read."""
        return {"sk_Wmin": self.Wmin, "sk_Wmax": self.Wmax, **weight_constants(self.w0, self.theta0)}

    @abc.abstractmethod
    def step_code(self, n: int) -> str:
        """Brian2 code of one step of a pair of `n` synapses (ending with `apply(n)`)."""

    @abc.abstractmethod
    def constants(self, dt_ms: float) -> dict[str, float]:
        """The numbers the synapse code reads: run values (`run_values`), one binary for every value."""

    def build_synapses(self, source: NeuronGroup, target: NeuronGroup, *, on_pre: str | None, dt_ms: float,
                       name: str, n: int = 1, model_extra: str = "") -> Synapses:  # fmt: skip
        """Synapses source -> target, `n` per pair, with `state`, `shared_state` and the reward r,
        `step_code` run every step after the neurons (the source's `pre_code` and `n_in`, the
        target's `z` and `bap`, are this step's)."""
        model = [*(f"{v} : 1" for v in self.state), "W : 1", "r : 1 (shared)",
                 *(f"{v} : 1 (shared)" for v in self.shared_state),
                 *(f"{v}_{s} : 1" for s in range(n) for v in ("theta", "w")), model_extra]  # fmt: skip
        syn = plastic_synapses(source, target, model, self.constants(dt_ms), WEIGHT_NAMESPACE, on_pre=on_pre, name=name)
        # writes only the pair's own variables (and shared ones in its scalar part), reads the pair's neurons
        syn.run_regularly(self.step_code(n), dt=dt_ms * ms, when="groups", order=10, name=f"{name}_step",
                          codeobj_class=element_wise(dense=True))  # fmt: skip
        return syn

    @staticmethod
    def apply(n: int) -> list[str]:
        """Brian2 code: every w of the pair moved by `dw`, clipped to the bounds, and their sum W."""
        return [*(f"w_{s} = clip(w_{s} + dw, sk_Wmin, sk_Wmax)" for s in range(n)), f"W = {summed_weight(n)}"]


def probe(rule: DirectWeights, pre_counts: np.ndarray, post_values: np.ndarray, reward: np.ndarray, *, w_init: float,
          dt_ms: float = 1.0, record: Sequence[str] = (), post: str = "z : integer") -> pd.DataFrame:  # fmt: skip
    """Run ONE Brian2 synapse of `rule` open loop: pre spike counts (n_steps, 1) per step, the
    post neuron's `post` variable (its spike z, or bap) per step, the reward handed over every
    step (n_steps, 1); the same input group and synapse code as the networks.

    Returns:
        DataFrame: t_ms (= (k+1)*dt after step k), w and the `record`ed synapse variables then.
    """
    from spore_kit.neurons.spike_source import single_synapse

    pre, target, syn = single_synapse(rule, pre_counts, post, post_values, reward, dt_ms)
    syn.w_0 = w_init
    mon = StateMonitor(syn, ["w_0", *record], record=0, when="end")
    Network(pre, target, syn, mon).run(len(pre_counts) * dt_ms * ms, namespace={})
    return pd.DataFrame({"t_ms": (np.arange(len(pre_counts)) + 1) * dt_ms, "w": mon.w_0[0],
                         **{v: getattr(mon, v)[0] for v in record}})  # fmt: skip
