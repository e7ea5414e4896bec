"""Back-end guards: standalone devices (which skip network_operation) and missing compilers."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import brian2
import numpy as np
import pytest

from spore_kit.runtime import backend
from spore_kit.errors import BackendError

ROOT = Path(__file__).resolve().parents[1]


def test_cpp_standalone_is_refused():
    brian2.set_device("cpp_standalone", build_on_run=False)
    try:
        with pytest.raises(BackendError, match="network_operation"):
            backend.configure("cython")
    finally:
        brian2.set_device("runtime")
        brian2.device.reinit()
        brian2.device.activate()


def test_missing_compiler_is_a_clear_error(monkeypatch, tmp_path):
    monkeypatch.setenv("PATH", str(tmp_path))
    monkeypatch.setenv("CXX", "no-such-compiler")
    with pytest.raises(BackendError, match="C\\+\\+ compiler"):
        backend.configure("cython")


def test_unknown_target_is_refused():
    with pytest.raises(BackendError, match="target"):
        backend.configure("gpu")


@pytest.mark.slow
def test_benchmark_runs_on_a_tiny_duration():
    out = subprocess.run(
        [sys.executable, str(ROOT / "benchmarks" / "closed_loop.py"), "--seconds", "0.2", "--tasks", "lane_following",
         "--skip-cold"],  # the cold build is the warm build in an empty directory: the slowest part, not another path
        # lane following: its runtime-device (Cython) modules are test_lane_following.py's, compiled once
        capture_output=True, text=True, timeout=900,
    )  # fmt: skip
    assert out.returncode == 0, out.stderr
    for line in ("standalone compile: warm", "closed loop, standalone", "closed loop, runtime", "network alone",
                 "environment alone", "NEST", "peak memory"):  # fmt: skip
        assert line in out.stdout, out.stdout


@pytest.mark.slow
def test_the_network_copies_benchmark_runs_two_copies():
    """benchmarks/network_copies.py on lane following (the smaller network), two copies,
    the copies' pairs counted by the benchmark itself (block-diagonal, nothing across copies)."""
    out = subprocess.run([sys.executable, str(ROOT / "benchmarks" / "network_copies.py"), "--seconds", "0.5",
                          "--repeats", "1", "--copies", "2", "--tasks", "lane_following"],
                         capture_output=True, text=True, timeout=900)  # fmt: skip
    assert out.returncode == 0, out.stderr
    rows = [line for line in out.stdout.splitlines() if line.startswith("| lane_following")]
    assert [row.split("|")[2].strip() for row in rows] == ["2"], out.stdout
    ceiling = rows[0].split("|")[8].strip()  # the batch's ceiling: the environment's compiled calls only
    assert ceiling.endswith("x") and float(ceiling[:-1]) > 0, rows[0]


@pytest.mark.slow
def test_the_dense_pairs_benchmark_times_both_loops():
    """benchmarks/dense_pairs.py on lane following with R-max, one round: a rate for Brian2's
    and for the nested loop, and their ratio."""
    out = subprocess.run([sys.executable, str(ROOT / "benchmarks" / "dense_pairs.py"), "--seconds", "0.5",
                          "--rounds", "1", "--tasks", "lane_following", "--rules", "rmax", "--loops", "brian2", "nested"],
                         capture_output=True, text=True, timeout=900)  # fmt: skip
    assert out.returncode == 0, out.stderr
    row = next(line for line in out.stdout.splitlines() if line.startswith("| rmax | lane_following"))
    base, nested, ratio = (cell.split()[0] for cell in row.strip("|").split("|")[2:])
    assert float(base) > 0 and float(nested) > 0 and float(ratio.rstrip("x")) > 0, row


def test_timed_calls_times_a_compiled_call_and_puts_it_back():
    """benchmarks/closed_loop.timed_calls: the DVS kernel, called by a real sensor on two
    frames, is timed (> 0) and is the module's own function again afterwards."""
    sys.path.insert(0, str(ROOT / "benchmarks"))
    try:
        from closed_loop import timed_calls
    finally:
        sys.path.remove(str(ROOT / "benchmarks"))
    from spore_kit.sensors import dvs

    kernel = dvs.log_events
    camera = dvs.DVS().build()
    frame = np.full((4, 8), 100.0, np.float32)
    camera.reset(frame)
    with timed_calls([("spore_kit.sensors.dvs", "log_events")]) as spent:
        events = camera.events(frame * 2, 0.0, 0.01)
    assert len(events) == frame.size * 3  # ln(201/101) = 0.69: three thresholds of 0.2 per pixel
    assert spent["log_events"] > 0 and dvs.log_events is kernel


def test_the_experiment_set_benchmark_expands_the_reproductions_presets():
    """benchmarks/experiment_set.py extrapolates from the jobs `spore-kit-reproduce --run` runs:
    the presets' sweeps expand to the paper's sizes (3 priors x 8 seeds, annealing x 12 seeds)."""
    out = subprocess.run([sys.executable, str(ROOT / "benchmarks" / "experiment_set.py"), "--list"],
                         capture_output=True, text=True, timeout=300)  # fmt: skip
    assert out.returncode == 0, out.stderr
    assert out.stdout.splitlines() == [
        "kaiser2019/random_policy 24 jobs of 3600 s = 24 simulated h",
        "kaiser2019/reaching_priors 24 jobs of 18000 s = 120 simulated h",
        "kaiser2019/lane_annealing 24 jobs of 18000 s = 120 simulated h",
        "kaiser2019/reaching_prior_13h 4 jobs of 46800 s = 52 simulated h",
    ]
