"""A signal stops a run at its next checkpoint and the resumed run's tables equal an
uninterrupted run's: SIGTERM, SIGINT and SIGUSR2 sent at 10 random moments (fixed seed) in 20-100%
of a real lane-following run's simulation, on both devices, and SIGUSR2 to a job of the submitit
local launcher, which requeues it; the requeued job resumes by itself. A signal after the last
checkpoint lets the run end as it would have."""

from __future__ import annotations

import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

EVERY_S = 25  # a checkpoint every 25 s
DURATION_S = {"standalone": 200, "runtime": 75}  # s; the runtime device is the slower
RUN = ["task=lane_following", f"metrics_bin={EVERY_S}", f"snapshot_every={EVERY_S}", f"checkpoint_every={EVERY_S}",
       "progress=false"]  # fmt: skip
MOMENTS = np.random.default_rng(7).uniform(0.2, 1.0, size=10)  # shares of the run's simulated duration
SIGNALS = [signal.SIGTERM, signal.SIGUSR2, signal.SIGINT]
# each signal three times (one SIGINT and one SIGUSR2 on the runtime device); the 10th moment: submitit
CASES = [("runtime" if k in (2, 4) else "standalone", SIGNALS[k % 3], MOMENTS[k]) for k in range(9)]
CLI = [sys.executable, "-c", "from spore_kit.cli.main import main; main()"]


def _tables(directory: Path) -> dict[str, pd.DataFrame]:
    out = {}
    for name in ("metrics", "synapses"):
        table = pd.read_parquet(directory / f"{name}.parquet")
        out[name] = table.sort_values(list(table.columns[:-1])).reset_index(drop=True)
    return out


def _wait_until_simulated(directory: Path, t_s: float, process: subprocess.Popen, timeout_s: float = 600.0) -> None:
    """Until the run in `directory` has written its bin at or after `t_s` of simulated time: a
    moment of the simulation that does not depend on the machine's load (the signal then stops
    the run at its next checkpoint)."""
    start = time.monotonic()
    while True:
        try:
            if pd.read_parquet(directory / "metrics.parquet", columns=["t_s"]).t_s.max() >= t_s - 1e-9:
                return
        except (OSError, ValueError):  # not written yet
            pass
        assert process.poll() is None, f"the run ended before t = {t_s} s"
        assert time.monotonic() - start < timeout_s, f"t = {t_s} s never came in {directory}"
        time.sleep(0.01)


def _same_tables(a: Path, b: Path) -> None:
    for name, table in _tables(a).items():
        pd.testing.assert_frame_equal(table, _tables(b)[name], check_exact=True, obj=name)


@pytest.fixture(scope="module")
def uninterrupted(tmp_path_factory):
    root = tmp_path_factory.mktemp("uninterrupted")
    for device in ("standalone", "runtime"):
        out = subprocess.run([*CLI, *RUN, f"duration={DURATION_S[device]}", f"device={device}",
                              f"hydra.run.dir={root / device}"], cwd=root, capture_output=True, text=True, timeout=1200)  # fmt: skip
        assert out.returncode == 0, out.stderr[-3000:]
    return root


@pytest.mark.slow
@pytest.mark.parametrize("device, sig, share", CASES, ids=[f"{d}-{s.name}-{m:.2f}" for d, s, m in CASES])
def test_a_signal_stops_the_run_at_a_checkpoint_and_it_resumes_exactly(uninterrupted, device, sig, share, tmp_path):
    run = tmp_path / "run"
    args = [*CLI, *RUN, f"duration={DURATION_S[device]}", f"device={device}", f"hydra.run.dir={run}"]
    with open(tmp_path / "log", "w") as log:
        process = subprocess.Popen(args, cwd=tmp_path, stdout=log, stderr=subprocess.STDOUT, text=True)
        _wait_until_simulated(run, share * DURATION_S[device] - EVERY_S, process)  # the signal lands in the bin that holds share x duration
        process.send_signal(sig)
        status = process.wait(timeout=600)
    log = (tmp_path / "log").read_text()
    if "spore-kit: results in" in log:  # the signal came after the last checkpoint: the run ended as it would have
        assert "stopped by" not in log and status in (0, -sig)  # (-sig: it landed as the finished process exited)
    else:
        assert status == 128 + sig, log[-3000:]
        stopped = log.strip().splitlines()[-1]
        assert stopped.startswith(f"spore-kit: stopped by {sig.name} at t = ") and "resume=true" in stopped, stopped
        t_s = float(stopped.split(" at t = ")[1].split(" s")[0])
        assert 0 < t_s < DURATION_S[device] and t_s % EVERY_S == 0  # at a checkpoint
        out = subprocess.run([*args, "resume=true"], cwd=tmp_path, capture_output=True, text=True, timeout=1200)
        assert out.returncode == 0, out.stderr[-3000:]
    _same_tables(run, uninterrupted / device)


@pytest.mark.slow
def test_a_submitit_job_signalled_is_requeued_and_resumes(uninterrupted, tmp_path):
    """SIGUSR2, Slurm's warning signal, to the job's process of `hydra/launcher=submitit_local`:
    the job checkpoints, submitit requeues it, the requeued job resumes and the sweep ends with
    the uninterrupted run's tables."""
    sweep = tmp_path / "sweep"
    args = [*CLI, "-m", "hydra/launcher=submitit_local", *RUN, f"duration={DURATION_S['standalone']}", "device=standalone",
            "seed=0", f"hydra.sweep.dir={sweep}"]  # fmt: skip
    with open(tmp_path / "log", "w") as log:
        parent = subprocess.Popen(args, cwd=tmp_path, stdout=log, stderr=subprocess.STDOUT, text=True)
        job_log = sweep / "0" / "main.log"  # the job's log lines, both of its runs
        _wait_until_simulated(sweep / "0", MOMENTS[9] * DURATION_S["standalone"] - EVERY_S, parent)
        pids = subprocess.run(["pgrep", "-f", f"submitit.core._submit {sweep / '.submitit'}"], capture_output=True,
                              text=True).stdout.split()  # fmt: skip
        assert len(pids) == 1, pids
        subprocess.run(["kill", "-USR2", pids[0]], check=True)
        assert parent.wait(timeout=1200) == 0, (tmp_path / "log").read_text()[-3000:]
    text = job_log.read_text()
    assert "stopped by SIGUSR2" in text and "resuming from the checkpoint" in text, text[-3000:]
    assert "Requeued job" in "".join(p.read_text() for p in sweep.glob(".submitit/*/*_0_log.*"))
    assert (sweep / "0" / "done.json").exists() and not (sweep / "0" / "interrupted.json").exists()
    _same_tables(sweep / "0", uninterrupted / "standalone")
