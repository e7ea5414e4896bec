"""The rules that learn w (R-STDP, MSTDP, MSTDPET, R-max, EH) on the standalone device, several
pairs at once: all-to-all synapses created pre-major (`connect()`, the per-step loop nested over
pre and post, `vector_loops` dense) and the same pairs in reverse order (the plain loop) give
every pair the weights of its own single-synapse probe (`direct_weights.probe`, which each
rule's test holds to the rule's equations), at every step."""

from __future__ import annotations

import numpy as np
import pytest
from brian2 import Network, NeuronGroup, StateMonitor, defaultclock, ms

from spore_kit.neurons.spike_source import spike_source
from spore_kit.rules.direct_weights import probe
from spore_kit.rules.eh import Eh
from spore_kit.rules.mstdp import Mstdp
from spore_kit.rules.mstdpet import Mstdpet
from spore_kit.rules.rmax import Rmax
from spore_kit.rules.rstdp import RStdpRule
from spore_kit.runtime.buffers import SharedArrays

STEPS, N_PRE, N_POST = 4000, 2, 3
RULES = {  # rates at which the weights move within the run (the comparison tests something)
    "rstdp": RStdpRule(lr=0.5, Wmax=1e6),
    "mstdp": Mstdp(gamma=0.25, A_minus=-1.1, tau_minus=25.0, Wmin=-1e6, Wmax=1e6),
    "mstdpet": Mstdpet(gamma=0.5, A_plus=0.9, tau_plus=15.0, tau_z=25.0, Wmin=0.0, Wmax=3.0),
    "rmax": Rmax(eta=0.02, tau_e=500.0, baseline_tau=2.0, Wmin=-1e6, Wmax=1e6),
    "eh": Eh(eta=0.005, tau_e=500.0, Wmin=0.0, Wmax=1.2),
}
ORDERS = ("pre-major", "reversed")


def _inputs():
    """Pre spike counts (40 Hz, some 2-spike steps), post spikes z (25 Hz) and their deviation
    from a rate as bap, per neuron; a reward held for 10 ms, of either sign."""
    rng = np.random.default_rng(11)
    pre = rng.poisson(0.04, (STEPS, N_PRE)).astype(np.int32)
    z = (rng.random((STEPS, N_POST)) < 0.025).astype(np.int32)
    bap = z - 0.025
    reward = np.repeat(rng.normal(0.3, 1.0, STEPS // 10), 10)[:, None]
    return pre, z, bap, reward


def _pairs(order: str) -> list[tuple[int, int]]:
    pairs = [(i, j) for i in range(N_PRE) for j in range(N_POST)]  # the order connect() creates
    return pairs if order == "pre-major" else pairs[::-1]


@pytest.fixture(scope="module")
def standalone_weights(on_device):
    """Every rule's w per step of each pair, both orders, from one standalone build; the initial w."""
    pre, z, bap, reward = _inputs()
    w_init = np.linspace(0.4, 1.1, N_PRE * N_POST)
    shared = SharedArrays()
    for name, values in (("sk_t_dw_pre", pre), ("sk_t_dw_z", z), ("sk_t_dw_bap", bap), ("sk_t_dw_r", reward)):
        shared.array(name, values.shape, values.dtype)[:] = values
    got = {}
    with on_device("standalone") as run:
        defaultclock.dt = 1 * ms
        post = NeuronGroup(N_POST, "z : integer\nbap : 1", name="sk_t_dw_post",
                           namespace={"sk_t_dw_z": shared.reader("sk_t_dw_z"), "sk_t_dw_bap": shared.reader("sk_t_dw_bap")})  # fmt: skip
        post.run_regularly("z = sk_t_dw_z(i, t_in_timesteps, N)\nbap = sk_t_dw_bap(i, t_in_timesteps, N)",
                           when="groups", order=0)  # fmt: skip
        objects, monitors = [post], {}
        for name, rule in RULES.items():
            source = spike_source(N_PRE, shared.reader("sk_t_dw_pre"), rule, 1.0, f"sk_t_dw_{name}_in")
            objects.append(source)
            for order in ORDERS:
                syn = rule.build_synapses(source, post, on_pre=None, dt_ms=1.0, name=f"sk_t_dw_{name}_{order[:3]}_syn")
                syn.namespace["sk_t_dw_r"] = shared.reader("sk_t_dw_r")
                pairs = _pairs(order)
                if order == "pre-major":
                    syn.connect()
                else:
                    syn.connect(i=[i for i, _ in pairs], j=[j for _, j in pairs])
                syn.run_regularly(rule.reward_code("sk_t_dw_r(0, t_in_timesteps, 1)", 1.0), when="groups", order=5)
                syn.w_0 = [w_init[_pairs("pre-major").index(p)] for p in pairs]
                monitors[name, order] = StateMonitor(syn, "w_0", record=np.arange(len(pairs)), when="end")
                objects += [syn, monitors[name, order]]
        run(Network(*objects), STEPS * ms, shared.environ())
        for (name, order), mon in monitors.items():
            got[name, order] = {p: mon.w_0[k] for k, p in enumerate(_pairs(order))}
    shared.close()
    return got, w_init


@pytest.mark.parametrize("order", ORDERS)
@pytest.mark.parametrize("name", RULES)
def test_every_pair_follows_its_single_synapse_probe(standalone_weights, name, order):
    got, w_init = standalone_weights
    pre, z, bap, reward = _inputs()
    rule = RULES[name]
    moved = 0.0
    for k, (i, j) in enumerate(_pairs("pre-major")):
        post, post_var = (bap[:, [j]], "bap : 1") if name == "rmax" else (z[:, [j]], "z : integer")
        want = probe(rule, pre[:, [i]], post, reward, w_init=w_init[k], post=post_var).w.to_numpy()
        np.testing.assert_allclose(got[name, order][i, j], want, rtol=1e-12, atol=1e-12)
        moved = max(moved, np.ptp(want))
    assert moved > 0.1
