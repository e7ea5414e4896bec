"""The SPORE synapse on the real Brian2 model, against the NEST module's tests and theory.

`probe()` runs on the runtime device (as it does for users); the network-sized statistical
checks run on the default (standalone) device, whose normal generator is its own (the runtime
device's is Brian2's randn, tested in test_normal.py)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from brian2 import Network, NeuronGroup, StateMonitor, defaultclock, ms

from spore_kit.runtime.buffers import SharedArrays
from spore_kit.errors import ConfigError
from spore_kit.neurons.spike_source import spike_source
from spore_kit.rules.spore import SporeRule, probe

# unittests/test_reward_synapse*.py of the SPORE 2.14 module: h = 1, T_u = 100, beta = 1e-4,
# T = 0, theta(0) = 1, c_p = 1, mu = 0
MODULE_TEST = dict(beta=1e-4, T=0.0, cp=1.0, mu=0.0)


def test_prior_decay_matches_module_test():
    df = probe([], lambda k: 0.0, lambda k: 0.0, 10000.0, theta_init=1.0, **MODULE_TEST)
    assert list(df.t_ms) == [100.0 * n for n in range(100)]
    np.testing.assert_allclose(df.theta, 0.99 ** np.arange(100), rtol=0, atol=1e-10)


def _oracle(pre_steps, bap, reward, n_steps, theta_init, rule: SporeRule, h=1.0):
    """Step-by-step numpy oracle of the module's update semantics (T = 0, one synapse)."""
    fu, du = math.exp(-h / rule.tau_m), math.exp(-h / rule.tau_r)
    scale = rule.tau_m / (rule.tau_m - rule.tau_r)
    eu, gu = math.exp(-h / rule.tau_e), math.exp(-h / rule.tau_g)
    lr = rule.T_u * rule.beta
    steps_per_update = int(round(rule.T_u / h))
    spikes = np.bincount(pre_steps, minlength=n_steps)
    f = d = e = g = w = 0.0
    theta = theta_init
    rows = []
    for k in range(n_steps):
        if k % steps_per_update == 0:
            if k > 0:
                grad = min(max(rule.c_g * g, -rule.max_param_change), rule.max_param_change)
                theta = theta + lr * (rule.cp * (rule.mu - theta) + grad)
                theta = min(max(theta, rule.theta_min), rule.theta_max)
            w_old = w
            w = rule.w0 * math.exp(theta - rule.theta0) if theta >= 0 else 0.0
            if w == 0 and (w_old != 0 or k == 0):
                e = g = 0.0
            rows.append((k * h, theta, w, e, g))
        f, d = f * fu, d * du
        y = scale * (f - d)
        if f < rule.psp_cutoff:
            f = d = 0.0
        f, d = f + spikes[k], d + spikes[k]
        e = eu * e + w * y * bap[k]
        g = gu * g + reward[k] * e
    return np.array(rows)


def test_stdp_scenario_matches_numpy_oracle():
    """test_reward_synapse_stdp without NEST artefacts: both traces a constant -0.2."""
    params = dict(MODULE_TEST, tau_e=100.0, tau_g=10000.0)
    spikes_ms = [10, 15, 20, 25, 50]
    n = 10000
    df = probe(spikes_ms, np.full(n, -0.2), np.full(n, -0.2), float(n), theta_init=1.0, **params)
    want = _oracle(spikes_ms, np.full(n, -0.2), np.full(n, -0.2), n, 1.0, SporeRule(**params))
    got = df[["t_ms", "theta", "w", "e", "g"]].to_numpy()
    np.testing.assert_allclose(got, want, rtol=1e-9, atol=1e-12)
    assert got[:, 1].max() == pytest.approx(5.0)  # theta_max is reached and holds


def test_reward_baseline_feeds_the_synapse_r_minus_its_running_mean():
    """baseline_tau: the synapse sees r_k - b_k, b_{k+1} = b_k + (1 - exp(-h/tau))(r_k - b_k)."""
    params = dict(MODULE_TEST, tau_e=100.0, tau_g=10000.0)
    n, tau_s = 6000, 0.5
    reward = 1.0 + 0.5 * np.sin(np.arange(n) / 300.0)
    alpha, b, seen = 1 - math.exp(-1e-3 / tau_s), 0.0, np.empty(n)
    for k in range(n):
        seen[k], b = reward[k] - b, b + alpha * (reward[k] - b)
    spikes_ms = list(range(5, n, 9))
    with_baseline = probe(spikes_ms, np.full(n, -0.2), reward, float(n), theta_init=1.0, baseline_tau=tau_s, **params)
    given = probe(spikes_ms, np.full(n, -0.2), seen, float(n), theta_init=1.0, **params)
    cols = ["theta", "w", "e", "g"]
    np.testing.assert_allclose(with_baseline[cols].to_numpy(), given[cols].to_numpy(), rtol=1e-9, atol=1e-12)


def test_module_stored_table_reproduced_with_its_artefacts():
    """The module's stored reference table, with artefact (b) of the reference doc modelled.

    NEST stamps a spike at the end of its step, so its spike time t is emission in step
    t - 1 here; the traces read 0 at steps {9, 14, 19, 24, 49}. The stored values exceed the
    defaults theta_max = 5 and max_param_change = 40, so the test ran without either bound.
    """
    n = 10000
    trace = np.full(n, -0.2)
    trace[[9, 14, 19, 24, 49]] = 0.0
    df = probe(
        [9, 14, 19, 24, 49], trace, trace, float(n), theta_init=1.0,
        tau_e=100.0, tau_g=10000.0, theta_max=100.0, max_param_change=1e9, **MODULE_TEST,
    )  # fmt: skip
    stored = [1.0, 1.1941197605580636, 1.5774259143750948, 2.0259103145644266, 2.4921365591257456]
    np.testing.assert_allclose(df.theta[:5], stored, rtol=0, atol=1e-12)
    assert df.theta.iloc[-1] == pytest.approx(19.368875639676705, abs=1e-11)


def test_weight_map_at_theta_zero_is_positive_below_is_zero():
    still = dict(T=0.0, cp=0.0)
    at_zero = probe([], np.zeros(300), np.zeros(300), 300.0, theta_init=0.0, **still)
    np.testing.assert_allclose(at_zero.w, math.exp(-3.0), rtol=1e-15)
    below = probe([], np.zeros(300), np.zeros(300), 300.0, theta_init=-1e-12, **still)
    assert (below.w == 0).all()


def _lone_pair(shared, rule, theta, tag):
    """A silent pre-post pair of theta.size parallel synapses (rows of 10), theta_k = theta[k::10]."""
    pre = spike_source(1, shared.reader("sk_t_none"), rule, 1.0, f"sk_t_{tag}pre")
    post = NeuronGroup(1, "bap : 1", name=f"sk_t_{tag}post")
    syn = rule.build_synapses(pre, post, on_pre=None, dt_ms=1.0, name=f"sk_t_{tag}syn", n=10)
    syn.connect(i=0, j=0, n=theta.size // 10)
    for k in range(10):
        setattr(syn, f"theta_{k}", theta[k::10])
    return pre, post, syn


@pytest.mark.parametrize("theta0", [3.0, 0.0, 700.0])
def test_standalone_weight_map_is_exp_to_the_last_bit(on_device, theta0):
    """The standalone device maps theta to w with spore-kit's own exp (`weight_map.sk_exp`):
    within 1.1 ulp of the exact exp of theta - theta0 (mpmath, 40 digits) on the paper's range (theta0 = 3,
    theta in [0, 5]) and across the double range, and exactly 0 for theta < 0 (Eq. 8)."""
    import mpmath

    rule = SporeRule(beta=0.0, T=0.0, theta0=theta0, w0=1.0, theta_min=-5.0, theta_max=1500.0)
    top = 709.0 + min(theta0, 699.0)
    theta = np.concatenate([np.linspace(0.0, 5.0, 1000), np.linspace(0.0, top, 990), -np.logspace(-12, 0, 10)])
    shared = SharedArrays()
    shared.array("sk_t_none", (1, 1), np.int32)
    with on_device("standalone") as run:
        defaultclock.dt = 1 * ms
        pre, post, syn = _lone_pair(shared, rule, theta, "w")
        run(Network(pre, post, syn), 1 * ms, shared.environ())
        w = np.empty_like(theta)
        for k in range(10):
            w[k::10] = getattr(syn, f"w_{k}")[:]
    shared.close()
    mapped = theta >= 0
    assert (w[~mapped] == 0).all()
    with mpmath.workdps(40):
        exact = [mpmath.exp(mpmath.mpf(float(x))) for x in theta[mapped] - theta0]  # of the rounded argument
        ulps = np.array([float(abs(mpmath.mpf(float(got)) - want)) for got, want in zip(w[mapped], exact)])
    ulps /= np.spacing(w[mapped])
    assert ulps.max() <= 1.1, theta[mapped][ulps.argmax()]


def test_gradient_is_clipped_at_max_param_change():
    """A huge positive gradient moves theta by exactly T_u*beta*max_param_change per update."""
    n = 2000
    rule = dict(T=0.0, cp=0.0, beta=1e-4, max_param_change=2.0, theta_max=50.0, tau_e=1e6, tau_g=1e6)
    spikes = list(range(0, n, 5))
    df = probe(spikes, np.full(n, 1.0), np.full(n, 1.0), float(n), theta_init=1.0, **rule)
    assert (df.g.iloc[2:] > 2.0).all()
    np.testing.assert_allclose(np.diff(df.theta.iloc[2:]), 100 * 1e-4 * 2.0, rtol=1e-12)


def test_counters_count_the_clipped_updates_and_sum_the_gradient():
    """n_upd, n_clip, g_abs after each update equal the counts and sums over the recorded g."""
    n = 3000
    rule = dict(T=0.0, cp=0.0, beta=1e-12, max_param_change=6e5, tau_e=200.0, tau_g=500.0)
    reward = np.where(np.arange(n) < 1500, 1.0, -1.0)  # g rises, then falls through 0
    df = probe(list(range(0, n, 4)), np.full(n, 1.0), reward, float(n), theta_init=4.0, **rule)
    updated = df.t_ms > 0
    g = np.where(updated, df.g, 0.0)  # a synapse that never retracts: g0 is the g it was clipped on
    assert (df.w > 0).all() and 5 < (np.abs(g) > 6e5).sum() < updated.sum() - 5
    np.testing.assert_array_equal(df.n_upd, np.cumsum(updated))
    np.testing.assert_array_equal(df.n_clip, np.cumsum(np.abs(g) > 6e5))
    np.testing.assert_allclose(df.g_abs, np.cumsum(np.abs(g)), rtol=1e-12)
    assert SporeRule.bin_metrics({"n_upd": 4.0, "n_clip": 1.0, "g_abs": 6.0}) == {
        "clipped_fraction": 0.25, "gradient_mean": 1.5}  # fmt: skip


def test_retraction_resets_and_freezes_e_and_g():
    """theta falls below 0 with e, g nonzero: at that update they reset and stay 0."""
    n = 3000
    rule = dict(T=0.0, cp=1.0, mu=-1.0, beta=1e-4, tau_e=1e5, tau_g=1e5)
    df = probe(list(range(0, n, 7)), np.full(n, -0.5), np.full(n, 1.0), float(n), theta_init=1.0, **rule)
    retracted = df.w == 0
    first = retracted.idxmax()
    assert first > 1 and retracted.iloc[first:].all()
    assert (df.e.iloc[first - 1] != 0) and (df.g.iloc[first - 1] != 0)
    assert (df.e.iloc[first:] == 0).all() and (df.g.iloc[first:] == 0).all()


def test_annealing_schedule():
    """beta(t) = beta*exp(-lambda*I*floor(t/I)): theta moves by T_u*beta(t)*clip each update."""
    n = 4000
    lam, interval_s = 0.5, 1.0
    rule = dict(
        T=0.0, cp=0.0, beta=1e-4, max_param_change=1.0, theta_max=50.0, tau_e=1e6, tau_g=1e6,
        anneal=True, anneal_lambda=lam, anneal_interval=interval_s,
    )  # fmt: skip
    df = probe(list(range(0, n, 5)), np.full(n, 1.0), np.full(n, 1.0), float(n), theta_init=1.0, **rule)
    t_s = df.t_ms.to_numpy()[3:] / 1e3
    want = 100 * 1e-4 * np.exp(-lam * interval_s * np.floor(t_s / interval_s + 1e-9))
    np.testing.assert_allclose(np.diff(df.theta.to_numpy())[2:], want, rtol=1e-9)
    assert SporeRule(**rule).beta_at(2.5) == pytest.approx(1e-4 * math.exp(-1.0))


def test_stationary_distribution_is_the_prior(on_device):
    """r = 0: theta is the AR(1) theta' = theta + a*(mu - theta) + sqrt(2*T*l)*N(0,1), a = l*c_p.

    Its stationary law is N(mu, T/(c_p*(1 - a/2))), the discrete-time form of N(mu, T/c_p).
    Samples of 2000 synapses (200 pairs of 10) at 40 update times 50 updates apart (correlation (1-a)^50 = 0.005)
    are nearly independent: n = 80000, so the mean has s.e. sd/sqrt(n) and the variance s.e.
    var*sqrt(2/n); tolerances are 4 s.e.
    """
    mu, cp, T, beta = 0.5, 2.0, 0.1, 1e-4
    rule = SporeRule(beta=beta, cp=cp, mu=mu, T=T, theta_min=-20.0, theta_max=20.0)
    a = rule.T_u * beta * cp
    n_syn, burn_in, spacing, n_samples = 2000, 600, 50, 40
    shared = SharedArrays()
    shared.array("sk_t_none", (1, 1), np.int32)
    with on_device("standalone") as run:
        defaultclock.dt = 1 * ms
        pre, post, syn = _lone_pair(shared, rule, np.full(n_syn, mu), "")
        names = [f"theta_{k}" for k in range(10)]
        mon = StateMonitor(syn, names, record=np.arange(n_syn // 10), dt=spacing * rule.T_u * ms, when="start", order=1)
        run(Network(pre, post, syn, mon), (burn_in + spacing * n_samples) * rule.T_u * ms, shared.environ())
        late = mon.t >= burn_in * rule.T_u * ms
        samples = np.concatenate([getattr(mon, name)[:, late].ravel() for name in names])
    shared.close()
    n = samples.size
    var = T / (cp * (1 - a / 2))
    assert abs(samples.mean() - mu) < 4 * math.sqrt(var / n)
    assert abs(samples.var() - var) < 4 * var * math.sqrt(2 / n)
    # the shape is Gaussian: fraction within one s.d. is 0.6827, s.e. sqrt(p(1-p)/n)
    inside = np.mean(np.abs(samples - mu) < math.sqrt(var))
    assert abs(inside - 0.682689) < 4 * math.sqrt(0.682689 * 0.317311 / n)


def test_temperature_annealing_shrinks_the_walks_step(on_device):
    """r = 0, c_p = 0: each update moves theta by sqrt(2*T(t)*T_u*beta)*N(0, 1), with
    T(t) = T*exp(-T_lambda*I*floor(t/I)); here T quarters every I = 1 s (10 updates). 2000
    synapses x 9-10 updates per interval: the step variance has s.e. var*sqrt(2/n); 4 s.e.
    The model is the stationary test's (T and its decay are run values): no build of its own."""
    T, beta, interval_s = 0.1, 1e-4, 1.0
    rule = SporeRule(beta=beta, cp=0.0, T=T, T_lambda=math.log(4.0) / interval_s, anneal_interval=interval_s,
                     theta_min=-20.0, theta_max=20.0)  # fmt: skip
    n_syn, n_updates = 2000, 30
    shared = SharedArrays()
    shared.array("sk_t_none", (1, 1), np.int32)
    with on_device("standalone") as run:
        defaultclock.dt = 1 * ms
        pre, post, syn = _lone_pair(shared, rule, np.full(n_syn, 3.0), "")  # the stationary test's model: its binary
        names = [f"theta_{k}" for k in range(10)]
        mon = StateMonitor(syn, names, record=np.arange(n_syn // 10), dt=rule.T_u * ms, when="start", order=1)
        run(Network(pre, post, syn, mon), (n_updates + 0.5) * rule.T_u * ms, shared.environ())
        t_s = np.asarray(mon.t / ms) / 1e3
        theta = np.concatenate([getattr(mon, name) for name in names])  # (synapses, records)
    shared.close()
    steps, at = np.diff(theta, axis=1), t_s[1:]  # the update at t_s[k] moved theta from record k-1 to k
    for k in range(3):
        mine = steps[:, (at > k * interval_s - 1e-9) & (at < (k + 1) * interval_s - 1e-9)].ravel()
        var = 2 * T * 0.25**k * rule.T_u * beta
        assert abs(mine.var() - var) < 4 * var * math.sqrt(2 / mine.size), (k, mine.var(), var)


@pytest.mark.parametrize(
    "bad, key",
    [
        (dict(tau_e=-1.0), "tau_e"),
        (dict(theta_min=6.0), "theta_min"),
        (dict(T=-0.1), "T"),
        (dict(cp="wide"), "cp"),
        (dict(T_u=0.0), "T_u"),
        (dict(tau_r=20.0), "tau_r"),
    ],
)
def test_bad_parameters_are_refused_naming_the_key(bad, key):
    with pytest.raises(ConfigError) as err:
        SporeRule(**bad)
    assert err.value.violations[0][0] == key


@pytest.mark.parametrize("order", ["pre-major", "reversed"])
def test_parallel_synapses_match_per_synapse_oracle(on_device, order):
    """10 parallel synapses per pair from pair accumulators equal 10 independent synapses.

    2 inputs x 2 posts x 10 synapses, distinct initial theta (some retracted), input spikes,
    post traces and a changing reward; T = 0 so the oracle of each synapse is deterministic.
    All-to-all pre-major (`connect()`) runs the per-step loop nested over pre and post
    (`vector_loops`, dense); the same pairs in reverse order run the plain loop.
    """
    n_steps, n_par = 3000, 10
    rule = SporeRule(beta=1e-4, T=0.0, cp=0.5, mu=0.2, tau_e=300.0, tau_g=5000.0, max_param_change=3.0)
    rng = np.random.default_rng(5)
    counts = (rng.random((n_steps, 2)) < 0.03).astype(np.int32)
    bap = rng.normal(0.0, 0.5, (n_steps, 2))
    reward = 1.0 + np.sin(np.arange(n_steps) / 200.0)
    theta0 = rng.uniform(-0.5, 2.0, (4, n_par))
    shared = SharedArrays()
    for name, values in (("sk_t_par_counts", counts), ("sk_t_par_bap", bap), ("sk_t_par_r", reward.reshape(-1, 1))):
        shared.array(name, values.shape, values.dtype)[:] = values
    pairs = [(0, 0), (0, 1), (1, 0), (1, 1)]  # all-to-all connections are created pre-major
    if order == "reversed":
        pairs = pairs[::-1]
    with on_device("standalone") as run:
        defaultclock.dt = 1 * ms
        pre = spike_source(2, shared.reader("sk_t_par_counts"), rule, 1.0, "sk_t_par_pre")
        post = NeuronGroup(2, "bap : 1", namespace={"sk_t_par_bap": shared.reader("sk_t_par_bap")}, name="sk_t_par_post")
        post.run_regularly("bap = sk_t_par_bap(i, t_in_timesteps, N)", when="groups", order=0)
        syn = rule.build_synapses(pre, post, on_pre=None, dt_ms=1.0, name="sk_t_par_syn", n=n_par)
        syn.namespace["sk_t_par_r"] = shared.reader("sk_t_par_r")
        if order == "pre-major":
            syn.connect()
        else:
            syn.connect(i=[i for i, _ in pairs], j=[j for _, j in pairs])
        syn.run_regularly("r = sk_t_par_r(0, t_in_timesteps, 1)", when="groups", order=5)
        for k in range(n_par):
            setattr(syn, f"theta_{k}", theta0[:, k])
        names = [f"theta_{k}" for k in range(n_par)]
        mon = StateMonitor(syn, names, record=np.arange(4), dt=rule.T_u * ms, when="start", order=1)
        run(Network(pre, post, syn, mon), n_steps * ms, shared.environ())
        assert list(zip(syn.i[:], syn.j[:])) == pairs
        got = {k: getattr(mon, f"theta_{k}")[:] for k in range(n_par)}
    shared.close()
    for p, (i, j) in enumerate(pairs):
        steps = np.repeat(np.arange(n_steps), counts[:, i])
        for k in range(n_par):
            want = _oracle(steps, bap[:, j], reward, n_steps, theta0[p, k], rule)[:, 1]
            np.testing.assert_allclose(got[k][p], want, rtol=1e-10, atol=1e-12)
    assert (theta0 < 0).any() and (theta0 > 1).any()
