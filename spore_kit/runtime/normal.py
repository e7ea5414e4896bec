"""`sk_randn()`: standard normal numbers for the rule's T_u update, fast on the standalone device.

The update draws one normal per synapse every T_u (23040 per 100 ms for reaching); Brian2's
standalone `randn` (Mersenne Twister, polar method) was the largest cost of the network. On
the standalone device `sk_randn` is Marsaglia and Tsang's ziggurat in Doornik's ZIGNOR form
(128 layers, exact tail by Marsaglia's method) on xoshiro256++, seeded from Brian2's seeded
generator, so a seed still fixes the run. The layer index and the uniform come from separate
bits of one 64-bit draw. On the runtime device it is Brian2's own `randn` (same stream as
before). Both pass the same distribution tests (tests/test_normal.py). The generator's state
is one `extern "C"` weak symbol, `sk_normal_state` (shared by every code object that draws),
so that standalone checkpoints can save and restore it (`library_state.py`).
"""

from __future__ import annotations

import numpy as np
from brian2 import DEFAULT_FUNCTIONS, Function, implementation

__all__ = ["sk_randn"]

_CPP = r"""
#include <cmath>
#include <cstdint>
extern "C" {  // the generator's state, found by its symbol for checkpoints (library_state.py)
struct sk_normal_state_t { uint64_t s[4]; int64_t seeded; };
__attribute__((weak)) sk_normal_state_t sk_normal_state = {{0, 0, 0, 0}, 0};
__attribute__((weak)) extern const int64_t sk_normal_state_size = sizeof(sk_normal_state_t);
}
namespace sk_normal {
static uint64_t* const s = sk_normal_state.s;
static double x[129], ratio[128];
static bool ready = false;  // the ziggurat's tables
static const double R = 3.442619855899, V = 9.91256303526217e-3;  // 128-layer ziggurat
static inline uint64_t rotl(uint64_t v, int k) { return (v << k) | (v >> (64 - k)); }
static inline uint64_t next() {  // xoshiro256++
    const uint64_t result = rotl(s[0] + s[3], 23) + s[0], t = s[1] << 17;
    s[2] ^= s[0]; s[3] ^= s[1]; s[1] ^= s[2]; s[0] ^= s[3]; s[2] ^= t; s[3] = rotl(s[3], 45);
    return result;
}
static inline double uniform() { return ((next() >> 11) + 0.5) * 1.1102230246251565e-16; }  // in (0, 1)
static void init() {
    for (int k = 0; k < 4 && !sk_normal_state.seeded; k++) {  // splitmix64 of draws from Brian2's seeded generator
        uint64_t z = (uint64_t)(brian::_random_generators[0].rand() * 9007199254740992.0) + 0x9E3779B97F4A7C15ULL * (k + 1);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL; z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
        s[k] = z ^ (z >> 31);
    }
    sk_normal_state.seeded = 1;
    double f = exp(-0.5 * R * R);
    x[0] = V / f; x[1] = R; x[128] = 0;
    for (int i = 2; i < 128; i++) { x[i] = sqrt(-2 * log(V / x[i - 1] + f)); f = exp(-0.5 * x[i] * x[i]); }
    for (int i = 0; i < 128; i++) ratio[i] = x[i + 1] / x[i];
    ready = true;
}
static double tail(bool negative) {  // the normal beyond R, exactly
    double a, b;
    do { a = log(uniform()) / R; b = log(uniform()); } while (-2 * b < a * a);
    return negative ? a - R : R - a;
}
static inline double draw() {
    if (!ready) init();
    for (;;) {
        const uint64_t bits = next();
        const int i = bits & 0x7F;
        const double u = 2 * (((bits >> 11) + 0.5) * 1.1102230246251565e-16) - 1;
        if (fabs(u) < ratio[i]) return u * x[i];
        if (i == 0) return tail(u < 0);
        const double z = u * x[i];
        const double f0 = exp(-0.5 * (x[i] * x[i] - z * z)), f1 = exp(-0.5 * (x[i + 1] * x[i + 1] - z * z));
        if (f1 + uniform() * (f0 - f1) < 1.0) return z;
    }
}
}
static inline double sk_randn(const int _vectorisation_idx) { return sk_normal::draw(); }
"""

_CYTHON = """
cdef double sk_randn(int _idx):
    return _randn(_idx)
"""


def _python(vectorisation_idx):
    return np.random.randn(np.size(vectorisation_idx))


sk_randn = Function(_python, arg_units=[], return_unit=1, auto_vectorise=True, stateless=False)
sk_randn = implementation("cpp", _CPP, name="sk_randn")(sk_randn)
sk_randn = implementation("cython", _CYTHON, name="sk_randn", dependencies={"_randn": DEFAULT_FUNCTIONS["randn"]})(sk_randn)
