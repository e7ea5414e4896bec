"""`sk_randn()`: standard normal numbers for the rule's T_u update, fast on the standalone device.

The update draws one normal per synapse every T_u (23040 per 100 ms for reaching); Brian2's
standalone `randn` (Mersenne Twister, polar method) was the largest cost of the network. On
the standalone device `sk_randn` is Marsaglia and Tsang's ziggurat in Doornik's ZIGNOR form
(128 layers, exact tail by Marsaglia's method), drawn 256 at a time in four xoshiro256++
streams side by side (vector instructions: the layer index from bits 0-6 of a lane's 64-bit
draw, the uniform from bits 12-63); the ~1.2% of attempts outside their layer's core finish
(wedge test, tail, or a new attempt) on a fifth, scalar stream. All five are seeded from
Brian2's seeded generator, so a seed still fixes the run. On the runtime device it is Brian2's
own `randn`. Both pass the same distribution tests (tests/test_normal.py). The generator's
state, the normals drawn but not yet handed out included, is one `extern "C"` weak symbol,
`sk_normal_state` (shared by every code object that draws), so that standalone checkpoints
save and restore it exactly (`library_state.py`).
"""

from __future__ import annotations

import numpy as np
from brian2 import DEFAULT_FUNCTIONS, Function, implementation

from spore_kit.runtime.templating import render

__all__ = ["sk_randn"]


def _python(vectorisation_idx):
    return np.random.randn(np.size(vectorisation_idx))


sk_randn = Function(_python, arg_units=[], return_unit=1, auto_vectorise=True, stateless=False)
sk_randn = implementation("cpp", render("sk_randn.cpp"), name="sk_randn")(sk_randn)
sk_randn = implementation("cython", render("sk_randn.cython"), name="sk_randn", dependencies={"_randn": DEFAULT_FUNCTIONS["randn"]})(sk_randn)
