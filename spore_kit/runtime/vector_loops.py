"""Per-element loops that the C++ compiler turns into vector instructions (standalone device).

Brian2's loop over a group's elements reads and writes each variable through its own pointer;
with the ~50 arrays of a SPORE update, gcc would need over a thousand run-time alias checks to
vectorise it and keeps it scalar. This code object class compiles the same loop with `#pragma
GCC ivdep`, the promise that no iteration depends on another. It holds for code that writes only
the group's own per-element variables (each iteration its own element) and reads anything else,
as a plastic rule's per-step accumulators and T_u update do; it does not hold for code that
writes another group's variables (several synapses may share a target), which must not use it.
"""

from __future__ import annotations

import brian2
from brian2.devices.cpp_standalone.codeobject import CPPStandaloneCodeObject
from brian2.devices.cpp_standalone.device import CPPStandaloneDevice

__all__ = ["element_wise"]


class ElementWiseCodeObject(CPPStandaloneCodeObject):
    """Brian2's standalone code object, its `stateupdate` loop marked independent."""

    templater = CPPStandaloneCodeObject.templater.derive("spore_kit.runtime", templates_dir="templates")


def element_wise():
    """`codeobj_class` for a `run_regularly` whose code writes only its own group's per-element
    variables: the independent loop on the standalone device, Brian2's default elsewhere."""
    return ElementWiseCodeObject if isinstance(brian2.get_device(), CPPStandaloneDevice) else None
