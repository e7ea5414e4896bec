"""Brian2's cpp_standalone device in closed loop: the binary hands control to Python.

Standalone code runs the whole simulation loop in C++ (no per-step Python scheduling) but
never calls `network_operation`s. So a 1-neuron controller group calls `sk_exchange` once per
control interval (run_regularly, at the start of the step): it writes the step index to one
FIFO and blocks on another until Python has run the control step, which reads and writes the
memory-mapped arrays of `buffers.SharedArrays` that the generated code also uses. Python
serves these requests in the main thread while Brian2's `device.run` waits for the binary in
a second thread. The two processes alternate, never run at once. Linux FIFO semantics
(opening with O_RDWR) are assumed.
"""

from __future__ import annotations

import os
import select
import threading
from collections.abc import Callable

from brian2 import Function, NeuronGroup, implementation, ms

from spore_kit.errors import BackendError

__all__ = ["Exchange"]

_CPP = r"""
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <unistd.h>
static int _sk_req = -1, _sk_ack = -1;
static inline int sk_exchange(int64_t k) {
    if (_sk_req < 0) {
        const char* req = getenv("SK_FIFO_REQ");
        const char* ack = getenv("SK_FIFO_ACK");
        _sk_req = req ? open(req, O_WRONLY) : -1;
        _sk_ack = ack ? open(ack, O_RDONLY) : -1;
        if (_sk_req < 0 || _sk_ack < 0) { fprintf(stderr, "spore-kit: cannot open the control FIFOs\n"); exit(3); }
    }
    char c;
    if (write(_sk_req, &k, sizeof(k)) != (ssize_t) sizeof(k) || read(_sk_ack, &c, 1) != 1) {
        fprintf(stderr, "spore-kit: the controlling process went away\n");
        exit(4);
    }
    return 0;
}
"""


class Exchange:
    """The FIFO pair of one standalone run and the controller group that uses it."""

    def __init__(self, directory: str):
        self.req_path = os.path.join(directory, "sk_req.fifo")
        self.ack_path = os.path.join(directory, "sk_ack.fifo")
        for path in (self.req_path, self.ack_path):
            os.mkfifo(path)

    def environ(self) -> dict[str, str]:
        return {"SK_FIFO_REQ": self.req_path, "SK_FIFO_ACK": self.ack_path}

    @staticmethod
    def controller(control_dt_ms: float, order: int) -> NeuronGroup:
        """A group whose only job is to call `sk_exchange` every control interval."""
        func = Function(lambda k: 0, arg_units=[1], arg_types=["integer"], return_unit=1, return_type="integer", stateless=False)
        func = implementation("cpp", _CPP, name="sk_exchange")(func)
        group = NeuronGroup(1, "", namespace={"sk_exchange": func}, name="sk_controller")
        group.run_regularly("_done = sk_exchange(t_in_timesteps)", dt=control_dt_ms * ms, when="start", order=order)
        return group

    def serve(self, handle: Callable[[int], None], run_binary: Callable[[], None]) -> None:
        """Run the binary in a thread; call `handle(step)` for each of its requests.

        Raises:
            BackendError: the binary failed (its error is chained), or `handle` raised, in
                which case the binary is stopped.
        """
        failure: list[BaseException] = []

        def target():
            try:
                run_binary()
            except BaseException as err:  # reported in the main thread
                failure.append(err)

        # O_RDWR opens of a FIFO never block; the binary's opens then succeed at once
        req = os.open(self.req_path, os.O_RDWR)
        ack = os.open(self.ack_path, os.O_RDWR)
        thread = threading.Thread(target=target, name="spore-kit-standalone", daemon=True)
        thread.start()
        try:
            while True:
                ready, _, _ = select.select([req], [], [], 0.2)
                if not ready:
                    if not thread.is_alive():
                        break
                    continue
                data = os.read(req, 8)
                while len(data) < 8:
                    data += os.read(req, 8 - len(data))
                handle(int.from_bytes(data, "little", signed=True))
                os.write(ack, b"a")
        finally:
            os.close(ack)  # a binary still waiting now reads EOF and exits
            os.close(req)
            thread.join()
        if failure:
            raise BackendError(f"the standalone simulation failed: {failure[0]}") from failure[0]
