"""Numbers a standalone binary reads when it starts (Brian2's run arguments), not compiled in.

A number in a group's namespace is compiled into the generated C++ (`const double sk_cp =
0.25;`), so every value of it is another binary. Declared instead as a `(shared, constant)`
variable of its group (`declare`) and set with `assign`, it reaches the binary on its command
line as Brian2's `owner.variable=value`, applied first thing in `main()` (`start`): a sweep over
a rule parameter, or the random policy beside a learning one, runs one binary. `repr` of a float
parses back exactly (strtod). On the runtime device `assign` writes the variables' arrays.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import brian2
from brian2 import Group
from brian2.devices.cpp_standalone.device import CPPStandaloneDevice

__all__ = ["declare", "assign", "start", "arguments"]

_arguments: list[str] = []


def declare(values: Mapping[str, float]) -> str:
    """Model lines that declare each name of `values` as a dimensionless (shared, constant) variable."""
    return "\n".join(f"{name} : 1 (shared, constant)" for name in values)


def assign(group: Group, values: Mapping[str, float]) -> None:
    """Give the `declare`d variables of `group` their values for the coming run.

    Raises:
        ValueError: a value is not finite (the command line takes decimal numbers only).
    """
    for name, value in values.items():
        if not math.isfinite(value):
            raise ValueError(f"{group.name}.{name} must be finite for the standalone binary; got {value!r}")
    if isinstance(brian2.get_device(), CPPStandaloneDevice):
        _arguments.extend(f"{group.name}.{name}={float(value)!r}" for name, value in values.items())
    else:  # into the arrays: unconnected synapses refuse attribute writes
        for name, value in values.items():
            group.variables[name].set_value(float(value))


def start() -> None:
    """On a fresh standalone device: apply the run arguments at the top of `main()`, before any
    value the script sets or initial code runs, and forget the last device's."""
    _arguments.clear()
    brian2.get_device().apply_run_args()


def arguments() -> list[str]:
    """The `owner.variable=value` arguments `assign` collected for the standalone binary."""
    return list(_arguments)
