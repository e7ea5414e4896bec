"""Brian2 functions that read numpy arrays written from Python while a run goes on.

The closed loop writes the next control interval's input spike counts into one array; the
generated code reads them at each time step. The array is read in place (no copy, no Python
call per step), so the environment and the network exchange data at the control rate only.
"""

from __future__ import annotations

import numpy as np
from brian2 import Function, implementation

__all__ = ["ring_buffer_function"]

_CYTHON = """
cdef {ctype} {name}(int i, long k, int n):
    global _namespace{key}, _namespace_num{key}
    cdef long slots = _namespace_num{key} // n
    return _namespace{key}[(k % slots) * n + i]
"""


def ring_buffer_function(name: str, buffer: np.ndarray) -> Function:
    """A Brian2 function `name(i, k, n)` returning `buffer[k % slots, i]` for a (slots, n) buffer.

    Args:
        name: the function's name in generated code; keep it stable so the compile cache hits.
        buffer: a C-contiguous int32 or float64 array of shape (slots, n); written in place later.

    Returns:
        A Function usable in any Brian2 code string, e.g. `n_in = counts(i, t_in_timesteps, N)`.
    """
    if buffer.ndim != 2 or not buffer.flags.c_contiguous:
        raise ValueError(f"{name}: buffer must be a C-contiguous 2-D array, got shape {buffer.shape}")
    kinds = {np.dtype(np.int32): ("int", "integer"), np.dtype(np.float64): ("double", "float")}
    if buffer.dtype not in kinds:
        raise ValueError(f"{name}: buffer dtype must be int32 or float64, got {buffer.dtype}")
    ctype, brian_type = kinds[buffer.dtype]
    key = f"_{name}_buf"
    flat = buffer.reshape(-1)  # a view: writes to `buffer` are seen by the generated code

    def python_impl(i, k, n):
        slots = flat.size // n
        return flat[(np.asarray(k) % slots) * n + np.asarray(i)]

    func = Function(
        python_impl,
        arg_units=[1, 1, 1],
        arg_types=["integer", "integer", "integer"],
        return_unit=1,
        return_type=brian_type,
        stateless=False,
    )
    return implementation(
        "cython", _CYTHON.format(ctype=ctype, name=name, key=key), namespace={key: flat}, name=name
    )(func)
