"""Eq. 8 as a Brian2 function: w = w0*exp(theta - theta0) if theta >= 0 else 0.

A function rather than the expression `w0*exp(theta - theta0)*int(theta >= 0)`, so that the
exponential is computed only where theta >= 0 (half of a learned reaching network's 23 040
synapses are retracted, docs/research-notes.md, note 5); where it is computed, it is the same
product, bit for bit.
"""

from __future__ import annotations

import numpy as np
from brian2 import Function, implementation

__all__ = ["sk_weight", "weights"]

_CPP = """
static inline double sk_weight(const double theta, const double w0, const double theta0) {
    return theta >= 0 ? w0 * exp(theta - theta0) : 0.0;
}
"""

_CYTHON = """
cdef double sk_weight(double theta, double w0, double theta0):
    return w0 * exp(theta - theta0) if theta >= 0 else 0.0
"""


def weights(theta, w0: float, theta0: float) -> np.ndarray:
    """Eq. 8 on arrays (float64), as the tables' readers derive w from a stored theta."""
    theta = np.asarray(theta, dtype=np.float64)
    with np.errstate(over="ignore"):
        return np.where(theta >= 0, w0 * np.exp(theta - theta0), 0.0)


sk_weight = Function(weights, arg_units=[1, 1, 1], return_unit=1, arg_types=["float", "float", "float"],
                     return_type="float", stateless=True)  # fmt: skip
sk_weight = implementation("cpp", _CPP, name="sk_weight")(sk_weight)
sk_weight = implementation("cython", _CYTHON, name="sk_weight")(sk_weight)
