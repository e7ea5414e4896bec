"""Arrays shared between Python and the generated code while a run goes on.

The closed loop writes the next control interval's input spike counts and reward into
arrays and reads the motor spikes of the last interval and exported synapse state from
others; generated code reads and writes them in place at each time step, indexed by step k
modulo the array's number of rows. Each array is a memory-mapped file, so the same bytes are
seen by Python (numpy), by Cython code in this process (runtime device) and by a standalone
C++ binary in another process (which finds the file through an environment variable).
"""

from __future__ import annotations

import os
import shutil
import tempfile

import numpy as np
from brian2 import Function, implementation

from spore_kit.runtime.templating import render

__all__ = ["SharedArrays", "ring_buffer_function"]

_KINDS = {np.dtype(np.int32): ("int", "int32_t", "integer"), np.dtype(np.float64): ("double", "double", "float")}


def _function(name: str, buffer: np.ndarray, write: bool, env: str | None) -> Function:
    if buffer.ndim != 2 or not buffer.flags.c_contiguous:
        raise ValueError(f"{name}: buffer must be a C-contiguous 2-D array, got shape {buffer.shape}")
    if buffer.dtype not in _KINDS:
        raise ValueError(f"{name}: buffer dtype must be int32 or float64, got {buffer.dtype}")
    ctype, cpptype, brian_type = _KINDS[buffer.dtype]
    flat = buffer.reshape(-1)  # a view: writes through `buffer` are seen by the code
    key = f"_{name}_buf"

    def python_impl(i, k, n, value=None):
        index = (np.asarray(k) % (flat.size // n)) * n + np.asarray(i)
        if value is None:
            return flat[index]
        flat[index] = value
        return np.zeros_like(np.asarray(i))

    n_args = 4 if write else 3
    func = Function(
        python_impl,
        arg_units=[1] * n_args,
        arg_types=["integer"] * 3 + [brian_type] * (n_args - 3),
        return_unit=1,
        return_type="integer" if write else brian_type,
        stateless=False,
    )
    cy = render("shared_write.cython" if write else "shared_read.cython", ctype=ctype, name=name, key=key)
    func = implementation("cython", cy, namespace={key: flat}, name=name)(func)
    if env is not None:
        cpp = render("shared_write.cpp" if write else "shared_read.cpp", cpptype=cpptype, name=name, env=env)
        func = implementation("cpp", cpp, name=name)(func)
    return func


def ring_buffer_function(name: str, buffer: np.ndarray) -> Function:
    """`name(i, k, n)` returns `buffer[k % slots, i]` (runtime device); keep `name` stable so
    compiled code is reused."""
    return _function(name, buffer, write=False, env=None)


class SharedArrays:
    """Named memory-mapped arrays with Brian2 read/write functions for both devices."""

    def __init__(self):
        base = "/dev/shm" if os.path.isdir("/dev/shm") else None
        self.directory = tempfile.mkdtemp(prefix="spore_kit_", dir=base)
        self.arrays: dict[str, np.ndarray] = {}

    def array(self, name: str, shape: tuple[int, int], dtype) -> np.ndarray:
        """A zeroed shared array (slots, n); its Brian2 functions are `reader`/`writer(name)`."""
        path = os.path.join(self.directory, name)
        # a plain ndarray view of the mapping: indexing a np.memmap makes memmap objects, slowly
        arr = np.memmap(path, dtype=np.dtype(dtype), mode="w+", shape=shape).view(np.ndarray)
        self.arrays[name] = arr
        return arr

    def _env(self, name: str) -> str:
        return f"SK_BUF_{name.upper()}"

    def reader(self, name: str) -> Function:
        return _function(name, self.arrays[name], write=False, env=self._env(name))

    def writer(self, name: str) -> Function:
        return _function(name, self.arrays[name], write=True, env=self._env(name))

    def environ(self) -> dict[str, str]:
        """Environment variables through which a standalone binary finds the arrays."""
        return {self._env(name): os.path.join(self.directory, name) for name in self.arrays}

    def close(self) -> None:
        self.arrays.clear()
        shutil.rmtree(self.directory, ignore_errors=True)
