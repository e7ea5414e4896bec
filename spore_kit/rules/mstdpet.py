"""MSTDPET: reward-modulated STDP with an eligibility trace (Florian 2007, Sec. 4.2).

MSTDP's pairing term zeta_ij(t) (`mstdp`) feeds an eligibility trace z_ij that the reward
reads, so that a reward arriving up to ~tau_z after a pairing still credits it:

    z_ij(t) = z_ij(t - h) * exp(-h/tau_z) + zeta_ij(t) / tau_z
    w_ij <- w_ij + gamma * h * r(t) * z_ij(t),   clipped to [Wmin, Wmax]

(tau_z dz/dt = -z + zeta on the step grid; times in ms, so gamma is per ms of reward.) With
tau_z -> 0 it is MSTDP. `tests/test_mstdp.py` checks it against a numpy implementation of these
equations.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterator

from spore_kit.errors import Violation
from spore_kit.registry import register
from spore_kit.rules.mstdp import Mstdp
from spore_kit.schema import positive

__all__ = ["Mstdpet"]


@register("synapse", "mstdpet")
@dataclasses.dataclass(frozen=True)
class Mstdpet(Mstdp):
    """Parameters of MSTDPET (Florian 2007's symbols and values; times in ms)."""

    tau_z: float = 25.0  # ms, tau_z of the eligibility trace z

    state = ("P_minus", "z_e")  # per pair: the post trace P- and the eligibility z

    def check(self) -> Iterator[Violation]:
        yield from super().check()
        yield from positive(self, "tau_z")

    def weight_change(self) -> list[str]:
        """Brian2 code of the step's dw: zeta into the eligibility trace, gamma*h*r*z."""
        return ["z_e = z_e*sk_z_decay + zeta*sk_z_in", "dw = sk_gamma_h*r*z_e"]

    def constants(self, dt_ms: float) -> dict[str, float]:
        return {**super().constants(dt_ms), "sk_z_decay": math.exp(-dt_ms / self.tau_z), "sk_z_in": 1.0 / self.tau_z,
                "sk_gamma_h": self.gamma * dt_ms}  # fmt: skip
