"""Input neurons whose spikes come from a count buffer and which carry a rule's presynaptic trace.

Each step k a neuron emits `n_in` = buffer[k % slots, i] spikes (more than one where several
events fall into one step; synapses transmit w * n_in) and advances the plasticity rule's
presynaptic trace (for SPORE the PSP trace y).
"""

from __future__ import annotations

from brian2 import Function, NeuronGroup, ms

__all__ = ["spike_source"]


def spike_source(n: int, counts: Function, rule, dt_ms: float, name: str) -> NeuronGroup:
    """`n` input neurons driven by `counts(i, k, n)`, carrying `rule`'s presynaptic trace.

    Args:
        n: number of neurons.
        counts: a `ring_buffer_function` of int32 spike counts, shape (slots, n).
        rule: a plasticity rule providing `pre_equations`, `pre_code(spikes)`, `pre_namespace(dt)`.
        dt_ms: time step h.
        name: Brian2 name (stable, so compiled code is reused).
    """
    namespace = dict(rule.pre_namespace(dt_ms), sk_counts=counts)
    group = NeuronGroup(
        n,
        "n_in : integer\n" + rule.pre_equations,
        threshold="n_in > 0",
        reset="",
        namespace=namespace,
        name=name,
    )
    code = "n_in = sk_counts(i, t_in_timesteps, N)\n" + rule.pre_code("n_in")
    group.run_regularly(code, dt=dt_ms * ms, when="groups", order=-10, name=f"{name}_step")
    return group
