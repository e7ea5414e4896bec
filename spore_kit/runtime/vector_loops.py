"""Per-element loops that the C++ compiler turns into vector instructions (standalone device).

Brian2's loop over a group's elements reads and writes each variable through its own pointer;
with the ~50 arrays of a SPORE update, gcc would need over a thousand run-time alias checks to
vectorise it and keeps it scalar. This code object class compiles the same loop with `#pragma
GCC ivdep`, the promise that no iteration depends on another. It holds for code that writes only
the group's own per-element variables (each iteration its own element) and reads anything else,
as a plastic rule's per-step accumulators and T_u update do; it does not hold for code that
writes another group's variables (several synapses may share a target), which must not use it.

`element_wise(dense=True)`, for synapses: where they connect every pre to every post neuron,
pre-major (the network's `connect()`), the loop runs over the pre neurons around one over the post
neurons (`templates/dense_pairs/`), so the per-step code reads the neurons' variables without
gathers, with the same arithmetic per pair: SPORE's per-step code and the whole step of the rules
that learn w use it (`benchmarks/dense_pairs.py`). Other connectivity takes the plain loop.
"""

from __future__ import annotations

import brian2
from brian2.devices.cpp_standalone.codeobject import CPPStandaloneCodeObject
from brian2.devices.cpp_standalone.device import CPPStandaloneDevice

__all__ = ["element_wise"]

_TEMPLATES = CPPStandaloneCodeObject.templater.derive("spore_kit.runtime", templates_dir="templates")


class ElementWiseCodeObject(CPPStandaloneCodeObject):
    """Brian2's standalone code object, its `stateupdate` loop marked independent."""

    templater = _TEMPLATES


class DensePairsCodeObject(CPPStandaloneCodeObject):
    """`ElementWiseCodeObject`'s loop, nested over pre and post where the synapses are all-to-all."""

    templater = _TEMPLATES.derive("spore_kit.runtime", templates_dir="templates/dense_pairs")


def element_wise(dense: bool = False):
    """`codeobj_class` for a `run_regularly` whose code writes only its own group's per-element
    variables: the independent loop on the standalone device (for synapses, `dense`: nested over
    pre and post where they connect all-to-all), Brian2's default elsewhere."""
    if not isinstance(brian2.get_device(), CPPStandaloneDevice):
        return None
    return DensePairsCodeObject if dense else ElementWiseCodeObject
