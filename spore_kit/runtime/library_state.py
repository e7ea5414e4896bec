"""The full simulation state of a running standalone library, read and written in memory.

The standalone device runs its whole loop in C++ (`standalone.run_library`), so Brian2's
`Network.store` cannot checkpoint it. The library runs in this process, though, and the
control callback runs between two of its steps: there, every state array Brian2 generated
(`brian::_array_*` and the synapses' `brian::_dynamic_array_*` vectors, clocks included), the
random generators (`brian::_random_generators`, each a std::mt19937 with its stored Gaussian,
trivially copyable) and spore-kit's own generator (`sk_normal_state`, `normal.py`) are plain
memory, found by their symbols. A resumed run starts the same library afresh and, in its first
callback (step 0), overwrites all of it with the checkpoint's bytes, clocks included: the
C++ loop then continues at the checkpoint's step.

Conditions, checked: every clock is due at the checkpointed step (so that the resumed step
runs the same objects), no synapse has a delay (spike queues are empty between steps, so
their state is nothing) and no 2-d dynamic array (monitor) is in the model. std::vector is
read as libstdc++ lays it out (three pointers: begin, end, end of storage).
"""

from __future__ import annotations

import ctypes

import brian2
import numpy as np
from brian2.core.clocks import Clock
from brian2.core.variables import DynamicArrayVariable

from spore_kit.errors import BackendError
from spore_kit.runtime.checkpoint import same_layout

__all__ = ["LibraryState"]

_GENERATORS = "_random_generators"
_OWN = ("sk_normal_state",)  # extern "C" state of spore-kit's support code, where it is linked


def _mangled(name: str) -> str:
    """The symbol of the C++ global `brian::<name>`."""
    return f"_ZN5brian{len(name)}{name}E"


class LibraryState:
    """The state memory of a loaded standalone library, for the device that built it."""

    def __init__(self, library: ctypes.CDLL, device=None):
        device = device or brian2.get_device()
        self.library = library
        self.pointers: dict[str, tuple[np.dtype, int]] = {}  # name -> (dtype, size): double* etc.
        self.vectors: dict[str, np.dtype] = {}  # name -> dtype: std::vector<T>
        self.clocks: list[tuple[str, str]] = []  # (timestep array, dt array) of every clock
        self.delays: list[str] = []
        self.monitors = sorted(device.dynamic_arrays_2d.values())
        for var, name in device.arrays.items():
            if isinstance(var, DynamicArrayVariable):
                continue
            self.pointers[name] = (np.dtype(var.dtype), int(var.size))
            if isinstance(var.owner, Clock) and var.name == "timestep":
                self.clocks.append((name, device.arrays[var.owner.variables["dt"]]))
        for var, name in device.dynamic_arrays.items():
            self.vectors[name] = np.dtype(var.dtype)
            if var.name == "delay":
                self.delays.append(name)

    # -- raw memory ------------------------------------------------------------------------
    def _address(self, name: str) -> int:
        """The address of the C++ global `brian::<name>`."""
        try:
            return ctypes.addressof(ctypes.c_void_p.in_dll(self.library, _mangled(name)))
        except ValueError as err:
            raise BackendError(f"the standalone library has no symbol for {name}: {err}") from err

    def _pointer_view(self, name: str) -> np.ndarray:
        dtype, size = self.pointers[name]
        data = ctypes.c_void_p.from_address(self._address(name)).value
        return np.ctypeslib.as_array((ctypes.c_char * (dtype.itemsize * size)).from_address(data)).view(dtype)

    def _vector_view(self, name: str, dtype: np.dtype = np.dtype(np.uint8)) -> np.ndarray:
        begin, end = (ctypes.c_void_p * 2).from_address(self._address(name))
        if not begin:
            return np.zeros(0, dtype)
        return np.ctypeslib.as_array((ctypes.c_char * (end - begin)).from_address(begin)).view(dtype)

    def _own(self) -> dict[str, np.ndarray]:
        views = {}
        for name in _OWN:
            try:
                address = ctypes.addressof(ctypes.c_uint64.in_dll(self.library, name))
            except ValueError:
                continue  # not linked into this model
            size = ctypes.c_int64.in_dll(self.library, f"{name}_size").value
            views[name] = np.ctypeslib.as_array((ctypes.c_char * size).from_address(address)).view(np.uint8)
        return views

    def _views(self) -> dict[str, np.ndarray]:
        views = {name: self._pointer_view(name) for name in self.pointers}
        views.update({name: self._vector_view(name, dtype) for name, dtype in self.vectors.items()})
        views[_GENERATORS] = self._vector_view(_GENERATORS)
        views.update(self._own())
        return views

    # -- the state -------------------------------------------------------------------------
    def save(self) -> dict[str, np.ndarray]:
        """A copy of every state array, between two steps (in the control callback).

        Raises:
            BackendError: the model or the moment cannot be checkpointed (see the module).
        """
        if self.monitors:
            raise BackendError(f"a standalone checkpoint cannot hold monitors ({', '.join(self.monitors)})")
        views = self._views()
        for name in self.delays:
            if np.any(views[name] != 0):
                raise BackendError(f"a standalone checkpoint needs synapses without delays ({name} is not 0)")
        times = {name: views[name][0] * views[dt][0] for name, dt in self.clocks}
        if max(times.values()) - min(times.values()) > 1e-9 * max(1.0, max(times.values())):
            due = ", ".join(f"{name.removeprefix('_array_').removesuffix('_timestep')} at {t:g} s"
                            for name, t in sorted(times.items()))  # fmt: skip
            raise BackendError(f"a standalone checkpoint must fall where every clock is due; clocks: {due}")
        return {name: view.copy() for name, view in views.items()}

    def restore(self, saved: dict[str, np.ndarray]) -> None:
        """Overwrite the library's state with `save()`'s of the same model (in its first callback)."""
        views = self._views()
        same_layout(saved, views, "library state")  # every array of the model's own dtype and shape
        for name, values in saved.items():
            views[name][...] = values
