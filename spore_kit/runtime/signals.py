"""Stop requests: SIGTERM, SIGINT and SIGUSR2 (Slurm's warning before a time limit, `--signal`)
ask a run to stop at its next checkpoint instead of dying where it is. The run then saves the
checkpoint, keeps its tables and raises `Interrupted`; a handler that was installed before (such
as submitit's, which requeues the job) is called after that, so a requeued job resumes."""

from __future__ import annotations

import contextlib
import signal
import threading
from collections.abc import Iterator

__all__ = ["Interrupted", "STOP_SIGNALS", "StopRequests", "stop_requests"]

STOP_SIGNALS = (signal.SIGTERM, signal.SIGINT, signal.SIGUSR2)


class Interrupted(Exception):
    """The run stopped on a signal at `t_s`; `resumable`: a checkpoint at `t_s` was written;
    `handler`: the signal's handler before the run (`pass_on` calls it)."""

    def __init__(self, signum: int, t_s: float, resumable: bool, handler: object = None):
        self.signum, self.t_s, self.resumable, self.handler = signum, t_s, resumable, handler
        how = "resume it from its checkpoint with resume=true" if resumable else "not resumable without checkpoint_every"
        super().__init__(f"stopped by {signal.Signals(signum).name} at t = {t_s:g} s; {how}")

    @property
    def exit_status(self) -> int:
        return 128 + self.signum  # the shell's convention for a process ended by a signal

    def pass_on(self) -> None:
        """Call the handler the run replaced, if it was a Python one (submitit's: checkpoint the
        job's call and requeue it, then exit)."""
        if callable(self.handler) and self.handler is not signal.default_int_handler:
            self.handler(self.signum, None)


class StopRequests:
    """The first stop signal received while installed (`signum`), and the handlers it replaced."""

    def __init__(self) -> None:
        self.signum: int | None = None
        self.previous: dict[int, object] = {}

    def _handle(self, signum: int, frame: object) -> None:
        if self.signum is None:
            self.signum = signum
        elif signum == signal.SIGINT:  # a second Ctrl-C: stop now
            raise KeyboardInterrupt

    def install(self) -> None:
        """(Re)install the handlers, e.g. over one a C library put in place meanwhile."""
        for sig in STOP_SIGNALS:
            self.previous.setdefault(sig, signal.getsignal(sig))
            signal.signal(sig, self._handle)  # always: Python's getsignal does not see a handler C put in place

    def restore(self) -> None:
        for sig, handler in self.previous.items():
            signal.signal(sig, handler if handler is not None else signal.SIG_DFL)
        self.previous.clear()

    def stop(self, t_s: float, resumable: bool) -> Interrupted:
        """The exception that ends the run at `t_s` on the signal received."""
        return Interrupted(self.signum, t_s, resumable, self.previous.get(self.signum))


_active: list[StopRequests] = []  # the outermost block's, which every inner block shares


@contextlib.contextmanager
def stop_requests() -> Iterator[StopRequests]:
    """Stop requests recorded for the block (only in the main thread, where Python runs handlers).
    Inside another such block it shares that block's: the command line holds one for a whole job,
    so that a signal after the simulation (while the tables and the figure are written) lets the
    job finish instead of killing it."""
    if _active:
        yield _active[-1]
        return
    requests = StopRequests()
    if threading.current_thread() is threading.main_thread():
        requests.install()
    _active.append(requests)
    try:
        yield requests
    finally:
        _active.pop()
        requests.restore()
