"""Faults at random moments: a run SIGKILLed again and again while it writes metrics, snapshots
and checkpoints resumes to the uninterrupted run's tables; so does a joblib sweep killed
mid-way and repeated with resume=true; a full disk stops a run in one line and keeps what was
written. And no pickle is ever loaded. (Every comparison is between separate processes: the
same seed gives the same tables across processes.)"""

from __future__ import annotations

import os
import re
import resource
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

CMD = [sys.executable, "-P", "-c", "from spore_kit.cli.main import main; main()"]
ROOT = Path(__file__).resolve().parents[1]
# reaching on 8x8 pixels and 4 motors: its own compiled model, 3200 synapses, small tables
# (the model of docs/extending.md's small_reaching preset: compiled once for both)
SMALL = ["task.resolution=8", "network.n_motor=4", "metrics_bin=1", "snapshot_every=1", "progress=false", "seed=3"]


def _tables(directory: Path) -> list[pd.DataFrame]:
    return [pd.read_parquet(directory / name) for name in ("metrics.parquet", "synapses.parquet")]


def _assert_same_tables(a: Path, b: Path) -> None:
    for x, y in zip(_tables(a), _tables(b)):
        pd.testing.assert_frame_equal(x, y, check_exact=True)


def _run(args, cwd, **kw):
    return subprocess.run([*CMD, *args], cwd=cwd, capture_output=True, text=True, timeout=900, **kw)


@pytest.mark.slow
def test_ten_random_kills_resume_to_the_uninterrupted_tables(tmp_path):
    run = [*SMALL, "duration=100", "checkpoint_every=4"]
    assert _run([*SMALL, "duration=1", f"hydra.run.dir={tmp_path / 'build'}"], tmp_path).returncode == 0  # compiles
    started = time.monotonic()
    reference = _run([*run, f"hydra.run.dir={tmp_path / 'reference'}"], tmp_path)
    assert reference.returncode == 0, reference.stderr[-3000:]
    wall = time.monotonic() - started  # a whole run's wall time, startup included, no compiling
    rng = np.random.default_rng(20261220)
    killed, kills, attempts = tmp_path / "killed", 0, 0
    while kills < 10:
        attempts += 1
        assert attempts <= 40, f"only {kills} kills landed in {attempts - 1} attempts"
        proc = subprocess.Popen([*CMD, *run, "resume=true", f"hydra.run.dir={killed}"], cwd=tmp_path,
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)  # fmt: skip
        try:
            proc.wait(timeout=rng.uniform(0.2, 1.0) * wall)  # a random moment of the run
        except subprocess.TimeoutExpired:
            proc.send_signal(signal.SIGKILL)
            proc.wait()
            kills += 1
            continue
        assert proc.returncode == 0
        break  # it finished between kills: start it over to place the rest
    final = _run([*run, "resume=true", f"hydra.run.dir={killed}"], tmp_path)
    assert final.returncode == 0, final.stderr[-3000:]
    assert kills == 10 or (killed / "done.json").exists()
    _assert_same_tables(tmp_path / "reference", killed)


@pytest.mark.slow
def test_a_killed_joblib_sweep_resumes_to_the_uninterrupted_tables(tmp_path):
    sweep = ["-m", "hydra/launcher=joblib", "hydra.launcher.n_jobs=2", *SMALL, "duration=30", "seed=0,1",
             "checkpoint_every=4"]  # fmt: skip
    reference = _run([*sweep, f"hydra.sweep.dir={tmp_path / 'reference'}"], tmp_path)
    assert reference.returncode == 0, reference.stderr[-3000:]
    killed = tmp_path / "killed"
    proc = subprocess.Popen([*CMD, *sweep, f"hydra.sweep.dir={killed}"], cwd=tmp_path, start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)  # fmt: skip
    deadline = time.monotonic() + 600
    while not list(killed.glob("*/checkpoint.npz")) and time.monotonic() < deadline:
        time.sleep(0.05)
    time.sleep(1.0)  # mid-way: some jobs checkpointed, none done
    os.killpg(proc.pid, signal.SIGKILL)  # the launcher and its workers
    proc.wait()
    assert not (killed / "sweep.parquet").exists()
    resumed = _run([*sweep, "resume=true", f"hydra.sweep.dir={killed}"], tmp_path)
    assert resumed.returncode == 0, resumed.stderr[-3000:]
    for job in range(2):
        _assert_same_tables(tmp_path / "reference" / str(job), killed / str(job))
    joined = [pd.read_parquet(d / "sweep.parquet") for d in (tmp_path / "reference", killed)]
    pd.testing.assert_frame_equal(*joined, check_exact=True, check_like=True)


def _limited(limit: int):
    def setup():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # a write past the limit fails (EFBIG) instead of killing
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
    return setup


@pytest.mark.slow
def test_a_full_disk_stops_the_run_in_one_line_and_keeps_what_was_written(tmp_path):
    run = [*SMALL, "duration=12", "checkpoint_every=4"]
    first = _run([*run, f"hydra.run.dir={tmp_path / 'first'}"], tmp_path)  # builds the model: no compiling below
    assert first.returncode == 0, first.stderr[-3000:]
    size = (tmp_path / "first" / "checkpoint.npz").stat().st_size
    full = tmp_path / "full"
    out = _run([*run, f"hydra.run.dir={full}"], tmp_path, preexec_fn=_limited(size // 2))  # no checkpoint fits
    assert out.returncode == 1
    last = out.stderr.strip().splitlines()[-1]
    assert re.fullmatch(rf"spore-kit: cannot write {re.escape(str(full))}/\S+: File too large", last), last
    metrics = pd.read_parquet(full / "metrics.parquet")  # what was written before the full disk is intact
    assert sorted(metrics.t_s.unique()) == [1.0, 2.0, 3.0]  # the first checkpoint (t = 4 s, before its bin) did not fit
    assert not (full / "checkpoint.npz").exists() and not (full / "done.json").exists()


def test_no_pickle_is_loaded_anywhere_in_the_package():
    """The package's sources never unpickle: no pickle/joblib/torch loading, no numpy load
    without allow_pickle=False, no Brian2 store or restore through a file (a pickle)."""
    banned = re.compile(r"pickle\.loads?\(|read_pickle|joblib\.load|torch\.load|allow_pickle=True|"
                        r"np\.load\((?![^)]*allow_pickle=False)|(?:store|restore)\([^)]*filename=|yaml\.load\((?!.*SafeLoader)")
    sources = [p for d in ("spore_kit", "cli") for p in (ROOT / d).rglob("*.py")]
    found = [f"{p.relative_to(ROOT)}: {m.group(0)}" for p in sources for m in banned.finditer(p.read_text())]
    assert not found, found
    assert len(sources) > 40
