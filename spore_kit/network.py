"""The paper's feed-forward network: input neurons -> motor neurons through plastic synapses.

All-to-all from `n_input` spike-source neurons (driven by a count buffer the encoder writes)
to `n_motor` stochastic neurons, with `synapses_per_pair` parallel plastic synapses per pair
(the paper's "mul. 10"). Initial theta ~ N(theta_init_mean, theta_init_std), clipped from
below at theta_init_min (the paper's "N(0.8, 0.6) (clipped at 0)", read as a distribution of
the synaptic parameter theta, since the table lists SPORE parameters).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator

import numpy as np
from brian2 import Network, NeuronGroup, SpikeMonitor, Synapses

from spore_kit.buffers import ring_buffer_function
from spore_kit.errors import Violation
from spore_kit.registry import register
from spore_kit.neurons.poisson_dbl_exp import PoissonDblExp
from spore_kit.neurons.spike_source import spike_source
from spore_kit.rules.spore import SporeRule
from spore_kit.schema import Schema, nonnegative, positive

__all__ = ["FeedforwardNetwork", "SporeNetwork"]


@register("network", "feedforward")
@dataclasses.dataclass(frozen=True)
class FeedforwardNetwork(Schema):
    """Sizes, initial parameters and neuron model of the feed-forward SPORE network."""

    n_motor: int = 8
    synapses_per_pair: int = 10
    theta_init_mean: float = 0.8
    theta_init_std: float = 0.6
    theta_init_min: float = 0.0
    motor: PoissonDblExp = dataclasses.field(default_factory=PoissonDblExp)

    def check(self) -> Iterator[Violation]:
        yield from positive(self, "n_motor", "synapses_per_pair")
        yield from nonnegative(self, "theta_init_std")


class SporeNetwork:
    """Brian2 objects of one feed-forward network and the buffers the closed loop exchanges.

    `counts` (int32, shape (slots, n_input)) holds the input spike counts of the next
    `slots` steps, indexed by step k % slots; `set_reward` sets the synapses' global r.
    """

    def __init__(
        self,
        n_input: int,
        cfg: FeedforwardNetwork,
        rule: SporeRule,
        dt_ms: float,
        slots: int,
        rng: np.random.Generator,
    ):
        self.cfg, self.rule, self.dt_ms = cfg, rule, dt_ms
        self.counts = np.zeros((slots, n_input), dtype=np.int32)
        counts_fn = ring_buffer_function("sk_input_counts", self.counts)
        self.inputs = spike_source(n_input, counts_fn, rule, dt_ms, name="sk_input")
        self.motor: NeuronGroup = cfg.motor.build(cfg.n_motor, dt_ms, name="sk_motor")
        self.synapses: Synapses = rule.build_synapses(
            self.inputs, self.motor, on_pre="a_exc_post += w*n_in_pre", dt_ms=dt_ms, name="sk_plastic"
        )
        self.synapses.connect(j="k for k in range(N_post)", n=cfg.synapses_per_pair)
        theta0 = rng.normal(cfg.theta_init_mean, cfg.theta_init_std, size=len(self.synapses))
        self.synapses.theta = np.maximum(theta0, cfg.theta_init_min)
        self.motor_spikes = SpikeMonitor(self.motor, name="sk_motor_spikes")
        self._reward = self.synapses.variables["r"].get_value()
        self.network = Network(self.inputs, self.motor, self.synapses, self.motor_spikes)

    def set_reward(self, r: float) -> None:
        """Set the global reward r that every synapse reads from the next step on."""
        self._reward[0] = r

    def state(self, names: tuple[str, ...] = ("theta", "w")) -> dict[str, np.ndarray]:
        """Per-synapse arrays (copies) of `names` plus the indices pre, post, k."""
        syn = self.synapses
        out = {"pre": syn.i[:].copy(), "post": syn.j[:].copy(), "k": syn.k[:].copy()}
        out.update({n: syn.variables[n].get_value().copy() for n in names})
        return out
