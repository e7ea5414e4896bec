"""Events out and in: a run's events in tonic's format, which tonic reads back into the frames
the encoder binned; recordings (the run's own, tonic .npy, AEDAT4 written by iniVation's
dv-processing) replayed as the network's input, exactly; bad recordings refused in one line."""

from __future__ import annotations

import json
import sys

import dv_processing as dv
import numpy as np
import pandas as pd
import pytest
import tonic

from spore_kit.compose import compose
from spore_kit.errors import ConfigError
from spore_kit.experiment import run_experiment
from spore_kit.sensors.event_files import EVENTS_DTYPE, EventWriter, read_events
from spore_kit.cli.main import main as cli_main
from recordings import labelled_recording

RUN = ["task=reaching", "sensor=dvs_v2e", "duration=4", "metrics_bin=1", "snapshot_every=2", "progress=false", "seed=5"]


def _tables(out) -> tuple[pd.DataFrame, pd.DataFrame]:
    return pd.read_parquet(out / "metrics.parquet"), pd.read_parquet(out / "synapses.parquet")


@pytest.fixture(scope="module")
def recorded(tmp_path_factory):
    """A 4 s reaching run through v2e's noisy DVS, its events recorded: (run directory, tables)."""
    out = tmp_path_factory.mktemp("recorded")
    run, groups = compose([*RUN, "sensor.record=true"])
    run_experiment(run, out_dir=out, **groups)
    return out, _tables(out)


def test_tonic_reads_the_frames_the_encoder_binned(tmp_path):
    """The task, sensor and encoder of a run, driven for 150 control steps: the recording,
    binned by tonic's ToFrame at the network step, is every step's input spike counts."""
    run, groups = compose(RUN)
    env = groups["task"].build()
    encoder = groups["encoder"].build(env.frame_shape)
    steps = int(round(run.control_dt / run.dt))
    decoder = groups["decoder"].build(groups["network"].n_motor, run.dt * 1e-3, steps)
    sensor, rng = groups["sensor"].build(), np.random.default_rng(0)
    sensor.reset(env.reset(rng), rng)
    interval, n = run.control_dt * 1e-3, 150
    writer = EventWriter(tmp_path / "events", env.frame_shape, run.dt * 1e-3, interval, every=40)
    counts, seen = np.zeros((steps, encoder.n_neurons), np.int32), []
    for i in range(n):
        spikes = rng.random((steps, groups["network"].n_motor)) < 0.05
        result = env.step(decoder.decode(spikes), interval)
        events = sensor.events(result.frame, i * interval, (i + 1) * interval)
        writer.add(i * interval, env, result.frame, events, spikes)
        encoder.encode(events, i * interval, run.dt * 1e-3, counts)
        seen.append(counts.copy())
    writer.close()
    env.close()
    meta = json.loads((tmp_path / "events" / "meta.json").read_text())
    parts = sorted((tmp_path / "events").glob("part-*.npy"))
    assert [p.name for p in parts] == ["part-00000000.npy", "part-00000040.npy", "part-00000080.npy", "part-00000120.npy"]
    events = np.concatenate([np.load(p) for p in parts])
    assert events.dtype == EVENTS_DTYPE and events.size > 100
    to_frame = tonic.transforms.ToFrame(sensor_size=tuple(meta["sensor_size"]), time_window=meta["dt_us"], start_time=0,
                                        end_time=n * steps * meta["dt_us"])  # fmt: skip
    frames = to_frame(events)  # (step, polarity, y, x)
    assert frames.shape[0] == n * steps
    per_pixel = frames.sum(axis=1).reshape(n * steps, -1)
    expected = np.zeros((n * steps, encoder.n_neurons), np.int64)
    for m in range(encoder.neurons_of_pixel.shape[1]):
        np.add.at(expected.T, encoder.neurons_of_pixel[:, m], per_pixel.T)
    np.testing.assert_array_equal(expected, np.concatenate(seen))


def test_a_replayed_recording_is_the_run_that_recorded_it(recorded, tmp_path):
    """Its own events give the same input spikes, so the same closed loop: tables equal; the
    same events written to AEDAT4 by dv-processing read back equal."""
    out, (metrics, synapses) = recorded
    assert (metrics[metrics.metric == "events"].value > 0).all()
    run, groups = compose([*RUN, "sensor=recorded", f"sensor.path={out / 'events'}"])
    run_experiment(run, out_dir=tmp_path / "replay", **groups)
    again = _tables(tmp_path / "replay")
    pd.testing.assert_frame_equal(again[0], metrics)
    pd.testing.assert_frame_equal(again[1], synapses)

    events = read_events(out / "events").events
    config = dv.io.MonoCameraWriter.EventOnlyConfig("spore-kit", (16, 16))
    writer = dv.io.MonoCameraWriter(str(tmp_path / "run.aedat4"), config)
    store = dv.EventStore()
    for e in events:
        store.push_back(int(e["t"]), int(e["x"]), int(e["y"]), bool(e["p"]))
    writer.writeEvents(store)
    del writer  # closes the file
    from_aedat = read_events(tmp_path / "run.aedat4")  # the same events: the same replay
    np.testing.assert_array_equal(from_aedat.events, events)
    assert (from_aedat.width, from_aedat.height) == (16, 16)
    compose([*RUN, "sensor=recorded", f"sensor.path={tmp_path / 'run.aedat4'}"])  # accepted as the input


def _npy(tmp_path, events, size=(16, 16, 2)):
    path = tmp_path / "rec.npy"
    np.save(path, events)
    (tmp_path / "rec.json").write_text(json.dumps({"sensor_size": list(size)}))
    return path


def _events(t=(10, 20, 30), x=(1, 2, 3), dtype=EVENTS_DTYPE):
    out = np.zeros(len(t), dtype)
    out["t"], out["x"], out["y"] = t, x, 4
    return out


BAD = {
    "wrong dtype": (lambda p: _npy(p, np.zeros((3, 4), np.int64)), "dtype int64 is not tonic's events"),
    "float times": (lambda p: _npy(p, _events(dtype=[("x", "i2"), ("y", "i2"), ("t", "f8"), ("p", "?")])),
                    "x, y, t and p must be integers"),
    "out of range": (lambda p: _npy(p, _events(x=(1, 16, 3))), "event 1 has x=16, outside the 16 x 16 sensor"),
    "unsorted": (lambda p: _npy(p, _events(t=(10, 30, 20))), "times are not sorted: event 2 at t=20 us comes after t=30 us"),
    "no size": (lambda p: (np.save(p / "bare.npy", _events()), p / "bare.npy")[1], "no bare.json beside it"),
    "not aedat4": (lambda p: (p / "x.aedat4").write_bytes(b"#!AER-DAT4.0\r\ngarbage") and p / "x.aedat4",
                   "not a readable AEDAT4 file"),
    "another camera": (lambda p: _npy(p, _events(), size=(32, 32, 2)), "was recorded by a 32 x 32 sensor; the task's camera is 16 x 16"),
}  # fmt: skip


@pytest.mark.parametrize("case", BAD)
def test_a_bad_recording_is_refused_naming_the_file(case, tmp_path):
    make, problem = BAD[case]
    path = make(tmp_path)
    with pytest.raises(ConfigError) as err:
        compose(["task=reaching", "sensor=recorded", f"sensor.path={path}"])
    [(key, value, rule)] = err.value.violations
    assert key == "sensor.path" and value == str(path) and problem in rule, rule


def test_the_command_refuses_a_bad_recording_in_one_line_before_running(tmp_path, monkeypatch, capsys):
    path = _npy(tmp_path, _events(t=(10, 30, 20)))
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "argv", ["spore-kit", "sensor=recorded", f"sensor.path={path}"])
    with pytest.raises(SystemExit) as exited:
        cli_main()
    assert exited.value.code == 2
    lines = [text for text in capsys.readouterr().err.splitlines() if text.strip()]
    assert lines == ["spore-kit: invalid configuration:",
                     f"  sensor.path='{path}': times are not sorted: event 2 at t=20 us comes after t=30 us"]  # fmt: skip
    assert not list(tmp_path.rglob("*.parquet"))  # nothing ran


def test_recording_with_checkpoints_is_refused():
    with pytest.raises(ConfigError, match="sensor.record=True: cannot resume a recording"):
        compose(["sensor.record=true", "checkpoint_every=250"])


def test_the_labelled_task_rewards_the_group_of_the_label_at_each_time(tmp_path):
    """Label 0 in [0, 1) s, nothing in [1, 1.5), label 1 in [1.5, 2.5): the group of the
    label is rewarded as pattern matching rewards it; the window restarts with each label."""
    from spore_kit.tasks.labelled_recording import LabelledRecording
    from spore_kit.tasks.pattern_matching import pattern_reward

    task = LabelledRecording(path=str(labelled_recording(tmp_path, seconds=3))).build()
    assert task.frame_shape == (8, 8) and task.n_groups == 2
    frame = task.reset(np.random.default_rng(0))
    assert frame.shape == (8, 8) and not frame.any()
    lead_0 = np.array([1.0, 0.0])  # 1 spike of group 0 per 10 ms: 100 Hz once the 0.5 s window is full
    rewards, targets = [], []
    for _ in range(250):
        result = task.step(lead_0, 0.01)
        rewards.append(result.reward)
        targets.append(result.info["target"])
    rewards, targets = np.array(rewards), np.array(targets)
    assert (targets[:100] == 0).all() and (targets[100:150] == -1).all() and (targets[150:] == 1).all()
    assert rewards[49] == pytest.approx(pattern_reward(np.array([100.0, 0.0]), 0, 0.2, 25.0))  # the window full
    assert rewards[0] == 0  # the label begins: the window restarts empty
    assert (rewards[1:100] > 0).all() and (rewards[100:] == 0).all()  # group 0 never earns label 1's reward
    assert task.bin_metrics() == {"correct_fraction": 99 / 200}


def test_a_labelled_recording_runs_open_loop(tmp_path):
    path = labelled_recording(tmp_path)
    run, groups = compose(["task=labelled_recording", f"sensor.path={path}", "duration=4", "metrics_bin=2",
                           "snapshot_every=2", "progress=false"])  # fmt: skip
    assert groups["task"].path == str(path)  # the sensor's recording, through the config
    metrics = pd.read_parquet(run_experiment(run, out_dir=tmp_path / "run", **groups)["metrics"])
    wide = metrics.pivot(index="t_s", columns="metric", values="value")
    assert list(wide.labelled) == [2, 1]  # labels begin at 0, 1.5 and 3 s
    # Poisson, 30 events per pixel and s on 32 pixels, during 1.5 s of the first bin: 1440 +- 38
    assert abs(wide.events.iloc[0] - 1440) < 5 * 38 and "correct_fraction" in wide


def test_labels_that_overlap_or_outnumber_the_groups_are_refused(tmp_path):
    path = labelled_recording(tmp_path, seconds=3)
    meta = json.loads(path.with_suffix(".json").read_text())
    with pytest.raises(ConfigError, match=r"decoder.n_groups=1: must be at least the task's 2 classes"):
        compose(["task=labelled_recording", f"sensor.path={path}", "decoder.n_groups=1"])
    meta["labels"][1][0] = 900_000
    path.with_suffix(".json").write_text(json.dumps(meta))
    with pytest.raises(ConfigError, match=r"label 1 \[900000, 2500000, 1\] starts before label 0 ends"):
        compose(["task=labelled_recording", f"sensor.path={path}"])
