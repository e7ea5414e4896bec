"""Stochastic neuron with double-exponential input currents (NEST `poisson_dbl_exp_neuron`).

Per step k (dt = h in ms), as the SPORE 2.14 module's `update`:

    u_r,u_f *= exp(-h/tau_r), exp(-h/tau_f); += inputs arriving now        (exc and inh)
    V = tau_f,e/(tau_f,e - tau_r,e)*(u_f,e - u_r,e) + (same inh) + input_conductance*I_e
    E_sfa -= 1e-3*h*target_rate*target_adaptation_speed
    alive (no dead time left):  rate = c_1*(V - E_sfa) + c_2*exp(c_3*(V - E_sfa))   [Hz]
        p = 1 - exp(-rate*h*1e-3); spike z = [U(0,1) <= p] if rate > 0
        on spike: D = round(dead_time/h) dead steps; E_sfa += target_adaptation_speed;
                  with_reset: V and all u := 0
    bap = z - p if alive else 0       (the "spike minus probability" trace SPORE reads)

A spike emitted in step k arrives at its targets in step k+1 (NEST's 1-step minimum delay):
synapses add w*count to `a_exc`/`a_inh`, which the next step folds into the u's.

Choices: dead_time = 0 gives Bernoulli spikes without dead time (the module's Poisson branch
passes the rate in Hz as the Poisson mean, a bug); dead_time_random is not modelled.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterator

from brian2 import NeuronGroup, ms

from spore_kit.errors import Violation
from spore_kit.schema import Schema, finite, nonnegative, positive

__all__ = ["PoissonDblExp"]


@dataclasses.dataclass(frozen=True)
class PoissonDblExp(Schema):
    """Parameters of the stochastic neuron; defaults are the NEST module's (ms, mV, Hz)."""

    tau_rise_exc: float = 2.0  # ms, rise of the excitatory input current (tau_r,e)
    tau_fall_exc: float = 20.0  # ms, decay of the excitatory input current (tau_f,e)
    tau_rise_inh: float = 1.0  # ms, rise of the inhibitory input current
    tau_fall_inh: float = 10.0  # ms, decay of the inhibitory input current
    dead_time: float = 1.0  # ms; raised to h if 0 < dead_time < h
    with_reset: bool = True  # a spike resets V and the input currents to 0
    I_e: float = 0.0  # constant input current (adds input_conductance*I_e to V)
    input_conductance: float = 1.0  # scale of I_e in V
    c_1: float = 0.0  # Hz/mV
    c_2: float = 1.238  # Hz
    c_3: float = 0.25  # 1/mV
    target_rate: float = 10.0  # Hz
    target_adaptation_speed: float = 0.0  # adaptive threshold E_sfa's speed towards target_rate (0: off)

    def check(self) -> Iterator[Violation]:
        yield from positive(self, "tau_rise_exc", "tau_fall_exc", "tau_rise_inh", "tau_fall_inh")
        yield from nonnegative(self, "dead_time", "target_rate", "target_adaptation_speed")
        yield from finite(self, "I_e", "input_conductance", "c_1", "c_2", "c_3")
        for kind in ("exc", "inh"):
            rise, fall = f"tau_rise_{kind}", f"tau_fall_{kind}"
            if getattr(self, rise) == getattr(self, fall):
                yield Violation(rise, getattr(self, rise), f"must differ from {fall}")

    def dead_steps(self, dt_ms: float) -> int:
        """Silent steps after a spike, D = round(dead_time/h), at least 1 if dead_time > 0."""
        if self.dead_time == 0:
            return 0
        return max(1, int(round(self.dead_time / dt_ms)))

    def build(self, n: int, dt_ms: float, name: str, extra_code: str = "", extra_namespace: dict | None = None) -> NeuronGroup:
        """`n` neurons; inputs go to `a_exc`/`a_inh`; `bap`, `V`, `p`, `E_sfa`, `z` are readable.

        `extra_code` runs in the same per-step code after the update (e.g. publishing `z`).
        """
        eqs = "\n".join(
            [
                "ur_e : 1", "uf_e : 1", "ur_i : 1", "uf_i : 1",
                "a_exc : 1", "a_inh : 1",
                "V : 1", "E_sfa : 1", "p : 1", "bap : 1",
                "z : integer", "dead : integer",
                "I_e : 1",
            ]
        )  # fmt: skip
        reset = ""
        if self.with_reset:
            reset = "\nur_e = ur_e*(1 - z)\nuf_e = uf_e*(1 - z)\nur_i = ur_i*(1 - z)\nuf_i = uf_i*(1 - z)\nV = V*(1 - z)"
        code = (
            "ur_e = ur_e*nk_dre + a_exc\n"
            "uf_e = uf_e*nk_dfe + a_exc\n"
            "ur_i = ur_i*nk_dri + a_inh\n"
            "uf_i = uf_i*nk_dfi + a_inh\n"
            "a_exc = 0\n"
            "a_inh = 0\n"
            "V = nk_se*(uf_e - ur_e) + nk_si*(uf_i - ur_i) + nk_gin*I_e\n"
            "E_sfa = E_sfa - nk_sfa_drift\n"
            "alive = int(dead == 0)\n"
            "rate = nk_c1*(V - E_sfa) + nk_c2*exp(nk_c3*(V - E_sfa))\n"
            "p = 1 - exp(-rate*nk_h_s)\n"
            "z = alive*int(rand() <= p)*int(rate > 0)\n"
            "bap = alive*(z - p)\n"
            "dead = dead - (1 - alive) + z*nk_dead_steps\n"
            "E_sfa = E_sfa + z*nk_tas" + reset + ("\n" + extra_code if extra_code else "")
        )
        h = dt_ms
        namespace = {
            "nk_dre": math.exp(-h / self.tau_rise_exc),
            "nk_dfe": math.exp(-h / self.tau_fall_exc),
            "nk_dri": math.exp(-h / self.tau_rise_inh),
            "nk_dfi": math.exp(-h / self.tau_fall_inh),
            "nk_se": self.tau_fall_exc / (self.tau_fall_exc - self.tau_rise_exc),
            "nk_si": self.tau_fall_inh / (self.tau_fall_inh - self.tau_rise_inh),
            "nk_gin": self.input_conductance,
            "nk_sfa_drift": 1e-3 * h * self.target_rate * self.target_adaptation_speed,
            "nk_c1": self.c_1,
            "nk_c2": self.c_2,
            "nk_c3": self.c_3,
            "nk_h_s": 1e-3 * h,
            "nk_dead_steps": self.dead_steps(h),
            "nk_tas": self.target_adaptation_speed,
            **(extra_namespace or {}),
        }
        group = NeuronGroup(n, eqs, threshold="z > 0", reset="", namespace=namespace, name=name)
        group.I_e = self.I_e
        group.run_regularly(code, dt=dt_ms * ms, when="groups", order=0, name=f"{name}_step")
        return group
