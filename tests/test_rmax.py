"""synapse=rmax against a numpy implementation of R-max's equations (Fremaux et al. 2010, on the
step grid), written apart from the rule's Brian2 code: the same presynaptic train, post trace
(spike minus spike probability) and reward give the same weight at every step, with and without
the reward baseline, unbounded and at the bounds."""

from __future__ import annotations

import math

import numpy as np
import pytest

from spore_kit.rules.direct_weights import probe
from spore_kit.rules.rmax import Rmax

DT, STEPS, T_C = 1.0, 20_000, 10  # 20 s of 1 ms steps; the reward changes every 10 ms


def rmax(pre, bap, reward, w, *, eta, tau_e, baseline_tau, tau_r=2.0, tau_m=20.0, cutoff=1e-4, Wmin, Wmax):
    """The PSP y = tau_m/(tau_m - tau_r)*(f - d) of the decayed rise and fall traces (both reset
    where f falls below the cutoff, then this step's spikes added: a spike counts from the next
    step), e <- e exp(-h/tau_e) + y*bap, w <- w + eta*(r - r_bar)*e clipped; r_bar, where on,
    the running mean updated at each step's hand-over (the probe's) with (1 - exp(-h/tau))."""
    f = d = e = r_bar = 0.0
    alpha = 1 - math.exp(-DT * 1e-3 / baseline_tau) if baseline_tau > 0 else 0.0
    out = np.empty(len(pre))
    for k in range(len(pre)):
        f, d = f * math.exp(-DT / tau_m), d * math.exp(-DT / tau_r)
        y = tau_m / (tau_m - tau_r) * (f - d)
        keep = f >= cutoff
        f, d = f * keep + pre[k], d * keep + pre[k]
        r = reward[k] - r_bar  # the hand-over, before the synapses' step
        r_bar += alpha * r
        e = e * math.exp(-DT / tau_e) + y * bap[k]
        w = min(max(w + eta * r * e, Wmin), Wmax)
        out[k] = w
    return out


def _trains(seed: int):
    rng = np.random.default_rng(seed)
    pre = rng.poisson(0.05, (STEPS, 1)).astype(np.int32)
    rho_h = 0.02 + 0.015 * np.sin(np.arange(STEPS) / 300.0)  # the post neuron's spike probability per step
    bap = ((rng.random(STEPS) < rho_h) - rho_h)[:, None]
    reward = np.repeat(rng.normal(0.5, 1.0, STEPS // T_C), T_C)[:, None]
    return pre, bap, reward


@pytest.mark.parametrize("baseline_tau", [0.0, 2.0])
@pytest.mark.parametrize("bounds", [(-1e6, 1e6), (0.0, 1.2)])
def test_weights_equal_the_equations(baseline_tau, bounds):
    pre, bap, reward = _trains(0)
    params = {"eta": 0.02, "tau_e": 500.0, "baseline_tau": baseline_tau}
    cfg = Rmax(**params, Wmin=bounds[0], Wmax=bounds[1])
    got = probe(cfg, pre, bap, reward, w_init=1.0, dt_ms=DT, post="bap : 1").w.to_numpy()
    want = rmax(pre[:, 0], bap[:, 0], reward[:, 0], 1.0, **params, Wmin=bounds[0], Wmax=bounds[1])
    assert np.abs(got - want).max() <= 1e-12 * max(1.0, np.abs(want).max())
    assert np.ptp(want) > (1.0 if bounds[1] > 1e5 else 0.5)  # the weight moved: the comparison tests something
