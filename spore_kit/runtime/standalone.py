"""Brian2's cpp_standalone device in closed loop, in this process: the C++ loop calls Python.

Standalone code runs the whole simulation loop in C++ (no per-step Python scheduling) but
never calls `network_operation`s. The project is therefore linked as a shared library
(`backend.use_device` adds -fPIC and -shared) whose `main()` runs here through ctypes. A
1-neuron controller group calls `sk_exchange(step)` once per control interval (run_regularly
at the start of the step), which calls a Python callback (a ctypes function pointer whose
address the library reads from the environment) that runs the control step on the shared
arrays of `buffers.SharedArrays`. No process switch, no pipe: the hand-over is a C call.
A callback that raises stops the simulation (`Network::_globally_stopped`); its exception is
raised when `main()` has returned.
"""

from __future__ import annotations

import ctypes
import itertools
import os
import shutil
import signal
from collections.abc import Callable
from pathlib import Path

import brian2
from brian2 import Function, NeuronGroup, implementation, ms

from spore_kit.errors import BackendError
from spore_kit.runtime import run_values
from spore_kit.runtime.cache import TRANSIENT
from spore_kit.runtime.library_state import LibraryState
from spore_kit.runtime.templating import render

__all__ = ["controller", "run_library", "LINK_ARGS", "COMPILE_ARGS"]

COMPILE_ARGS = ["-fPIC"]
LINK_ARGS = ["-shared", "-Wl,-Bsymbolic"]  # bind the library's own symbols to itself

_CALLBACK = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_int64)
_loads = itertools.count()


def controller(control_dt_ms: float, order: int) -> NeuronGroup:
    """A group whose only job is to call `sk_exchange` (the Python control step) every interval."""
    func = Function(lambda k: 0, arg_units=[1], arg_types=["integer"], return_unit=1, return_type="integer", stateless=False)
    func = implementation("cpp", render("sk_exchange.cpp"), name="sk_exchange")(func)
    group = NeuronGroup(1, "", namespace={"sk_exchange": func}, name="sk_controller")
    group.run_regularly("_done = sk_exchange(t_in_timesteps)", dt=control_dt_ms * ms, when="start", order=order)
    return group


def run_library(directory: str, handle: Callable[[int, LibraryState], None] | None = None,
                environ: dict[str, str] | None = None) -> None:  # fmt: skip
    """Run the built project in `directory` in process, with `handle(step, state)` as the control
    step (`state`: the running library's memory, for checkpoints) and `environ` set for its
    duration; afterwards Brian2 reads the results as after `device.run`.

    Raises:
        the exception `handle` raised (the simulation stopped there), or BackendError.
    """
    device = brian2.get_device()
    # a fresh copy per run: dlopen of an already loaded path would return the used library;
    # transient, so a job copying this slot meanwhile skips it
    copy = Path(directory) / f"{TRANSIENT}main-{os.getpid()}-{next(_loads)}.so"
    shutil.copyfile(Path(directory) / "main", copy)
    try:
        library = ctypes.CDLL(str(copy))
    finally:
        copy.unlink()
    failure: list[BaseException] = []
    state = LibraryState(library, device)

    def call(step: int) -> int:
        try:
            if handle is not None:
                handle(step, state)
            return 0
        except BaseException as err:  # raised below, once the C++ loop has stopped
            failure.append(err)
            return 1

    callback = _CALLBACK(call)
    results = os.path.join(os.path.abspath(device.results_dir), "")
    os.makedirs(results, exist_ok=True)
    argv = [b"main", b"--results_dir", results.encode(), *(a.encode() for a in run_values.arguments())]
    saved_env, saved_sigint, cwd = dict(os.environ), signal.getsignal(signal.SIGINT), os.getcwd()
    os.environ.update({**(environ or {}), "SK_EXCHANGE_CALLBACK": str(ctypes.cast(callback, ctypes.c_void_p).value)})
    try:
        os.chdir(directory)  # the generated code opens its files relative to the project
        status = library.main(len(argv), (ctypes.c_char_p * len(argv))(*argv))
    finally:
        os.chdir(cwd)
        signal.signal(signal.SIGINT, saved_sigint)  # main() installed Brian2's own handler
        os.environ.clear()
        os.environ.update(saved_env)
    if failure:
        raise failure[0]
    if status != 0:
        raise BackendError(f"the standalone simulation in {directory} exited with status {status}")
    device.has_been_run = True
    run_time, completed = Path(results, "last_run_info.txt").read_text().split()
    device._last_run_time, device._last_run_completed_fraction = float(run_time), float(completed)
