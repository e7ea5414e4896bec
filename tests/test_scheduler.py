"""The standalone step loop reads the process clock once per run, not once per step, and
still runs every object at its steps."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
from brian2 import Network, NeuronGroup, ms
from brian2.devices.cpp_standalone.device import CPPStandaloneCodeObject

from spore_kit.runtime import backend
from spore_kit.runtime.scheduler import without_step_clock


def _step_loop(network_cpp: str) -> str:
    """The body of Network::run's `while` loop over time steps."""
    start = network_cpp.index("while(clock && clock->running()")
    return network_cpp[start : network_cpp.index("\n    }\n", network_cpp.index("clock = next_clocks();", start))]


def test_brian2s_loop_reads_the_clock_after_its_steps():
    generated = CPPStandaloneCodeObject.templater.network(None, None, maximum_run_time=None).cpp_file
    assert "elapsed_realtime = " in _step_loop(generated)  # Brian2 2.9's loop, per step
    patched = without_step_clock(generated)
    loop = _step_loop(patched)
    # left in the loop: only the read inside `if (report_func)` (no report function is passed)
    assert re.findall(r"std::clock\(\)", loop) == ["std::clock()"] and "if (report_func)" in loop
    assert "elapsed_realtime = " not in loop and "elapsed_realtime = " in patched.split(loop)[1]
    # a maximum run time checks the clock at every step: that loop is left as generated
    timed = CPPStandaloneCodeObject.templater.network(None, None, maximum_run_time=10.0).cpp_file
    assert without_step_clock(timed) == timed


def test_a_standalone_build_runs_the_patched_loop(on_device):
    with on_device("standalone") as run:
        fast = NeuronGroup(2, "v : 1", name="sk_sched_fast")
        fast.run_regularly("v = v + 1", dt=1 * ms)
        slow = NeuronGroup(2, "v : 1", name="sk_sched_slow")
        slow.run_regularly("v = v + 1", dt=3 * ms)
        run(Network(fast, slow), 10 * ms)
        source = (Path(backend.standalone_dir()) / "network.cpp").read_text()
        assert "elapsed_realtime = " not in _step_loop(source) and "elapsed_realtime = " in source
        np.testing.assert_array_equal(fast.v[:], [10, 10])  # steps 0-9
        np.testing.assert_array_equal(slow.v[:], [4, 4])  # steps 0, 3, 6, 9
