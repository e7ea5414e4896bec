"""Brian2 functions that read and write numpy arrays shared with Python while a run goes on.

The closed loop writes the next control interval's input spike counts into one array and
reads the motor spikes of the last interval from another; generated code reads and writes
them in place at each time step, indexed by the step k modulo the array's number of rows.
So environment and network exchange data at the control rate, with no Python call per step.
"""

from __future__ import annotations

import numpy as np
from brian2 import Function, implementation

__all__ = ["ring_buffer_function", "ring_buffer_store"]

_KINDS = {np.dtype(np.int32): ("int", "integer"), np.dtype(np.float64): ("double", "float")}

_READ = """
cdef {ctype} {name}(int i, long k, int n):
    global _namespace{key}, _namespace_num{key}
    cdef long slots = _namespace_num{key} // n
    return _namespace{key}[(k % slots) * n + i]
"""

_WRITE = """
cdef int {name}(int i, long k, int n, {ctype} value):
    global _namespace{key}, _namespace_num{key}
    cdef long slots = _namespace_num{key} // n
    _namespace{key}[(k % slots) * n + i] = value
    return 0
"""


def _shared(name: str, buffer: np.ndarray, template: str, n_args: int, python_impl) -> Function:
    """A Brian2 function over `buffer`, a C-contiguous int32/float64 array of shape (slots, n)."""
    if buffer.ndim != 2 or not buffer.flags.c_contiguous:
        raise ValueError(f"{name}: buffer must be a C-contiguous 2-D array, got shape {buffer.shape}")
    if buffer.dtype not in _KINDS:
        raise ValueError(f"{name}: buffer dtype must be int32 or float64, got {buffer.dtype}")
    ctype, brian_type = _KINDS[buffer.dtype]
    key = f"_{name}_buf"
    func = Function(
        python_impl,
        arg_units=[1] * n_args,
        arg_types=["integer"] * 3 + [brian_type] * (n_args - 3),
        return_unit=1,
        return_type=brian_type if n_args == 3 else "integer",
        stateless=False,
    )
    # a flat view: writes through `buffer` are seen by the generated code and vice versa
    code = template.format(ctype=ctype, name=name, key=key)
    return implementation("cython", code, namespace={key: buffer.reshape(-1)}, name=name)(func)


def ring_buffer_function(name: str, buffer: np.ndarray) -> Function:
    """`name(i, k, n)` returns `buffer[k % slots, i]`; keep `name` stable so compiled code is reused."""
    flat = buffer.reshape(-1)

    def read(i, k, n):
        return flat[(np.asarray(k) % (flat.size // n)) * n + np.asarray(i)]

    return _shared(name, buffer, _READ, 3, read)


def ring_buffer_store(name: str, buffer: np.ndarray) -> Function:
    """`name(i, k, n, value)` stores `value` at `buffer[k % slots, i]` and returns 0."""
    flat = buffer.reshape(-1)

    def write(i, k, n, value):
        flat[(np.asarray(k) % (flat.size // n)) * n + np.asarray(i)] = value
        return np.zeros_like(np.asarray(i))

    return _shared(name, buffer, _WRITE, 4, write)
