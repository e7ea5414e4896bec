"""Checkpoints: everything a run needs to continue exactly, in one `.npz` file written atomically.

At each checkpoint (on the runtime device a boundary between chunks of `run()`, on the
standalone device a control callback), the file holds the network's full state including its
random number generators (runtime: `Network.store`; standalone: `library_state`), the shared
arrays the network and the loop exchange, the task's simulator state and generator, and the
loop's own state (sensor references, decoder and reward filters, metrics and snapshots so
far). Resuming rebuilds the same run, restores all of it and continues from the checkpoint's
time; the tables come out identical to an uninterrupted run's.

The file holds only arrays and plain data (`plain_state`), loaded with `allow_pickle=False`,
and a JSON manifest: the run's config key, the versions of spore-kit, Brian2 and pybullet,
and a SHA-256 checksum of every array. A truncated, tampered or foreign file is refused
before anything is simulated; so is a pickle checkpoint (`checkpoint.pkl`) of older versions,
which is never unpickled.
"""

from __future__ import annotations

import ctypes
import dataclasses
import hashlib
import importlib.metadata
import json
import os
import tempfile
import zipfile
from collections.abc import Callable
from pathlib import Path

import brian2
import numpy as np
from brian2.codegen.generators.cython_generator import _BUFFER_SIZE

from spore_kit.errors import Error
from spore_kit.runtime.plain_state import StateError, decode, encode
from spore_kit.runtime.tables import replacing

__all__ = ["Checkpoint", "CheckpointError", "LEGACY", "Resume", "bytes_of", "from_bytes", "runtime_state",
           "restore_runtime", "same_layout", "versions"]

FORMAT = 5  # 5: the rules' run values among the arrays; 4: with the encoder's generator; 3: npz of arrays and a JSON manifest; 2: a pickle
MANIFEST = "manifest"  # the npz member holding the manifest's JSON bytes
LEGACY = "checkpoint.pkl"  # older versions' pickle checkpoints: refused, never loaded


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
    """The runtime device's network state: Brian2's in-memory store (arrays, clocks, numpy's
    random state), and its random buffers by value."""
    net.store("checkpoint")
    return {"network": net._stored_state.pop("checkpoint"), "random_buffers": _random_buffers()}


def same_layout(saved: object, own: object, where: str = "state") -> None:
    """Refuse `saved` unless every array in it has the dtype and shape of `own`'s at the same place
    (the resumed run's own state: a checkpoint never puts arrays of another layout into a model).

    Raises:
        CheckpointError: the first array (or entry) that differs, named.
    """
    if isinstance(own, np.ndarray):
        if not isinstance(saved, np.ndarray) or saved.dtype != own.dtype or saved.shape != own.shape:
            got = f"{saved.dtype} {saved.shape}" if isinstance(saved, np.ndarray) else type(saved).__name__
            raise CheckpointError(f"the checkpoint's {where} is {got}, the resumed run's is {own.dtype} {own.shape}")
    elif isinstance(own, dict):
        if not isinstance(saved, dict) or set(saved) != set(own):
            raise CheckpointError(f"the checkpoint's {where} holds other entries than the resumed run's")
        for key in own:
            same_layout(saved[key], own[key], f"{where}[{key!r}]")
    elif isinstance(own, (list, tuple)):
        if not isinstance(saved, (list, tuple)) or len(saved) != len(own):
            raise CheckpointError(f"the checkpoint's {where} has another length than the resumed run's")
        for k, (a, b) in enumerate(zip(saved, own)):
            same_layout(a, b, f"{where}[{k}]")


def restore_runtime(net: brian2.Network, state: dict) -> None:
    """Put `net` (built like the checkpointed run) into `runtime_state`'s state (refused unless it
    has `net`'s own layout, `same_layout`)."""
    same_layout(state, runtime_state(net), "network state")
    device = brian2.get_device()
    previous = {kind: int(getattr(device, f"{kind}_buffer")[0]) for kind in _KINDS}
    net._stored_state["checkpoint"] = state["network"]
    net.restore("checkpoint", restore_random_state=True)
    del net._stored_state["checkpoint"]
    _restore_random_buffers(state["random_buffers"], previous)


def versions() -> dict[str, str]:
    """The versions a checkpoint must be resumed with (they decide the generated code and the physics)."""
    return {name: importlib.metadata.version(name) for name in ("spore-kit", "brian2", "pybullet")}


def _checksum(array: np.ndarray) -> str:
    return hashlib.sha256(np.ascontiguousarray(array).view(np.uint8).reshape(-1).data).hexdigest()


class Checkpoint:
    """The checkpoint file of one run; `key` identifies the run's configuration (seed included),
    so a checkpoint of another configuration is refused."""

    def __init__(self, path: str | Path, key: str):
        self.path, self.key = Path(path), key

    def save(self, network: dict, loop) -> None:
        """Write the `network` state (`runtime_state`, or `LibraryState.save` on the standalone
        device) and the closed `loop`'s, taken before the control step at `loop.time_s`."""
        arrays: dict[str, np.ndarray] = {}
        tree = encode({"network": network, "loop": loop.state()}, arrays)
        manifest = {"format": FORMAT, "key": self.key, "t_s": loop.time_s, "versions": versions(),
                    "arrays": {name: _checksum(a) for name, a in arrays.items()}, "state": tree}
        arrays[MANIFEST] = np.frombuffer(json.dumps(manifest).encode(), np.uint8)
        with replacing(self.path) as tmp, open(tmp, "wb") as f:
            np.savez(f, **arrays)

    def exists(self) -> bool:
        return self.path.exists() or (self.path.parent / LEGACY).exists()

    def _refuse(self, reason: str, path: Path | None = None) -> CheckpointError:
        return CheckpointError(f"checkpoint {path or self.path}: {reason}")

    def load(self) -> "Resume":
        """The checkpoint, checked before anything is built (`Resume.decode` restores it).

        Raises:
            CheckpointError: a pickle checkpoint; a truncated, corrupt or tampered file; another
                configuration or other versions of spore-kit, Brian2 or pybullet.
        """
        legacy = self.path.parent / LEGACY
        if legacy.exists():
            raise self._refuse("is a pickle checkpoint of an older spore-kit, never loaded (unpickling can run code); "
                               "delete it to start the run over", legacy)
        try:
            with np.load(self.path, allow_pickle=False) as stored:
                arrays = {name: stored[name] for name in stored.files}
            manifest = json.loads(arrays.pop(MANIFEST).tobytes())
        except (OSError, EOFError, ValueError, KeyError, zipfile.BadZipFile) as err:
            raise self._refuse(f"is truncated or corrupt ({type(err).__name__}: {err}); delete it to start the run over") from err
        if not isinstance(manifest, dict) or manifest.get("format") != FORMAT:
            raise self._refuse(f"is not a spore-kit checkpoint of format {FORMAT}")
        if manifest["key"] != self.key:
            raise self._refuse("belongs to another configuration (seed or parameters differ); "
                               "resume with the same config, or use a new output directory")
        if manifest.get("versions") != versions():
            raise self._refuse(f"was written by {manifest.get('versions')}, this is {versions()}; resume with those versions")
        listed = manifest.get("arrays", {})
        unmatched = sorted(set(listed) ^ set(arrays))
        if unmatched:
            name = unmatched[0]
            raise self._refuse(f"array {name!r} is {'missing' if name in listed else 'not in its manifest'}")
        for name, array in arrays.items():
            if _checksum(array) != listed[name]:
                raise self._refuse(f"array {name!r} does not match its checksum (the file was altered)")
        return Resume(self.path, float(manifest["t_s"]), manifest["state"], arrays)


@dataclasses.dataclass(frozen=True)
class Resume:
    """A checked checkpoint: its time, and its state to restore into the resumed run."""

    path: Path
    t_s: float
    tree: dict
    arrays: dict[str, np.ndarray]

    def decode(self, loop) -> dict:
        """{"network": ..., "loop": ...}, the loop's objects and generators restored into those of
        `loop` (the resumed run's, built the same way).

        Raises:
            CheckpointError: the state does not fit this run.
        """
        try:
            return decode(self.tree, self.arrays, {"loop": loop.state()})
        except (StateError, KeyError, TypeError, ValueError) as err:
            raise CheckpointError(f"checkpoint {self.path}: its state does not fit this run ({err})") from err
