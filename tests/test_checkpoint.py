"""Checkpoints on the runtime device (the default device's: test_faults.py): SIGKILL at a
checkpoint's heels, then `resume=true` in a new process, gives the uninterrupted run's tables
bit for bit; bad checkpoints (truncated, altered, foreign, of other versions or another seed,
an older pickle) are refused early, in one line, unread."""

from __future__ import annotations

import re
import shutil
import signal
import subprocess
import sys
import time

import pandas as pd
import pytest

from spore_kit.runtime.checkpoint import CheckpointError
from spore_kit.errors import ConfigError
from spore_kit.experiment import run_experiment

RUN = ["duration=60", "metrics_bin=2", "snapshot_every=2", "progress=false", "seed=5"]
CMD = [sys.executable, "-c", "from spore_kit.cli.main import main; main()"]


def _spore_kit(*args, cwd):
    return subprocess.run([*CMD, *args], cwd=cwd, capture_output=True, text=True, timeout=900)


def _tables(directory):
    return [pd.read_parquet(directory / name) for name in ("metrics.parquet", "synapses.parquet")]


# the runtime device on lane following, whose network compiles into 18 Cython modules where
# reaching's needs 46; the default device is killed at random moments in test_faults.py
DEVICE_TASK = (("runtime", "lane_following"),)


@pytest.fixture(scope="module", params=[pytest.param(d, marks=pytest.mark.slow, id=d[0]) for d in DEVICE_TASK])
def killed_and_resumed(request, tmp_path_factory):
    """(uninterrupted, no checkpoints) vs (checkpointed every 10 s, SIGKILLed, resumed) runs."""
    root = tmp_path_factory.mktemp("ckpt")
    device, task = request.param
    run = [*RUN, f"device={device}", f"task={task}"]
    out = _spore_kit(*run, f"hydra.run.dir={root / 'reference'}", cwd=root)
    assert out.returncode == 0, out.stderr[-2000:]
    killed = root / "killed"
    args = [*run, "checkpoint_every=10", f"hydra.run.dir={killed}"]
    proc = subprocess.Popen([*CMD, *args], cwd=root, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 600
    while not (killed / "checkpoint.npz").exists() and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.02)
    time.sleep(0.3)  # into the next chunk: the kill lands anywhere after the first checkpoint
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    assert not (killed / "done.json").exists(), "the run finished before it was killed: lengthen RUN"
    at_kill = (killed / "checkpoint.npz").stat().st_size
    resumed = _spore_kit(*args, "resume=true", cwd=root)
    assert resumed.returncode == 0, resumed.stderr[-2000:]
    return root, killed, at_kill, resumed.stdout + resumed.stderr, run


def test_resume_after_sigkill_equals_the_uninterrupted_run(killed_and_resumed):
    root, killed, at_kill, log, _ = killed_and_resumed
    resumed_at = float(re.search(r"resuming from the checkpoint at t = ([0-9.]+) s", log).group(1))
    assert at_kill > 0 and 10 <= resumed_at < 60
    assert f"simulating {60 - resumed_at:g} s" in log  # only the rest: the state came from the file
    reference, resumed = _tables(root / "reference"), _tables(killed)
    pd.testing.assert_frame_equal(reference[0], resumed[0], check_exact=True)
    pd.testing.assert_frame_equal(reference[1], resumed[1], check_exact=True)
    assert sorted(resumed[0].t_s.unique()) == list(range(2, 62, 2))
    parts = [sorted(p.name for p in (d / "synapses.parquet").iterdir()) for d in (root / "reference", killed)]
    assert parts[0] == parts[1] and len(parts[0]) == 30  # one part per bin, the first with t = 0


def test_a_truncated_checkpoint_is_refused_clearly(killed_and_resumed, tmp_path):
    root, killed, _, _, run = killed_and_resumed
    (tmp_path / "run").mkdir()
    data = (killed / "checkpoint.npz").read_bytes()
    (tmp_path / "run" / "checkpoint.npz").write_bytes(data[: len(data) // 2])
    out = _spore_kit(*run, "checkpoint_every=10", "resume=true", f"hydra.run.dir={tmp_path / 'run'}", cwd=tmp_path)
    assert out.returncode == 2
    assert "is truncated or corrupt" in out.stderr and "delete it to start the run over" in out.stderr
    assert not (tmp_path / "run" / "metrics.parquet").exists()  # refused before simulating


def _refused(run, tmp_path, checkpoint: bytes, name="checkpoint.npz"):
    """spore-kit resuming from `checkpoint` in a new directory: its stderr, after exit 2 and nothing written."""
    (tmp_path / "run").mkdir(exist_ok=True)
    (tmp_path / "run" / name).write_bytes(checkpoint)
    out = _spore_kit(*run, "checkpoint_every=10", "resume=true", f"hydra.run.dir={tmp_path / 'run'}", cwd=tmp_path)
    assert out.returncode == 2, out.stderr[-2000:]
    assert not (tmp_path / "run" / "metrics.parquet").exists()  # refused before simulating
    return out.stderr


def _rewritten(path, change) -> bytes:
    """The checkpoint's npz with `change(arrays, manifest)` applied, written again."""
    import io
    import json

    import numpy as np

    with np.load(path, allow_pickle=False) as stored:
        arrays = {name: stored[name].copy() for name in stored.files}
    manifest = json.loads(arrays["manifest"].tobytes())
    change(arrays, manifest)
    arrays["manifest"] = np.frombuffer(json.dumps(manifest).encode(), np.uint8)
    out = io.BytesIO()
    np.savez(out, **arrays)
    return out.getvalue()


def test_a_tampered_checkpoint_is_refused(killed_and_resumed, tmp_path):
    _, killed, _, _, run = killed_and_resumed

    def tamper(arrays, manifest):
        name = next(n for n in arrays if n != "manifest" and arrays[n].size > 0 and arrays[n].dtype.kind == "f")
        arrays[name] = arrays[name] + 1.0

    stderr = _refused(run, tmp_path, _rewritten(killed / "checkpoint.npz", tamper))
    assert "does not match its checksum (the file was altered)" in stderr and "checkpoint.npz" in stderr
    assert len([line for line in stderr.splitlines() if line.startswith("spore-kit:")]) == 1


def test_a_checkpoint_of_other_versions_is_refused(killed_and_resumed, tmp_path):
    _, killed, _, _, run = killed_and_resumed
    stderr = _refused(run, tmp_path, _rewritten(killed / "checkpoint.npz",
                                                lambda _, manifest: manifest["versions"].update(brian2="2.5.0")))
    assert "'brian2': '2.5.0'" in stderr and "resume with those versions" in stderr


def test_a_foreign_file_and_a_pickle_checkpoint_are_refused_unread(killed_and_resumed, tmp_path):
    import pickle

    _, _, _, _, run = killed_and_resumed
    stderr = _refused(run, tmp_path, b"PK\x03\x04 not a zip at all")
    assert "is truncated or corrupt" in stderr
    marker = tmp_path / "unpickled"
    payload = pickle.dumps(_Touch(str(marker)))  # unpickling it would create `marker`
    legacy = tmp_path / "legacy"
    legacy.mkdir()
    stderr = _refused(run, legacy, payload, name="checkpoint.pkl")
    assert "a pickle checkpoint of an older spore-kit, never loaded" in stderr and not marker.exists()


class _Touch:
    """A pickle that runs code when loaded: it creates a file."""

    def __init__(self, path):
        self.path = path

    def __reduce__(self):
        return (open, (self.path, "w"))


def test_a_checkpoint_of_another_seed_is_refused(killed_and_resumed, compose_config, tmp_path):
    _, killed, _, _, run = killed_and_resumed
    shutil.copy(killed / "checkpoint.npz", tmp_path / "checkpoint.npz")
    run, groups = compose_config([*(o for o in run if not o.startswith("seed=")), "seed=6", "checkpoint_every=10", "resume=true"])
    with pytest.raises(CheckpointError, match="belongs to another configuration"):
        run_experiment(run, out_dir=tmp_path, **groups)


def test_standalone_checkpoints_fall_where_every_clock_is_due(compose_config):
    """The library saves its memory in a control callback: every clock must be due there."""
    with pytest.raises(ConfigError, match=r"checkpoint_every=3.*multiple of 2 s on the standalone device"):
        compose_config(["device=standalone", "metrics_bin=2", "snapshot_every=4", "checkpoint_every=3"])
    with pytest.raises(ConfigError, match=r"checkpoint_every=0.05.*multiple of synapse.T_u=100"):
        compose_config(["device=standalone", "metrics_bin=0.05", "snapshot_every=0.05", "checkpoint_every=0.05"])
# appended to tests/test_checkpoint.py
@pytest.mark.parametrize("change, says", [
    ("dtype", "the resumed run's is float64"),
    ("shorter", "the resumed run's is float64"),
    ("time", "is not on the run's checkpoint grid"),
])  # fmt: skip
def test_a_checkpoint_of_another_layout_or_time_is_refused(killed_and_resumed, tmp_path, change, says):
    """Checksums recomputed, so only the checks against the resumed run's own state can tell:
    an array of another dtype or shape, or a time off the checkpoint grid, is refused in one line."""
    import numpy as np

    from spore_kit.runtime.checkpoint import _checksum

    _, killed, _, _, run = killed_and_resumed

    def alter(arrays, manifest):
        if change == "time":
            manifest["t_s"] -= 0.5  # the file holds the run's last checkpoint, at its end
        else:
            name = next(n for n in sorted(arrays) if n.startswith("state.network.network.") and arrays[n].dtype == np.float64
                        and arrays[n].size > 1)  # fmt: skip
            arrays[name] = arrays[name].astype(np.float32) if change == "dtype" else arrays[name][:-1]
        manifest["arrays"] = {n: _checksum(a) for n, a in arrays.items() if n != "manifest"}  # the file's own hash

    stderr = _refused(run, tmp_path, _rewritten(killed / "checkpoint.npz", alter))
    assert says in stderr, stderr[-2000:]
    assert len([line for line in stderr.splitlines() if line.startswith("spore-kit:")]) == 1, stderr[-2000:]
