"""synapse=mstdp and synapse=mstdpet against a numpy implementation of Florian (2007)'s
discrete equations, written from the paper apart from the rules' Brian2 code: the same pre and
post spike trains and reward give the same weight at every step (20 s; unbounded, the weights
move by 8 and 18; bounded, they sit at the bounds for a few per cent of the steps)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from spore_kit.rules.direct_weights import probe
from spore_kit.rules.mstdp import Mstdp
from spore_kit.rules.mstdpet import Mstdpet

DT, STEPS = 1.0, 20_000  # 20 s of 1 ms steps


def florian(pre, post, reward, w, *, gamma, A_plus, A_minus, tau_plus, tau_minus, tau_z=None, Wmin, Wmax):
    """Florian 2007, Eqs. of Sec. 4 on the step grid: P+ += A+ xi_pre, P- += A- xi_post (both
    decaying), zeta = P+ xi_post + P- xi_pre; MSTDP: w += gamma r zeta; MSTDPET: z decays with
    tau_z and takes zeta/tau_z, w += gamma h r z. w after every step."""
    p_plus = p_minus = z = 0.0
    out = np.empty(len(pre))
    for k in range(len(pre)):
        p_plus = p_plus * math.exp(-DT / tau_plus) + A_plus * pre[k]
        p_minus = p_minus * math.exp(-DT / tau_minus) + A_minus * post[k]
        zeta = p_plus * post[k] + p_minus * pre[k]
        if tau_z is None:
            dw = gamma * reward[k] * zeta
        else:
            z = z * math.exp(-DT / tau_z) + zeta / tau_z
            dw = gamma * DT * reward[k] * z
        w = min(max(w + dw, Wmin), Wmax)
        out[k] = w
    return out


def _trains(seed: int):
    """Poisson pre (40 Hz, some steps with 2 spikes: DVS events) and post (25 Hz) counts, and a
    reward held for 10 ms control intervals, of either sign."""
    rng = np.random.default_rng(seed)
    pre = rng.poisson(0.04, (STEPS, 1)).astype(np.int32)
    post = (rng.random((STEPS, 1)) < 0.025).astype(np.int32)
    reward = np.repeat(rng.normal(0.3, 1.0, STEPS // 10), 10)[:, None]
    return pre, post, reward


@pytest.mark.parametrize("rule, params", [
    (Mstdp, {"gamma": 0.25, "A_plus": 1.0, "A_minus": -1.1, "tau_plus": 20.0, "tau_minus": 25.0}),
    (Mstdpet, {"gamma": 0.5, "A_plus": 0.9, "A_minus": -1.0, "tau_plus": 15.0, "tau_minus": 20.0, "tau_z": 25.0}),
])  # fmt: skip
@pytest.mark.parametrize("bounds", [(-1e6, 1e6), (0.0, 3.0)])
def test_weights_equal_florians_equations(rule, params, bounds):
    pre, post, reward = _trains(0)
    cfg = rule(**params, Wmin=bounds[0], Wmax=bounds[1])
    got = probe(cfg, pre, post, reward, w_init=1.0, dt_ms=DT).w.to_numpy()
    want = florian(pre[:, 0], post[:, 0], reward[:, 0], 1.0, **params, Wmin=bounds[0], Wmax=bounds[1])
    assert np.abs(got - want).max() <= 1e-12 * max(1.0, np.abs(want).max())
    assert np.ptp(want) > (5.0 if bounds[1] > 1e5 else 1.0)  # the weight moved: the comparison tests something


def test_frozen_rule_keeps_its_weight():
    pre, post, reward = _trains(1)
    got = probe(Mstdpet().frozen(), pre[:2000], post[:2000], reward[:2000], w_init=0.7, dt_ms=DT).w
    assert (got == 0.7).all()
