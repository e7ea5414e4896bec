"""The stochastic double-exponential neuron on the real Brian2 model, against theory.

On the default (standalone) device: the model is one set of equations for both devices, and a
standalone build of it costs seconds where the runtime device compiles Cython modules for
minutes (the runtime device's closed loop has its own tests in test_lane_following.py)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from brian2 import Network, SpikeMonitor, StateMonitor, Synapses, defaultclock, ms

from spore_kit.runtime.buffers import SharedArrays
from spore_kit.neurons.poisson_dbl_exp import PoissonDblExp
from spore_kit.neurons.spike_source import spike_source
from spore_kit.rules.spore import SporeRule


def test_rate_matches_renewal_theory(on_device):
    """Constant I_e: each live step spikes with p = 1 - exp(-rate*h), then D dead steps.

    The ISI is D + G steps, G geometric with mean 1/p and variance (1-p)/p^2, so the rate is
    1/(D*h + h/p) and the count of n neurons over T has variance n*T*var/mean^3 (renewal CLT).
    Tested within 3 standard deviations for the module test's currents (h = 0.1 ms).
    """
    h, duration_s, copies = 0.1, 10.0, 20
    currents = np.array([20, 10, 5, 3, 2, 1, 0, -1, -3], dtype=float)
    neuron = PoissonDblExp()  # module defaults: dead time 1 ms, c = (0, 1.238, 0.25)
    with on_device("standalone") as run:
        defaultclock.dt = h * ms
        group = neuron.build(len(currents) * copies, h, name="sk_t_rate")
        group.I_e = np.repeat(currents, copies)
        spikes = SpikeMonitor(group)
        run(Network(group, spikes), duration_s * 1e3 * ms)
        counts = np.bincount(spikes.i[:], minlength=len(currents) * copies).reshape(len(currents), copies).sum(1)
    rate = neuron.c_2 * np.exp(neuron.c_3 * currents)
    p = 1 - np.exp(-rate * h * 1e-3)
    D = neuron.dead_steps(h)
    mean_isi_s = (D + 1 / p) * h * 1e-3
    var_isi_s2 = (1 - p) / p**2 * (h * 1e-3) ** 2
    expected = copies * duration_s / mean_isi_s
    sd = np.sqrt(copies * duration_s * var_isi_s2 / mean_isi_s**3)
    assert np.all(np.abs(counts - expected) < 3 * sd), (counts, expected, sd)


def test_voltage_is_the_closed_form_double_exponential(on_device):
    """Module's test_dbl_exp_neuron: w_exc = 3 at 10, 20, 50 ms, w_inh = -2 at 15, 25 ms, I_e = -3.

    A spike emitted in step k arrives in step k+1, so V(t) = I_e + sum_s w_s*tau_f/(tau_f-tau_r)
    * (exp(-(t-t_a)/tau_f) - exp(-(t-t_a)/tau_r)), t_a = t_s + h; exact on the step grid.
    """
    h, n = 0.1, 800
    neuron = PoissonDblExp(I_e=-3.0, c_2=0.0, with_reset=False)  # c_2 = 0: rate 0, no spikes
    shared = SharedArrays()
    counts = shared.array("sk_t_v_counts", (n, 2), np.int32)
    exc, inh = [10.0, 20.0, 50.0], [15.0, 25.0]
    for t in exc:
        counts[int(round(t / h)), 0] = 1
    for t in inh:
        counts[int(round(t / h)), 1] = 1
    with on_device("standalone") as run:
        defaultclock.dt = h * ms
        src = spike_source(2, shared.reader("sk_t_v_counts"), SporeRule(), h, name="sk_t_v_src")
        post = neuron.build(1, h, name="sk_t_v_post")
        to_exc = Synapses(src[:1], post, "w : 1", on_pre="a_exc_post += w*n_in_pre", name="sk_t_v_exc")
        to_inh = Synapses(src[1:], post, "w : 1", on_pre="a_inh_post += w*n_in_pre", name="sk_t_v_inh")
        for syn, w in ((to_exc, 3.0), (to_inh, -2.0)):
            syn.connect()
            syn.w = w
        mon = StateMonitor(post, "V", record=0, when="end")
        run(Network(src, post, to_exc, to_inh, mon), n * h * ms, shared.environ())
        V = mon.V[0]
    shared.close()
    t = np.arange(n) * h

    def kernel(t_s, w, rise, fall):
        s = np.clip(t - (t_s + h), 0, None)
        return np.where(t >= t_s + h, w * fall / (fall - rise) * (np.exp(-s / fall) - np.exp(-s / rise)), 0)

    want = -3.0 + sum(kernel(ts, 3.0, 2.0, 20.0) for ts in exc) + sum(kernel(ts, -2.0, 1.0, 10.0) for ts in inh)
    np.testing.assert_allclose(V, want, rtol=0, atol=1e-10)


def test_dead_time_is_exact_and_silences_bap(on_device):
    """Certain spikes (p = 1 to machine precision) with D = 5: ISIs are exactly D+1 steps."""
    neuron = PoissonDblExp(dead_time=5.0, I_e=60.0)
    with on_device("standalone") as run:
        defaultclock.dt = 1 * ms
        group = neuron.build(3, 1.0, name="sk_t_dead")
        spikes = SpikeMonitor(group)
        bap = StateMonitor(group, "bap", record=True, when="end")
        run(Network(group, spikes, bap), 200 * ms)
        spike_i, spike_t, baps = spikes.i[:], spikes.t[:], bap.bap[:]
    for i in range(3):
        steps = np.round(spike_t[spike_i == i] / ms).astype(int)
        assert set(np.diff(steps)) == {6}
        dead = np.ones(200, bool)
        dead[steps[0] :: 6] = False
        dead[: steps[0]] = False
        assert np.all(baps[i][dead] == 0)
        assert np.all(baps[i][steps] == pytest.approx(0.0, abs=1e-12))  # z - p = 1 - 1


def test_adaptive_threshold_bookkeeping_and_reset(on_device):
    """E_sfa = tas*(spikes - target_rate*t) exactly; with_reset zeroes V on the spike step."""
    h, duration = 1.0, 5000
    neuron = PoissonDblExp(I_e=2.0, target_rate=5.0, target_adaptation_speed=0.1, with_reset=True)
    with on_device("standalone") as run:
        defaultclock.dt = h * ms
        group = neuron.build(4, h, name="sk_t_sfa")
        spikes = SpikeMonitor(group)
        volts = StateMonitor(group, "V", record=True, when="end")
        run(Network(group, spikes, volts), duration * ms)
        spike_i, spike_t, V, E_sfa = spikes.i[:], spikes.t[:], volts.V[:, :], group.E_sfa[:]
    n = np.bincount(spike_i, minlength=4)
    assert n.min() > 0
    want = 0.1 * (n - 5.0 * duration * 1e-3)
    np.testing.assert_allclose(E_sfa, want, atol=1e-9)
    steps = np.round(spike_t / ms).astype(int)
    assert np.all(V[spike_i, steps] == 0)
    assert np.all(np.isclose(V, 2.0) | (V == 0))


def test_rejects_equal_time_constants():
    with pytest.raises(Exception, match="tau_rise_exc"):
        PoissonDblExp(tau_rise_exc=20.0)
    assert math.isfinite(PoissonDblExp().dead_steps(0.1))
