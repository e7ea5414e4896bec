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

__all__ = ["sk_weight", "sk_kept", "weights"]

# exp(x) = 2^k exp(r): k the integer nearest x/ln2, r = x - k ln2 with ln2 in two parts (Cody and
# Waite), |r| <= ln2/2; exp(r) by its Taylor series to r^13 (the truncation is below 2^-60
# relative); 2^k built in the exponent bits through 1.5*2^52, whose double holds k in its low
# bits. x is clamped to [-708, 709], where 2^k is a normal double. Every step is an explicit
# fused multiply-add, so that -ffast-math (Brian2's flags) cannot reassociate the reduction and
# the result does not depend on the compiler's contraction choices.
_CPP_WEIGHT = """
static inline double sk_exp(double x) {
    x = x < -708.0 ? -708.0 : (x > 709.0 ? 709.0 : x);
    const double k = __builtin_nearbyint(x * 1.4426950408889634);
    const double r = __builtin_fma(-k, 1.90821492927058770002e-10, __builtin_fma(-k, 6.93147180369123816490e-01, x));
    double p = 1.0 / 6227020800.0;
    p = __builtin_fma(p, r, 1.0 / 479001600.0);
    p = __builtin_fma(p, r, 1.0 / 39916800.0);
    p = __builtin_fma(p, r, 1.0 / 3628800.0);
    p = __builtin_fma(p, r, 1.0 / 362880.0);
    p = __builtin_fma(p, r, 1.0 / 40320.0);
    p = __builtin_fma(p, r, 1.0 / 5040.0);
    p = __builtin_fma(p, r, 1.0 / 720.0);
    p = __builtin_fma(p, r, 1.0 / 120.0);
    p = __builtin_fma(p, r, 1.0 / 24.0);
    p = __builtin_fma(p, r, 1.0 / 6.0);
    p = __builtin_fma(p, r, 0.5);
    p = __builtin_fma(p, r, 1.0);
    p = __builtin_fma(p, r, 1.0);
    const double shifted = k + 6755399441055744.0;
    unsigned long long bits;
    __builtin_memcpy(&bits, &shifted, 8);
    bits = (bits + 1023) << 52;
    double scale;
    __builtin_memcpy(&scale, &bits, 8);
    return p * scale;
}
static inline double sk_weight(const double theta, const double w0, const double theta0) {
    const double w = w0 * sk_exp(theta - theta0);
    return theta >= 0 ? w : 0.0;
}
"""

_CPP_KEPT = """
static inline double sk_kept(const double w, const double w_old, const long long upd) {
    return (w == 0 && (w_old > 0 || upd == 0)) ? 0.0 : 1.0;
}
"""

_CYTHON_WEIGHT = """
cdef double sk_weight(double theta, double w0, double theta0):
    return w0 * exp(theta - theta0) if theta >= 0 else 0.0
"""

_CYTHON_KEPT = """
cdef double sk_kept(double w, double w_old, long upd):
    return 0.0 if (w == 0 and (w_old > 0 or upd == 0)) else 1.0
"""


def weights(theta, w0: float, theta0: float) -> np.ndarray:
    """Eq. 8 on arrays (float64), as the tables' readers derive w from a stored theta."""
    theta = np.asarray(theta, dtype=np.float64)
    with np.errstate(over="ignore"):
        return np.where(theta >= 0, w0 * np.exp(theta - theta0), 0.0)


def _kept(w, w_old, upd) -> np.ndarray:
    """0 where a synapse retracts at this update (w becomes 0, or is 0 at the first update), else 1."""
    return np.where((np.asarray(w) == 0) & ((np.asarray(w_old) > 0) | (np.asarray(upd) == 0)), 0.0, 1.0)


sk_weight = Function(weights, arg_units=[1, 1, 1], return_unit=1, arg_types=["float", "float", "float"],
                     return_type="float", stateless=True)  # fmt: skip
sk_weight = implementation("cpp", _CPP_WEIGHT, name="sk_weight")(sk_weight)
sk_weight = implementation("cython", _CYTHON_WEIGHT, name="sk_weight")(sk_weight)

sk_kept = Function(_kept, arg_units=[1, 1, 1], return_unit=1, arg_types=["float", "float", "integer"],
                   return_type="float", stateless=True)  # fmt: skip
sk_kept = implementation("cpp", _CPP_KEPT, name="sk_kept")(sk_kept)
sk_kept = implementation("cython", _CYTHON_KEPT, name="sk_kept")(sk_kept)
