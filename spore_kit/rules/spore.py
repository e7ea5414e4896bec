"""SPORE: reward-based synaptic sampling (Kappel et al. 2018), as in the SPORE 2.14 NEST module.

Symbols follow Kaiser et al. 2019, Eqs. (5)-(8). Per synapse i, with dt = h (1 ms):

    y(t)    PSP trace of the presynaptic train, psp_scale * (f - d), tau_r / tau_m
    e_i     e <- e*exp(-h/tau_e) + w_i * y * (z_post - rho_post*h)        (Eq. 5, per-step sum)
    g_i     g <- g*exp(-h/tau_g) + r * e_i                                (Eq. 6, per-step sum)
    theta_i every T_u on the absolute grid t = n*T_u, n >= 1:              (Eq. 7)
            theta += T_u*beta*(cp*(mu - theta) + clip(c_g*g, +-max_param_change))
                     + sqrt(2*T*T_u*beta)*N(0, 1),   clipped to [theta_min, theta_max]
    w_i     w0*exp(theta - theta0) if theta >= 0 else 0                   (Eq. 8, module's >=)

Update semantics are the module's (`synaptic_sampling_rewardgradient_synapse`): e and g are
per-step sums without a factor h; the post neuron publishes `bap` = spike minus spike
probability each step (0 while dead); on retraction (w becomes 0, or is 0 at t = 0) e and g are
reset and stay frozen; a spike is transmitted with weight w (w >= 0 by construction).
Parallel synapses of a pair are computed from exact per-pair accumulators (see
`synapse_equations`), so per-step work scales with pairs, not synapses.

Choices where the module and the paper differ or the module has artefacts:
- y is one trace per presynaptic neuron (the paper's definition), kept by the presynaptic
  group and shared by all its synapses. The module keeps it per synapse, resets it on
  retraction and lets it count spikes without decay while retracted, so a reforming synapse
  sees a transient of all spikes it missed; that quirk is not reproduced. The module's
  psp_cutoff_amplitude (f < cutoff after decay sets f = d = 0) applies to the shared trace.
- Learning-rate annealing (paper, Sec. 2.3): beta(t) = beta * exp(-lambda * I * floor(t / I)),
  I = anneal_interval, i.e. d beta/dt = -lambda*beta applied every I. The module has none.
- Temperature annealing (`T_lambda` > 0, off by default; the paper names it untested, Sec. 2.3):
  T(t) = T * exp(-T_lambda * I * floor(t / I)) on the learning rate's grid I.
- Reward baseline (`baseline_tau` > 0, off by default; not in the module): the synapses see
  r - r_bar with r_bar a running mean of the delivered reward (`reward_code`).
- NEST plumbing (bap/dopa trace ids, reward_transmitter) has no counterpart: the reward is the
  shared variable `r` of the synapses, the post trace the variable `bap` of the post group.
"""

from __future__ import annotations

import dataclasses
import logging
import math
from collections.abc import Callable, Iterator, Sequence

import numpy as np
import pandas as pd
from brian2 import Network, NeuronGroup, StateMonitor, Synapses, ms, second

from spore_kit.errors import Violation
from spore_kit.runtime.normal import sk_randn
from spore_kit.runtime.vector_loops import element_wise
from spore_kit.registry import register
from spore_kit.rules.base import Rule, baseline_reward_code, plastic_synapses, summed_weight
from spore_kit.rules.weight_map import sk_kept, sk_weight
from spore_kit.schema import Schema, nonnegative, ordered, positive, finite

__all__ = ["SporeRule", "probe", "weight_of", "weight_constants", "WEIGHT_NAMESPACE"]

logger = logging.getLogger(__name__)


def weight_of(theta: str) -> str:
    """Eq. 8 as Brian2 code: w = w0*exp(theta - theta0) if theta >= 0 else 0 (reads `weight_constants`)."""
    return f"sk_weight({theta}, sk_w0, sk_theta0)"


def weight_constants(w0: float, theta0: float) -> dict[str, float]:
    """The numbers `weight_of` reads (run values of the synapses); its function `sk_weight` is
    `WEIGHT_NAMESPACE`."""
    return {"sk_w0": w0, "sk_theta0": theta0}


WEIGHT_NAMESPACE = {"sk_weight": sk_weight, "sk_kept": sk_kept}


@register("synapse", "spore")
@dataclasses.dataclass(frozen=True)
class SporeRule(Schema, Rule):
    """Parameters of the SPORE synapse; defaults are the NEST module's (times in ms).

    The paper's values (T = 0.1, beta = 1e-7, theta in [-2, 5], tau_g = 50 s, per-task tau_e
    and cp) are set by the experiment configs, not here.
    """

    beta: float = 5e-8  # learning rate beta, per ms (module: learning_rate)
    tau_e: float = 1000.0  # eligibility time constant tau_e, ms (module: episode_length)
    tau_g: float = 50000.0  # reward-gradient time constant tau_g, ms (module: integration_time)
    tau_r: float = 2.0  # PSP rise time constant, ms (module: psp_tau_rise)
    tau_m: float = 20.0  # PSP fall time constant, ms (module: psp_tau_fall)
    psp_cutoff: float = 1e-4  # PSP reset threshold on f (module: psp_cutoff_amplitude)
    T: float = 0.1  # temperature T_theta (module: temperature)
    T_g: float = 0.0  # gradient noise temperature (module: gradient_noise)
    theta_min: float = -2.0  # module: min_param
    theta_max: float = 5.0  # module: max_param
    max_param_change: float = 40.0  # clip of c_g*g, Delta theta_max
    c_e: float = 0.0  # direct gradient rate (module: direct_gradient_rate)
    theta0: float = 3.0  # mapping offset theta_0 (module: parameter_mapping_offset)
    w0: float = 1.0  # weight scale w_0 (module: weight_scale)
    T_u: float = 100.0  # weight update interval, ms (module: weight_update_interval)
    c_g: float = 1.0  # gradient scale (module: gradient_scale)
    mu: float = 0.0  # prior mean (module: prior_mean)
    cp: float = 1.0  # prior precision c_p (module: prior_precision)
    simulate_retracted: bool = False  # keep integrating e, g of synapses with w = 0
    delete_retracted: bool = False  # freeze a synapse for good at its first update with w = 0
    anneal: bool = False  # learning-rate annealing (paper Sec. 2.3)
    anneal_lambda: float = 8.5e-5  # lambda, per second
    anneal_interval: float = 600.0  # I, seconds between annealing steps
    baseline_tau: float = 0.0  # s; > 0: learn from r - r_bar, r_bar the running mean of r (off: the module)
    T_lambda: float = 0.0  # per second; > 0: T decays as T*exp(-T_lambda*I*floor(t/I)), I = anneal_interval (0: constant T)

    def check(self) -> Iterator[Violation]:
        yield from positive(self, "tau_e", "tau_g", "tau_r", "tau_m", "T_u", "w0", "anneal_interval")
        yield from nonnegative(self, "beta", "psp_cutoff", "T", "T_g", "max_param_change", "cp")
        yield from nonnegative(self, "anneal_lambda", "baseline_tau", "T_lambda")
        yield from finite(self, "c_e", "theta0", "c_g", "mu", "theta_min", "theta_max")
        yield from ordered(self, "theta_min", "theta_max")
        if self.tau_r == self.tau_m:
            yield Violation("tau_r", self.tau_r, "must differ from tau_m (PSP scale tau_m/(tau_m - tau_r))")

    period_key = "synapse.T_u"

    @property
    def update_period_ms(self) -> float:
        return self.T_u

    def learning_rate(self, t_s: float) -> float:
        return float(self.beta_at(t_s))

    def frozen(self) -> "SporeRule":
        """beta = 0: theta and w stay, the rest runs as before (same random streams)."""
        return dataclasses.replace(self, beta=0.0)

    def beta_at(self, t_s: float | np.ndarray) -> float | np.ndarray:
        """The annealed learning rate beta(t) in force at simulated time t (s)."""
        if not self.anneal:
            return self.beta + 0 * np.asarray(t_s)
        steps = np.floor(np.asarray(t_s) / self.anneal_interval + 1e-9)
        return self.beta * np.exp(-self.anneal_lambda * self.anneal_interval * steps)

    def reward_code(self, source: str, interval_ms: float) -> str:
        """r from the delivered reward, minus its running mean with `baseline_tau` > 0 (the reward
        baseline Kaiser et al. 2019 name as future work: `base.baseline_reward_code`)."""
        return baseline_reward_code(source, interval_ms, self.baseline_tau)

    # --- per-bin diagnostics: how often the gradient term is clipped -------------------------

    counters = ("n_upd", "n_clip", "g_abs")  # per pair, summed over its synapses, never reset
    scratch = ("gnoise", "noise")  # the normals of the next update (`draw_code`)
    compiled = ("baseline_tau",)  # the baseline's rate is compiled in (`base.baseline_reward_code`)

    @staticmethod
    def bin_metrics(delta: dict[str, float]) -> dict[str, float]:
        """From the counters' increase over a bin: clipped_fraction (theta updates with
        |c_g g| > max_param_change, of all updates) and gradient_mean (mean |c_g g|)."""
        n = delta["n_upd"]
        if n <= 0:
            return {}
        return {"clipped_fraction": delta["n_clip"] / n, "gradient_mean": delta["g_abs"] / n}

    # --- presynaptic side: the shared PSP trace y -------------------------------------------

    pre_equations = "f_psp : 1\nd_psp : 1\ny : 1"

    def pre_code(self, spikes: str) -> str:
        """Per-step update of the presynaptic trace; `spikes` is this step's spike count.

        y_k is read by the synapses in step k; a spike in step k first contributes in k+1.
        """
        return "\n".join(
            [
                "f_dec = f_psp*sk_fu",
                "d_dec = d_psp*sk_du",
                "y = sk_psp_scale*(f_dec - d_dec)",
                "keep = int(f_dec >= sk_psp_cutoff)",
                f"f_psp = f_dec*keep + {spikes}",
                f"d_psp = d_dec*keep + {spikes}",
            ]
        )

    def pre_constants(self, dt_ms: float) -> dict[str, float]:
        return {
            "sk_fu": math.exp(-dt_ms / self.tau_m),
            "sk_du": math.exp(-dt_ms / self.tau_r),
            "sk_psp_scale": self.tau_m / (self.tau_m - self.tau_r),
            "sk_psp_cutoff": self.psp_cutoff,
        }

    # --- the synapses of one pre/post pair ---------------------------------------------------
    #
    # The n parallel synapses of a pair share y_pre and bap_post, and w_s is constant between
    # updates, so (m = steps since the last update, e0/g0 the values then, P = eu^m):
    #     e_s = P*e0_s + w_s*E,          E <- eu*E + y*bap
    #     g_s = gu^m*g0_s + e0_s*A + w_s*B,   A <- gu*A + r*P,   B <- gu*B + r*E
    # exactly (up to rounding). Per step only the pair's E, A, B, P change; the per-synapse
    # e, g, theta, w are materialised every T_u. Updates lie on the absolute grid from t = 0,
    # so m is always T_u/h there. One Brian2 synapse is one pair; its n synapses are the
    # suffixed variables theta_s, w_s, e0_s, g0_s (s = 0..n-1); W = sum_s w_s is transmitted.
    # P and A depend on neither pre nor post (r is global): they are shared, one value for all
    # pairs, so a step moves E and B only (Brian2 computes shared statements first, once).

    def synapse_equations(self, n: int) -> str:
        lines = ["E : 1", "A : 1 (shared)", "B : 1", "P : 1 (shared)", "W : 1", "r : 1 (shared)"]
        lines += [f"{c} : 1" for c in self.counters]
        if self.baseline_tau > 0:
            lines.append("r_bar : 1 (shared)")
        if self.c_e != 0:
            lines += ["Ad : 1 (shared)", "Bd : 1"]  # undecayed sums of r*P and r*E for the direct term
        per = ["theta", "w", "e0", "g0"] + (["deleted"] if self.delete_retracted else [])
        per += self._noises()
        lines += [f"{v}_{s} : 1" for s in range(n) for v in per]
        return "\n".join(lines)

    def step_code(self) -> str:
        """Per-step pair accumulators (Eqs. 5-6)."""
        lines = ["P = P*sk_eu", "A = sk_gu*A + r*P"] + (["Ad = Ad + r*P"] if self.c_e != 0 else [])
        lines += ["E = sk_eu*E + y_pre*bap_post", "B = sk_gu*B + r*E"] + (["Bd = Bd + r*E"] if self.c_e != 0 else [])
        return "\n".join(lines)

    def _update_one(self, s: int) -> list[str]:
        """theta_s and w_s at a T_u update (Eqs. 7-8), from the pair's accumulators."""
        th, w, e0, g0 = (f"{v}_{s}" for v in ("theta", "w", "e0", "g0"))
        upd = "upd" + (f"*(1 - deleted_{s})" if self.delete_retracted else "")
        g_new = f"sk_gu_u*{g0} + {e0}*A_u + {w}*B"
        if self.T_g > 0 and not self.simulate_retracted:
            # the module neither decays nor integrates g of a retracted synapse
            g_new = f"{g0} + int({w} > 0)*({g_new} - {g0})"
        lines = [f"e_now = P_u*{e0} + {w}*E", f"g_now = {g_new}"]
        if self.T_g > 0:
            lines.append(f"g_now = g_now + {upd}*sqrt(2*sk_T_g*lr)*gnoise_{s}")
        lines += ["n_upd = n_upd + upd", "n_clip = n_clip + upd*int(abs(sk_c_g*g_now) > sk_dmax)",
                  "g_abs = g_abs + upd*abs(sk_c_g*g_now)"]
        drift = "lr*(sk_cp*(sk_mu - th_old) + clip(sk_c_g*g_now, -sk_dmax, sk_dmax))"
        if self.c_e != 0:
            drift += f" + beta_t*sk_c_e*({e0}*Ad_u + {w}*Bd)"
        lines += [
            f"th_old = {th}",
            f"{th} = {upd}*clip(th_old + {drift} + sqrt(2*T_t*lr)*noise_{s}, sk_theta_min, sk_theta_max)"
            f" + (1 - {upd})*th_old",
            f"w_old = {w}",
            f"{w} = {weight_of(th)}",
        ]
        if not self.simulate_retracted:
            lines += [
                f"kept = sk_kept({w}, w_old, upd)",
                "e_now = e_now*kept",
                "g_now = g_now*kept",
            ]
        if self.delete_retracted:
            lines.append(f"deleted_{s} = deleted_{s} + (1 - deleted_{s})*int({w} == 0)")
        lines += [f"{e0} = e_now", f"{g0} = g_now"]
        return lines

    def _noises(self) -> list[str]:
        """The normals of one synapse's update (of g with T_g > 0, of theta), in drawing order."""
        return (["gnoise"] if self.T_g > 0 else []) + ["noise"]

    def draw_code(self, n: int) -> str:
        """The normals of every synapse's next update, drawn in their own pass (pair by pair, then
        synapse by synapse, the order the update reads them), so that the update has no call
        that keeps state and compiles to vector instructions."""
        return "\n".join(f"{name}_{s} = sk_randn()" for s in range(n) for name in self._noises())

    def update_code(self, n: int) -> str:
        """The T_u update of every synapse of a pair, then fresh accumulators (the shared ones
        first: Brian2 writes shared variables before any per-pair one)."""
        fresh = {"P": 1, "A": 0} | ({"Ad": 0} if self.c_e != 0 else {})  # shared accumulators, their values after
        lines = [f"{v}_u = {v}" for v in fresh] + [f"{v} = {value}" for v, value in fresh.items()]
        lines += [
            "beta_t = sk_beta*exp(-sk_anneal*timestep(t, sk_anneal_s*second))",
            "lr = sk_T_u*beta_t",
            "T_t = sk_T*exp(-sk_T_anneal*timestep(t, sk_anneal_s*second))",
            "upd = int(t > 0*second)",
        ]
        for s in range(n):
            lines += self._update_one(s)
        lines.append(f"W = {summed_weight(n)}")
        lines += ["E = 0", "B = 0"] + (["Bd = 0"] if self.c_e != 0 else [])
        return "\n".join(lines)

    def synapse_constants(self, dt_ms: float) -> dict[str, float]:
        """The numbers the synapse code reads: run values (`run_values`), so that another value
        of a parameter runs the same binary."""
        steps = round(self.T_u / dt_ms)
        return {
            "sk_eu": math.exp(-dt_ms / self.tau_e),
            "sk_gu": math.exp(-dt_ms / self.tau_g),
            "sk_gu_u": math.exp(-dt_ms / self.tau_g) ** steps,
            "sk_beta": self.beta,
            "sk_anneal": self.anneal_lambda * self.anneal_interval if self.anneal else 0.0,
            "sk_anneal_s": self.anneal_interval,
            "sk_T_u": self.T_u,
            "sk_T": self.T,
            "sk_T_anneal": self.T_lambda * self.anneal_interval,
            "sk_T_g": self.T_g,
            "sk_cp": self.cp,
            "sk_mu": self.mu,
            "sk_c_g": self.c_g,
            "sk_c_e": self.c_e,
            "sk_dmax": self.max_param_change,
            "sk_theta_min": self.theta_min,
            "sk_theta_max": self.theta_max,
            **weight_constants(self.w0, self.theta0),
        }

    def build_synapses(self, source: NeuronGroup, target: NeuronGroup, *, on_pre: str | None, dt_ms: float,
                       name: str, n: int = 1, model_extra: str = "") -> Synapses:  # fmt: skip
        """Plastic synapses source -> target, `n` per Brian2 synapse (pair), updates scheduled.

        The source must carry `y` (see `pre_equations`), the target `bap`; `on_pre` may use
        `W`, the pair's summed weight. Connect afterwards, then set `theta_s` (s < n); every
        w_s is mapped from theta_s at t = 0.
        """
        if not math.isclose(self.T_u / dt_ms, round(self.T_u / dt_ms)):
            raise ValueError(f"T_u={self.T_u} ms is not a multiple of dt={dt_ms} ms")
        syn = plastic_synapses(source, target, [self.synapse_equations(n), model_extra], self.synapse_constants(dt_ms),
                               {**WEIGHT_NAMESPACE, "sk_randn": sk_randn}, on_pre=on_pre, name=name)  # fmt: skip
        # both write only the pair's own variables; the per-step code reads the pair's neurons
        syn.run_regularly(self.step_code(), dt=dt_ms * ms, when="groups", order=10, name=f"{name}_step",
                          codeobj_class=element_wise(dense=True))  # fmt: skip
        syn.run_regularly(self.draw_code(n), dt=self.T_u * ms, when="start", order=-1, name=f"{name}_draw")
        syn.run_regularly(self.update_code(n), dt=self.T_u * ms, when="start", order=0, name=f"{name}_update",
                          codeobj_class=element_wise())  # fmt: skip
        return syn


Trace = Callable[[int], float] | Sequence[float] | np.ndarray


def _per_step(values: Trace, n_steps: int, what: str) -> np.ndarray:
    """A trace given as a callable of the step index k or as an array, as float64 (n_steps, 1)."""
    if callable(values):
        arr = np.array([values(k) for k in range(n_steps)], dtype=np.float64)
    else:
        arr = np.asarray(values, dtype=np.float64)
        if arr.shape != (n_steps,):
            raise ValueError(f"{what}: expected {n_steps} values (one per step), got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{what}: values must be finite")
    return np.ascontiguousarray(arr.reshape(n_steps, 1))


def probe(
    pre_spikes_ms: Sequence[float],
    post_trace: Trace,
    reward: Trace,
    duration_ms: float,
    *,
    theta_init: float = 0.0,
    dt_ms: float = 1.0,
    **params: object,
) -> pd.DataFrame:
    """Run ONE Brian2 SPORE synapse open loop and return its state at every weight update.

    It uses the same presynaptic group and synapse model as the networks. A presynaptic spike
    at time t falls in step k = round(t/dt) and first contributes to y in step k+1.

    Args:
        pre_spikes_ms: presynaptic spike times (ms); repeated times are multiple spikes.
        post_trace: the post neuron's `bap` (spike minus probability) per step k.
        reward: the global reward r per step k.
        duration_ms: simulated time; updates at t = 0, T_u, ... < duration_ms are reported.
        theta_init: initial theta.
        dt_ms: time step h.
        **params: `SporeRule` fields.

    Returns:
        DataFrame with one row per weight update: t_ms, theta, w, e, g and the rule's
        counters (`SporeRule.counters`) after it.
    """
    from spore_kit.neurons.spike_source import single_synapse, spike_counts

    rule = SporeRule(**params)
    n_steps = int(round(duration_ms / dt_ms))
    pre, target, syn = single_synapse(rule, spike_counts(pre_spikes_ms, n_steps, dt_ms), "bap : 1",
                                      _per_step(post_trace, n_steps, "post_trace"),
                                      _per_step(reward, n_steps, "reward"), dt_ms)  # fmt: skip
    syn.theta_0 = theta_init
    names = ["theta_0", "w_0", "e0_0", "g0_0", *rule.counters]
    mon = StateMonitor(syn, names, record=0, dt=rule.T_u * ms, when="start", order=1)
    net = Network(pre, target, syn, mon)
    net.run(n_steps * dt_ms * ms, namespace={})
    return pd.DataFrame(
        {
            "t_ms": np.round(np.asarray(mon.t / ms) / dt_ms) * dt_ms,  # on the step grid
            "theta": mon.theta_0[0],
            "w": mon.w_0[0],
            "e": mon.e0_0[0],
            "g": mon.g0_0[0],
            **{c: getattr(mon, c)[0] for c in rule.counters},
        }
    )
