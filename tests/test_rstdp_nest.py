"""synapse=rstdp against NEST's stdp_dopamine_synapse: the same pre, post and dopamine spike
trains through both simulators give the same weight at every millisecond, to 1e-9.

NEST side: spike generators -> parrot neurons -> one stdp_dopamine_synapse onto a parrot's
port 1 (which records spikes for STDP without repeating them), dopamine through a volume
transmitter that updates every synapse each ms. Each spike train is shifted by the delays
in front of it, so that the synapse sees the events at the times the spore-kit probe gets.
"""

from __future__ import annotations

import numpy as np
import pytest

from spore_kit.rules.rstdp import probe

nest = pytest.importorskip("nest", reason="the cross-check needs NEST: pip install 'spore-kit[nest]'")

DT, DURATION, D_SYN = 1.0, 3000.0, 1.0
PARAMS = {"A_plus": 0.8, "A_minus": 1.2, "tau_plus": 15.0, "tau_c": 700.0, "tau_n": 150.0, "b": 0.004,
          "Wmin": -1e6, "Wmax": 1e6}  # fmt: skip  -- bounds far away: NEST clips per event segment, spore-kit per step


def _poisson(rng, rate_hz: float) -> np.ndarray:
    """Distinct spike times on the ms grid in [5, DURATION - 5) ms."""
    steps = np.arange(5, int(DURATION) - 5)
    return steps[rng.random(steps.size) < rate_hz * DT * 1e-3].astype(float)


def _nest_weights(pre, post, dopamine, w_init: float, params: dict) -> np.ndarray:
    """NEST's weight after every ms; the trains are the times the synapse sees the events."""
    nest.ResetKernel()
    nest.verbosity = nest.VerbosityLevel.ERROR
    nest.SetKernelStatus({"resolution": DT, "local_num_threads": 1})
    # parrots emit 1 ms after their generator; the synapse sees a post spike D_SYN later and
    # dopamine when it reaches the volume transmitter (1 ms after its parrot)
    shifts = (1.0, 1.0 + D_SYN, 2.0)
    generators = [nest.Create("spike_generator", params={"spike_times": list(np.asarray(x) - s)})
                  for x, s in zip((pre, post, dopamine), shifts)]  # fmt: skip
    parrots = [nest.Create("parrot_neuron") for _ in generators]
    for g, p in zip(generators, parrots):
        nest.Connect(g, p, syn_spec={"delay": 1.0})
    parrots[1].set({"tau_minus": params.get("tau_minus", 20.0)})
    vt = nest.Create("volume_transmitter")
    nest.Connect(parrots[2], vt, syn_spec={"delay": 1.0})
    nest_params = {k: v for k, v in params.items() if k not in ("tau_minus",)}
    nest.SetDefaults("stdp_dopamine_synapse", {"volume_transmitter": vt, **nest_params})
    nest.Connect(parrots[0], parrots[1], syn_spec={"synapse_model": "stdp_dopamine_synapse", "weight": w_init,
                                                   "delay": D_SYN, "receptor_type": 1})  # fmt: skip
    conn = nest.GetConnections(parrots[0], parrots[1])
    weights = []
    for _ in range(int(DURATION / DT)):
        nest.Simulate(DT)
        weights.append(conn.get("weight"))
    return np.array(weights)


@pytest.mark.parametrize("seed", [0, 1])
def test_weight_trajectory_equals_nests(seed):
    rng = np.random.default_rng(seed)
    pre, post, dopamine = _poisson(rng, 25.0), _poisson(rng, 20.0), _poisson(rng, 8.0)
    assert np.intersect1d(pre, post).size > 0  # coincident pairs (neither facilitates) are exercised
    ours = probe(pre, post, dopamine, DURATION, w_init=2.0, dt_ms=DT, **PARAMS)
    theirs = _nest_weights(pre, post, dopamine, 2.0, PARAMS)
    assert np.ptp(theirs) > 0.1  # the weight moved: the comparison is not of constants
    np.testing.assert_allclose(ours.w.to_numpy(), theirs, rtol=0, atol=1e-9 * max(1.0, np.abs(theirs).max()))


def test_weight_bounds_hold():
    rng = np.random.default_rng(2)
    pre, post, dopamine = _poisson(rng, 40.0), _poisson(rng, 40.0), _poisson(rng, 20.0)
    ours = probe(pre, post, dopamine, DURATION, w_init=0.5, dt_ms=DT, **{**PARAMS, "Wmin": 0.0, "Wmax": 1.0})
    assert ours.w.min() >= 0.0 and ours.w.max() <= 1.0 and ours.w.nunique() > 10
