"""Brian2 standalone's step loop without a process-clock read per time step.

Brian2 2.9's generated `Network::run` calls `std::clock()` after every time step, only to
report the run's duration when it ends. `std::clock` reads CLOCK_PROCESS_CPUTIME_ID, a system
call (1.1 us per call measured here, beside two other jobs), at every 1 ms step; without it
lane following's 512-synapse network alone ran 1.7-1.9x faster (docs/performance.md).
The patched loop reads the clock once, after the loop. Which objects run at which step does
not change, so neither do the results.
"""

from __future__ import annotations

import contextlib
import logging
from collections.abc import Iterator
from types import SimpleNamespace

__all__ = ["without_step_clock", "patched_network_source"]

logger = logging.getLogger(__name__)

# the end of Brian2 2.9's step loop (templates/network.cpp, no maximum_run_time)
_PER_STEP = """        clock = next_clocks();

        current = std::clock();
        elapsed_realtime = (double)(current - start)/(1 * CLOCKS_PER_SEC);


    }
"""
_AFTER_LOOP = """        clock = next_clocks();
    }
    current = std::clock();
    elapsed_realtime = (double)(current - start)/(1 * CLOCKS_PER_SEC);
"""


def without_step_clock(network_cpp: str) -> str:
    """`network.cpp` with the clock read after the step loop instead of in it; unchanged (and
    logged) if the loop is not Brian2 2.9's, e.g. with a maximum run time, which needs it."""
    if network_cpp.count(_PER_STEP) != 1:
        logger.info("Brian2's network.cpp has no per-step clock read to move; it runs as generated")
        return network_cpp
    return network_cpp.replace(_PER_STEP, _AFTER_LOOP)


class _Writer:
    """Brian2's CPPWriter, with network.cpp passed through `without_step_clock`."""

    def __init__(self, writer):
        self.writer = writer

    def write(self, filename, contents):
        if filename == "network.*":
            contents = SimpleNamespace(cpp_file=without_step_clock(contents.cpp_file), h_file=contents.h_file)
        self.writer.write(filename, contents)


@contextlib.contextmanager
def patched_network_source(device) -> Iterator:
    """Inside the block the standalone `device` (this object only) generates the patched loop."""
    generate = type(device).generate_network_source
    device.generate_network_source = lambda writer, compiler: generate(device, _Writer(writer), compiler)
    try:
        yield device
    finally:
        del device.generate_network_source
