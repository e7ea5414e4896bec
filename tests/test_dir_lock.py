"""One writer per output directory (runtime/dir_lock.py): a second run into a directory a live
process holds is refused at once, naming the directory and the holder's pid; the lock of a
killed process does not block."""

from __future__ import annotations

import os
import signal
import subprocess
import sys

import pytest

from spore_kit.runtime.dir_lock import DirectoryLocked, hold

CMD = [sys.executable, "-P", "-c", "from spore_kit.cli.main import main; main()"]
HOLDER = "import sys, time\nfrom spore_kit.runtime.dir_lock import hold\nwith hold(sys.argv[1]):\n    print('held', flush=True)\n    time.sleep(600)\n"


@pytest.fixture
def held(tmp_path):
    """A directory that another live process holds: (directory, that process)."""
    directory = tmp_path / "run"
    proc = subprocess.Popen([sys.executable, "-P", "-c", HOLDER, str(directory)], stdout=subprocess.PIPE, text=True)
    assert proc.stdout.readline().strip() == "held"
    yield directory, proc
    proc.kill()
    proc.wait()


def test_a_held_directory_is_refused_and_a_dead_holders_lock_does_not_block(held):
    directory, proc = held
    with pytest.raises(DirectoryLocked, match=rf"{directory}: another run \(pid {proc.pid}\) is writing into it"):
        with hold(directory):
            pass
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    with hold(directory):  # the kernel released the dead process's lock
        with hold(directory):  # re-entrant in one process
            assert (directory / ".spore-kit.lock").read_text().strip() == str(os.getpid())


@pytest.mark.parametrize("sweep", [False, True], ids=["run", "sweep"])
def test_a_second_run_into_a_held_directory_is_refused_before_hydra_writes(held, sweep):
    directory, proc = held
    target = ["-m", f"hydra.sweep.dir={directory}", "seed=0,1"] if sweep else [f"hydra.run.dir={directory}"]
    out = subprocess.run([*CMD, *target, "duration=1"], cwd=directory.parent, capture_output=True, text=True, timeout=300)
    assert out.returncode == 2
    assert out.stderr.strip().splitlines()[-1] == (f"spore-kit: {directory}: another run (pid {proc.pid}) is writing into it; "
                                  "wait for it to end, or choose another output directory")
    assert sorted(p.name for p in directory.iterdir()) == [".spore-kit.lock"]  # nothing of Hydra's, nothing run
