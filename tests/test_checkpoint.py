"""Checkpoints: SIGKILL at a checkpoint's heels, then `resume=true`, gives the uninterrupted
run's tables bit for bit; chunked runs equal one run; bad checkpoints fail early and clearly."""

from __future__ import annotations

import shutil
import signal
import subprocess
import sys
import time

import pandas as pd
import pytest

from spore_kit.checkpoint import CheckpointError
from spore_kit.errors import ConfigError
from spore_kit.experiment import run_experiment

RUN = ["duration=30", "metrics_bin=2", "snapshot_every=2", "progress=false", "seed=5"]
CMD = [sys.executable, "-c", "from spore_kit_cli.main import main; main()"]


def _spore_kit(*args, cwd):
    return subprocess.run([*CMD, *args], cwd=cwd, capture_output=True, text=True, timeout=900)


def _tables(directory):
    return [pd.read_parquet(directory / name) for name in ("metrics.parquet", "synapses.parquet")]


@pytest.fixture(scope="module")
def killed_and_resumed(tmp_path_factory):
    """(uninterrupted, no checkpoints) vs (checkpointed every 2 s, SIGKILLed, resumed) runs."""
    root = tmp_path_factory.mktemp("ckpt")
    out = _spore_kit(*RUN, f"hydra.run.dir={root / 'reference'}", cwd=root)
    assert out.returncode == 0, out.stderr[-2000:]
    killed = root / "killed"
    args = [*RUN, "checkpoint_every=2", f"hydra.run.dir={killed}"]
    proc = subprocess.Popen([*CMD, *args], cwd=root, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 600
    while not (killed / "checkpoint.pkl").exists() and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.02)
    time.sleep(0.3)  # into the next chunk: the kill lands anywhere after the first checkpoint
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    assert not (killed / "done.json").exists(), "the run finished before it was killed: lengthen RUN"
    at_kill = (killed / "checkpoint.pkl").stat().st_size
    resumed = _spore_kit(*args, "resume=true", cwd=root)
    assert resumed.returncode == 0, resumed.stderr[-2000:]
    return root, killed, at_kill, resumed.stdout + resumed.stderr


def test_resume_after_sigkill_equals_the_uninterrupted_run(killed_and_resumed):
    root, killed, at_kill, log = killed_and_resumed
    assert at_kill > 0 and "resuming from the checkpoint at t = " in log
    reference, resumed = _tables(root / "reference"), _tables(killed)
    pd.testing.assert_frame_equal(reference[0], resumed[0], check_exact=True)
    pd.testing.assert_frame_equal(reference[1], resumed[1], check_exact=True)
    assert sorted(resumed[0].t_s.unique()) == list(range(2, 32, 2))
    parts = [sorted(p.name for p in (d / "synapses.parquet").iterdir()) for d in (root / "reference", killed)]
    assert parts[0] == parts[1] and len(parts[0]) == 15  # one part per bin, the first with t = 0


def test_a_truncated_checkpoint_is_refused_clearly(killed_and_resumed, tmp_path):
    root, killed, _, _ = killed_and_resumed
    (tmp_path / "run").mkdir()
    data = (killed / "checkpoint.pkl").read_bytes()
    (tmp_path / "run" / "checkpoint.pkl").write_bytes(data[: len(data) // 2])
    out = _spore_kit(*RUN, "checkpoint_every=2", "resume=true", f"hydra.run.dir={tmp_path / 'run'}", cwd=tmp_path)
    assert out.returncode == 2
    assert "is truncated or corrupt" in out.stderr and "delete it to start the run over" in out.stderr
    assert not (tmp_path / "run" / "metrics.parquet").exists()  # refused before simulating


def test_a_checkpoint_of_another_seed_is_refused(killed_and_resumed, compose_config, tmp_path):
    _, killed, _, _ = killed_and_resumed
    shutil.copy(killed / "checkpoint.pkl", tmp_path / "checkpoint.pkl")
    run, groups = compose_config([*RUN[:-1], "seed=6", "checkpoint_every=2", "resume=true"])
    with pytest.raises(CheckpointError, match="belongs to another configuration"):
        run_experiment(run, out_dir=tmp_path, **groups)


def test_checkpoints_need_the_runtime_device(compose_config):
    with pytest.raises(ConfigError, match="checkpoint_every.*needs device=runtime"):
        compose_config(["device=standalone", "checkpoint_every=10"])
