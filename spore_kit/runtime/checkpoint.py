"""Checkpoints: everything a run needs to continue exactly, in one file written atomically.

At each checkpoint (on the runtime device a boundary between chunks of `run()`, on the
standalone device a control callback), the file holds the network's full state including its
random number generators (runtime: `Network.store`; standalone: `library_state`), the shared
arrays the network and the loop exchange, the task's simulator state and generator, and the
loop's own state (sensor references, decoder and reward filters, metrics and snapshots so
far). Resuming rebuilds the same run, restores all of it and continues from the checkpoint's
time; the tables come out identical to an uninterrupted run's.

The file is a pickle: loading it can execute code, so only resume from checkpoints you wrote.
"""

from __future__ import annotations

import ctypes
import os
import pickle
import tempfile
from collections.abc import Callable
from pathlib import Path

import brian2
import numpy as np
from brian2.codegen.generators.cython_generator import _BUFFER_SIZE

from spore_kit.errors import Error
from spore_kit.runtime.tables import replacing

__all__ = ["Checkpoint", "CheckpointError", "bytes_of", "from_bytes", "runtime_state", "restore_runtime"]

FORMAT = 2  # 2: the network state by device


class CheckpointError(Error):
    """A checkpoint cannot be resumed from (truncated, corrupt, or of another run)."""


# Brian2's Cython rand()/randn() draw from a malloc'd buffer of numpy random numbers whose
# *pointer* its random state holds, so a state stored in one process and restored in another
# points nowhere (a segfault). The buffers' contents are therefore saved by value and put
# into freshly malloc'd buffers on restore (Brian2's code frees them with free()).
_libc = ctypes.CDLL(None)
_libc.malloc.restype = ctypes.c_void_p
_libc.malloc.argtypes = [ctypes.c_size_t]
_libc.free.argtypes = [ctypes.c_void_p]
_KINDS = ("rand", "randn")


def _random_buffers() -> dict[str, np.ndarray | None]:
    device = brian2.get_device()
    saved = {}
    for kind in _KINDS:
        address = int(getattr(device, f"{kind}_buffer")[0])
        saved[kind] = np.ctypeslib.as_array((ctypes.c_double * _BUFFER_SIZE).from_address(address)).copy() if address else None
    return saved


def _restore_random_buffers(saved: dict[str, np.ndarray | None], previous: dict[str, int]) -> None:
    """After Brian2's restore: replace the stale pointers by buffers holding the saved values."""
    device = brian2.get_device()
    for kind in _KINDS:
        if previous[kind]:
            _libc.free(previous[kind])  # this process's buffer, replaced
        data = saved[kind]
        address = 0
        if data is not None:
            address = _libc.malloc(data.nbytes)
            ctypes.memmove(address, data.ctypes.data, data.nbytes)
        getattr(device, f"{kind}_buffer")[0] = address


def bytes_of(save: Callable[[str], object]) -> bytes:
    """The bytes `save(path)` writes into a file (for simulators that save state only to files)."""
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "state")
        save(path)
        return Path(path).read_bytes()


def from_bytes(blob: bytes, load: Callable[[str], object]) -> None:
    """`load(path)` from a file holding `blob` (the inverse of `bytes_of`)."""
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "state")
        Path(path).write_bytes(blob)
        load(path)


def runtime_state(net: brian2.Network) -> dict:
    """The runtime device's network state: Brian2's store, and its random buffers by value."""
    return {"network": bytes_of(lambda path: net.store("checkpoint", filename=path)), "random_buffers": _random_buffers()}


def restore_runtime(net: brian2.Network, state: dict) -> None:
    """Put `net` (built like the checkpointed run) into `runtime_state`'s state."""
    device = brian2.get_device()
    previous = {kind: int(getattr(device, f"{kind}_buffer")[0]) for kind in _KINDS}
    from_bytes(state["network"], lambda path: net.restore("checkpoint", filename=path, restore_random_state=True))
    _restore_random_buffers(state["random_buffers"], previous)


class Checkpoint:
    """The checkpoint file of one run; `key` identifies the run's configuration (seed included),
    so a checkpoint of another configuration is refused."""

    def __init__(self, path: str | Path, key: str):
        self.path, self.key = Path(path), key

    def save(self, network: dict, loop) -> None:
        """Write the `network` state (`runtime_state`, or `LibraryState.save` on the standalone
        device) and the closed `loop`'s, taken before the control step at `loop.time_s`."""
        state = {"format": FORMAT, "key": self.key, "t_s": loop.time_s, "network": network, "loop": loop.state()}
        with replacing(self.path) as tmp, open(tmp, "wb") as f:
            pickle.dump(state, f, protocol=pickle.HIGHEST_PROTOCOL)

    def exists(self) -> bool:
        return self.path.exists()

    def load(self) -> dict:
        """The checkpoint's contents, checked.

        Raises:
            CheckpointError: the file is truncated or corrupt, or from another configuration.
        """
        try:
            with open(self.path, "rb") as f:
                state = pickle.load(f)
        except (EOFError, pickle.UnpicklingError, ValueError, TypeError, AttributeError, ImportError) as err:
            raise CheckpointError(
                f"checkpoint {self.path} is truncated or corrupt ({type(err).__name__}: {err}); "
                "delete it to start the run over"
            ) from err
        if not isinstance(state, dict) or state.get("format") != FORMAT:
            raise CheckpointError(f"checkpoint {self.path} is not a spore-kit checkpoint of format {FORMAT}")
        if state["key"] != self.key:
            raise CheckpointError(
                f"checkpoint {self.path} belongs to another configuration (seed or parameters differ); "
                "resume with the same config, or use a new output directory"
            )
        return state

