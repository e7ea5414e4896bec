"""Brian2 code-generation set-up: Cython runtime target, compiler check, cache location, seeds.

The runtime (Cython) target is the one that runs `network_operation`s, which couple the network
to the environment; Brian2's `cpp_standalone` device silently never calls them, so it is refused.
"""

from __future__ import annotations

import contextlib
import dataclasses
import gc
import hashlib
import importlib.util
import json
import logging
import os
import shutil
import sys
import sysconfig
from pathlib import Path

import brian2
from brian2.codegen.cpp_prefs import get_compiler_and_args
from brian2.devices.device import RuntimeDevice

from spore_kit.runtime import machine, precompiled, run_values, scheduler, standalone
from spore_kit.runtime.cache import built, locked_slot
from spore_kit.errors import BackendError
from spore_kit.runtime.devices import DEVICES

__all__ = ["configure", "require_runtime_device", "use_device", "code_key", "standalone_dir", "build_standalone"]

logger = logging.getLogger(__name__)


def _compiler() -> str | None:
    """The C++ compiler that Cython extensions would be built with, if it is on PATH."""
    cxx = os.environ.get("CXX") or sysconfig.get_config_var("CXX") or "c++"
    exe = cxx.split()[0]
    return shutil.which(exe) or shutil.which("g++") or shutil.which("c++")


def for_this_machine(folder: Path) -> Path:
    """`folder/<target>`: where code compiled with Brian2's current flags for this machine's CPU
    lives (`machine.target`), so that nodes of several CPU types sharing a cache never share a binary."""
    return Path(folder) / machine.target(_compiler() or "c++", tuple(brian2.prefs.codegen.cpp.extra_compile_args_gcc))


def configure(target: str = "cython", cache_dir: str | None = None, seed: int | None = None) -> None:
    """Select Brian2's code-generation target and cache, and seed Brian2's and numpy's RNGs.

    Args:
        target: "cython" (generated C++, the default) or "numpy" (slow, for debugging only).
        cache_dir: where compiled Cython modules are kept; None keeps Brian2's default
            (`~/.cython/brian_extensions`). Parallel jobs should each get their own.
        seed: seed of every random number Brian2 draws (and numpy's global RNG); None leaves it.

    Raises:
        BackendError: the target is unknown, or Cython or a C++ compiler is missing.
    """
    if target not in ("cython", "numpy"):
        raise BackendError(f"target must be 'cython' or 'numpy'; got {target!r}")
    if target == "cython":
        if importlib.util.find_spec("Cython") is None:
            raise BackendError("the cython target needs Cython: pip install cython")
        if _compiler() is None:
            raise BackendError(
                "the cython target needs a C++ compiler on PATH (g++ or clang++), e.g. "
                "'apt-get install g++' on Debian/Ubuntu or 'xcode-select --install' on macOS"
            )
    require_runtime_device()
    brian2.prefs.codegen.target = target
    gcc = brian2.prefs.codegen.cpp.extra_compile_args_gcc
    if "-g0" not in gcc:  # Python's CFLAGS carry -g: debug info slows each Cython module's compile, changes no code
        brian2.prefs.codegen.cpp.extra_compile_args_gcc = [*gcc, "-g0"]
    brian2.prefs.logging.file_log = False
    if cache_dir is not None:
        os.makedirs(cache_dir, exist_ok=True)
        brian2.prefs.codegen.runtime.cython.cache_dir = cache_dir
    if seed is not None:
        brian2.seed(seed)


@contextlib.contextmanager
def use_device(name: str, directory: str | None = None, cache: str | Path | None = None):
    """Select Brian2's device for the objects built inside the block; runtime afterwards.

    Args:
        name: "runtime" (Cython, in process) or "standalone" (a C++ binary).
        directory: the standalone project directory (kept: an unchanged rebuild is fast).
        cache: instead of `directory`, a folder of project slots (`cache.locked_slot`): the
            build takes the slot of the generated code (`code_key`), held for the block, so
            that every run of the same code, whatever its seed, duration or run values, builds
            in a project that holds that code already.
    """
    if name not in DEVICES:
        raise BackendError(f"device must be one of {', '.join(DEVICES)}; got {name!r}")
    # objects of an earlier build still alive would make Brian2 rename the new ones ("_1"
    # suffixes): renamed code recompiles, and a checkpoint names its clocks
    gc.collect()
    if name == "runtime":
        yield brian2.get_device()
        return
    if (directory is None) == (cache is None):
        raise BackendError("the standalone device needs a project directory or a cache folder, not both")
    brian2.set_device("cpp_standalone", build_on_run=False)
    run_values.start()
    cpp = brian2.prefs.codegen.cpp
    saved = {key: list(getattr(cpp, key)) for key in ("extra_compile_args_gcc", "extra_link_args", *_PREFIX_DIRS)}
    # linked as a shared library that runs in this process (spore_kit.runtime.standalone)
    cpp.extra_compile_args_gcc = saved["extra_compile_args_gcc"] + standalone.COMPILE_ARGS
    cpp.extra_link_args = saved["extra_link_args"] + standalone.LINK_ARGS
    # the project needs the C++ standard library only; the environment's include and lib dirs
    # (Brian2's default, for conda's libraries) would write its path into the makefile, on
    # which every object depends: each new environment would rebuild every cached project
    for key, prefix_dir in _PREFIX_DIRS.items():
        setattr(cpp, key, [d for d in saved[key] if d != prefix_dir])
    brian2.prefs.devices.cpp_standalone.extra_make_args_unix = [f"-j{os.cpu_count() or 1}"]
    held = contextlib.ExitStack()
    _projects.append(_Project(directory, None if cache is None else Path(cache), held))
    try:
        with held, scheduler.patched_network_source(brian2.get_device()) as device:
            yield device
    finally:
        _projects.pop()
        for key, value in saved.items():
            setattr(cpp, key, value)
        brian2.device.reinit()
        brian2.set_device("runtime")
        brian2.device.activate()


@dataclasses.dataclass
class _Project:
    directory: str | None  # fixed, or chosen in `cache` at the first `standalone_dir()`
    cache: Path | None
    held: contextlib.ExitStack  # the chosen slot's lock, until the device's block ends


_projects: list[_Project] = []

# Brian2's defaults of these preferences: the environment's (sys.prefix) include and lib dirs
_PREFIX_DIRS = {"include_dirs": os.path.join(sys.prefix, "include"), "library_dirs": os.path.join(sys.prefix, "lib"),
                "runtime_library_dirs": os.path.join(sys.prefix, "lib")}
# headers Brian2 copies into a project with the installed file's time (shutil.copy2), which
# is the environment's install time: newer than the cached objects of an older environment
_COPIED_HEADERS = ("brianlib/spikequeue.h", "brianlib/stdint_compat.h")


def code_key(device) -> str:
    """A hash of what a standalone project compiles besides main.cpp, once the network has been
    run (code generated): the code objects' sources and the arrays that objects.cpp declares
    (names, types, fixed sizes), plus the compiler flags. Its first 8 digits hash the arrays
    alone (objects.h, which every object includes): slots that share them share most objects.

    What it misses costs time only: Brian2 rewrites every source whose text changed, and make
    compiles those.
    """
    arrays = sorted((name, str(var.dtype), None if var in device.dynamic_arrays else var.size)
                    for var, name in device.arrays.items())  # fmt: skip
    arrays += sorted((name, str(values.dtype), len(values)) for name, values in device.static_arrays.items())
    arrays += sorted(name for name in (*device.dynamic_arrays.values(), *device.dynamic_arrays_2d.values()))
    arrays += sorted(obj.name for obj in (*device.clocks, *device.synapses, *device.networks))
    code = [(n, c.code.cpp_file, c.code.h_file) for n, c in sorted(device.code_objects.items())]
    cpp = brian2.prefs.codegen.cpp
    flags = [cpp.extra_compile_args_gcc, cpp.extra_link_args, cpp.define_macros]

    def digest(value) -> str:
        return hashlib.sha1(json.dumps(value, default=str).encode()).hexdigest()[:8]

    return digest(arrays) + digest([code, flags])


def standalone_dir() -> str:
    """The project directory of the standalone device `use_device` selected; with a cache
    folder, the slot of the code generated so far (taken at the first call, after the run)."""
    project = _projects[-1]
    if project.directory is None:
        key = code_key(brian2.get_device())
        slot = project.held.enter_context(locked_slot(project.cache, key, seed_from=(f"{key[:8]}*-*", "*-*")))
        project.directory = str(slot)
    return project.directory


def build_standalone(run: bool, environ: dict[str, str] | None = None) -> None:
    """Generate and compile the standalone project into the directory `use_device` gave or chose
    (Brian2's `build` would otherwise write to ./output); run it in process too if `run`,
    with `environ` set (see `standalone.run_library`)."""
    directory = standalone_dir()
    make_args = brian2.prefs.devices.cpp_standalone.extra_make_args_unix
    os.makedirs(directory, exist_ok=True)
    precompiled.write(directory)
    brian2.prefs.devices.cpp_standalone.extra_make_args_unix = [*make_args, *precompiled.make_args()]
    if os.path.exists(os.path.join(directory, "make.deps")):
        # Brian2's makefile regenerates its header dependencies (g++ -MM over every source,
        # ~2 s) whenever main.cpp changes, as it does with each seed or duration; a project
        # directory holds one model (keyed by its code), whose sources and includes stay
        brian2.prefs.devices.cpp_standalone.extra_make_args_unix += ["-o", "make.deps"]
    copied = {}
    for name in _COPIED_HEADERS:
        path = Path(directory) / name
        if path.exists():
            copied[path] = (path.read_bytes(), path.stat().st_mtime_ns)
    try:
        brian2.device.build(directory=directory, compile=False, run=False, with_output=False)
        for path, (text, mtime) in copied.items():  # an unchanged header keeps its time: no rebuild
            if path.read_bytes() == text:
                os.utime(path, ns=(mtime, mtime))
        brian2.device.compile_source(directory, get_compiler_and_args()[0], debug=False, clean=False)
    finally:
        brian2.prefs.devices.cpp_standalone.extra_make_args_unix = make_args
        built(Path(directory))  # parallel jobs of this code may copy the project now
    if run:
        standalone.run_library(directory, environ=environ)


def require_runtime_device() -> None:
    """Refuse any device but runtime: standalone devices never call `network_operation`s."""
    device = brian2.get_device()
    if not isinstance(device, RuntimeDevice):
        raise BackendError(
            f"Brian2 device {type(device).__name__} is not supported: spore-kit couples the network "
            "to its environment through network_operation, which cpp_standalone silently skips. "
            "Use the runtime device (brian2.set_device('runtime'))."
        )
