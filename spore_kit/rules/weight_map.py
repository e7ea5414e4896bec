"""Eq. 8 as a Brian2 function: w = w0*exp(theta - theta0) if theta >= 0 else 0; and the test
for a synapse that retracts at an update.

On the standalone device the exponential is `sk_exp`, spore-kit's own: branch-free, so that the
T_u update of all synapses compiles to vector instructions (4 at a time on AVX2; libm's `exp`
is a call per synapse and was a fifth of reaching's network time). It is within 1.1 ulp of the
exact value (tests/test_spore_rule.py) and the same on every machine and libc. The
runtime device and `weights` use libm's and numpy's exp, so their w may differ from the
standalone network's in the last bit.
"""

from __future__ import annotations

import numpy as np
from brian2 import Function, implementation

from spore_kit.rules.theta_to_w import weights
from spore_kit.runtime.templating import render

__all__ = ["sk_weight", "sk_kept", "weights"]


def _kept(w, w_old, upd) -> np.ndarray:
    """0 where a synapse retracts at this update (w becomes 0, or is 0 at the first update), else 1."""
    return np.where((np.asarray(w) == 0) & ((np.asarray(w_old) > 0) | (np.asarray(upd) == 0)), 0.0, 1.0)


sk_weight = Function(weights, arg_units=[1, 1, 1], return_unit=1, arg_types=["float", "float", "float"],
                     return_type="float", stateless=True)  # fmt: skip
sk_weight = implementation("cpp", render("sk_weight.cpp"), name="sk_weight")(sk_weight)
sk_weight = implementation("cython", render("sk_weight.cython"), name="sk_weight")(sk_weight)

sk_kept = Function(_kept, arg_units=[1, 1, 1], return_unit=1, arg_types=["float", "float", "integer"],
                   return_type="float", stateless=True)  # fmt: skip
sk_kept = implementation("cpp", render("sk_kept.cpp"), name="sk_kept")(sk_kept)
sk_kept = implementation("cython", render("sk_kept.cython"), name="sk_kept")(sk_kept)
