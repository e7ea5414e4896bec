"""The reaching task's pieces on real pybullet renders, and a short closed-loop run."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from spore_kit.decoders.circular import Circular
from spore_kit.encoders.pixel_axis import PixelAxisEncoder
from spore_kit import plots
from spore_kit.experiment import run_experiment
from spore_kit.sensors.base import Events
from spore_kit.sensors.dvs import DVS
from spore_kit.tasks import reaching
from spore_kit.tasks.reaching import Reaching, reaching_reward


@pytest.fixture
def scene():
    task = Reaching().build()
    task.reset(np.random.default_rng(0))
    yield task
    task.close()


def _drive(task, camera, velocity, seconds, interval=0.01):
    camera.reset(task.render())
    n = 0
    for step in range(int(round(seconds / interval))):
        res = task.step(np.asarray(velocity, float), interval)
        n += len(camera.events(res.frame, step * interval, (step + 1) * interval))
    return n


@pytest.mark.parametrize("model", ["log", "gazebo_plugin"])
def test_moving_ball_gives_events_still_ball_none(scene, model):
    camera = DVS(model=model).build()
    scene._place(np.array([-5.0, -5.0]))
    assert _drive(scene, camera, (0.0, 0.0), 2.0) == 0
    assert _drive(scene, camera, (2.0, 0.0), 2.0) > 20


def test_log_events_barely_depend_on_frame_rate():
    """Same motion at 50 and 200 frames/s: the log model's counts agree within 15%."""
    task = Reaching(physics_dt=0.005).build()
    task.reset(np.random.default_rng(0))
    counts = []
    for interval in (0.02, 0.005):
        task._place(np.array([-7.0, -7.0]))  # the path passes 5 m from the centre: no reach
        counts.append(_drive(task, DVS().build(), (2.0, 0.5), 4.0, interval))
    task.close()
    assert counts[0] > 50 and abs(counts[0] - counts[1]) < 0.15 * counts[0], counts


def test_gazebo_plugin_semantics():
    """uint8 levels, strictly greater than the threshold, one event per pixel, reference snaps."""
    cam = DVS(model="gazebo_plugin", intensity_threshold=10).build()
    frame = np.full((2, 3), 100.0)
    cam.reset(frame)
    nxt = frame.copy()
    nxt[0, 0], nxt[0, 1], nxt[1, 2] = 110.0, 160.0, 50.0  # +10 (no event), +60 (one), -50 (one OFF)
    ev = cam.events(nxt, 0.0, 0.01)
    assert sorted(zip(ev.y, ev.x, ev.polarity)) == [(0, 1, 1), (1, 2, -1)]
    assert np.all(ev.t_s == 0.01)
    assert cam.events(nxt, 0.01, 0.02).x.size == 0  # reference snapped to the new values
    nxt[0, 0] = 111.0  # its reference is still 100 (no event fired at +10): 111 - 100 > 10
    later = cam.events(nxt, 0.02, 0.03)
    assert list(zip(later.y, later.x, later.polarity)) == [(0, 0, 1)]


def test_log_model_emits_one_event_per_threshold_at_interpolated_times():
    cam = DVS(contrast_threshold=0.2).build()
    cam.reset(np.full((1, 1), 99.0))  # L = ln(100)
    ev = cam.events(np.full((1, 1), 100.0 * math.exp(0.5) - 1), 1.0, 2.0)  # L rises by 0.5
    assert len(ev) == 2 and set(ev.polarity) == {1}
    np.testing.assert_allclose(ev.t_s, [1.4, 1.8])  # crossings at +0.2, +0.4 of a linear +0.5


def test_axis_neurons_fire_with_their_row_and_column():
    enc = PixelAxisEncoder(16, 16)
    assert enc.n_neurons == 288
    counts = np.zeros((10, 288), np.int32)
    ev = Events(np.array([3, 3, 7]), np.array([5, 5, 2]), np.array([1, -1, 1], np.int8), np.array([0.0, 0.0042, 0.0099]))
    enc.encode(ev, 0.0, 0.001, counts)
    assert counts[0, 5 * 16 + 3] == 1 and counts[4, 5 * 16 + 3] == 1 and counts[9, 2 * 16 + 7] == 1
    assert counts[:, 256 + 5].sum() == 2 and counts[:, 256 + 2].sum() == 1  # rows
    assert counts[:, 272 + 3].sum() == 2 and counts[:, 272 + 7].sum() == 1  # columns
    assert counts.sum() == 9


@pytest.mark.parametrize("k", range(8))
def test_decoder_pushes_along_each_neurons_direction(k):
    dec = Circular(tau_ms=100.0, gain=0.05).build(8, 0.001, 10)
    spikes = np.zeros((10, 8), np.int32)
    spikes[3, k] = 1
    v = dec.decode(spikes)
    angle = 2 * math.pi * (k + 1) / 8
    np.testing.assert_allclose(v / np.hypot(*v), [math.cos(angle), math.sin(angle)], atol=1e-12)
    # one spike aged 7 steps: activity exp(-7 ms/100 ms)/0.1 s, times the gain
    assert math.isclose(np.hypot(*v), 0.05 * math.exp(-0.07) / 0.1, rel_tol=1e-12)


@pytest.mark.parametrize(
    "beta_deg, speed, want",
    [
        (0.0, 1.0, 35 * 32),
        (22.5, 4.0, 35 * 2 * 1.5**5),
        (45.0, 1.0, 35.0),
        (120.0, 0.25, 35 * 0.5),
        (0.0, 0.05, 0.0),
    ],
)
def test_reward_at_chosen_angles_and_speeds(beta_deg, speed, want):
    b = math.radians(beta_deg)
    v = speed * np.array([math.cos(b), math.sin(b)])
    assert reaching_reward(v, np.array([3.0, 0.0]), 45.0, 0.1) == pytest.approx(want, rel=1e-9)


def test_reaching_the_goal_resets_the_ball(scene):
    scene._place(np.array([3.5, 0.0]))
    res = scene.step(np.array([-2.0, 0.0]), 1.0)  # 2 m towards the centre: inside the 2 m disc
    assert res.counts == {"reaches": 1}
    assert np.hypot(*scene.position()) >= scene.cfg.reset_min_distance_m
    assert scene.step(np.zeros(2), 0.1).counts == {"reaches": 0}


@pytest.mark.parametrize("reach, counted", [("overlap", 1), ("centre", 0)])
def test_reach_criterion_touching_or_centre_inside(reach, counted):
    """At 3 m from the centre the 2 m ball overlaps the 2 m goal disc, its centre is outside."""
    task = Reaching(reach=reach).build()
    try:
        task.reset(np.random.default_rng(0))
        task._place(np.array([3.5, 0.0]))
        assert task.step(np.array([-0.5, 0.0]), 1.0).counts == {"reaches": counted}
    finally:
        task.close()


def test_commands_above_the_speed_limit_keep_their_direction(scene):
    scene._place(np.array([-5.0, -5.0]))
    scene.step(np.array([300.0, 400.0]), 0.5)  # 500 m/s commanded, 6 m/s allowed
    assert np.subtract(scene.position(), (-5.0, -5.0)) == pytest.approx((0.6 * 3.0, 0.8 * 3.0), abs=0.02)


def test_walls_hold_the_ball(scene):
    scene._place(np.array([0.0, 5.0]))
    scene.step(np.array([0.0, 3.0]), 5.0)
    assert scene.position()[1] == pytest.approx(10.0 - 2.0, abs=0.05)


def test_closed_loop_run_writes_tidy_tables(tmp_path, compose_config):
    """The default device; the runtime device's closed loop is tested on lane following, whose
    network compiles into 18 Cython modules where reaching's needs 46 (test_lane_following.py)."""
    run, groups = compose_config(["duration=20", "metrics_bin=10", "snapshot_every=10", "progress=false", "seed=4"])
    paths = run_experiment(run, out_dir=tmp_path, **groups)
    metrics = pd.read_parquet(paths["metrics"])
    assert list(metrics.columns) == ["t_s", "metric", "value"]
    assert sorted(metrics.t_s.unique()) == [10.0, 20.0]
    wanted = {"reward_mean", "reaches", "weak_synapses", "active_fraction", "motor_rate_hz", "events", "learning_rate",
              "synops_per_s", "activation_sparsity", "connection_sparsity", "footprint_bytes"}
    assert wanted <= set(metrics.metric)
    wide = metrics.pivot(index="t_s", columns="metric", values="value")
    assert (wide.motor_rate_hz > 0).all() and (wide.events > 0).all()
    assert (wide.weak_synapses <= 23040).all() and ((wide.active_fraction > 0) & (wide.active_fraction <= 1)).all()
    syn = pd.read_parquet(paths["synapses"])
    assert list(syn.columns) == ["t_s", "pre", "post", "k", "theta", "w"]
    assert sorted(syn.t_s.unique()) == [0.0, 10.0, 20.0]
    first = syn[syn.t_s == 0.0]
    assert len(first) == 23040
    per_pair = first.groupby(["pre", "post"]).k.apply(lambda k: tuple(sorted(k)))
    assert len(per_pair) == 288 * 8 and set(per_pair) == {tuple(range(10))}
    # theta ~ N(0.8, 0.6) clipped at 0: the clipped mass is Phi(-0.8/0.6) = 0.0912
    assert abs(np.mean(first.theta == 0) - 0.0912) < 4 * np.sqrt(0.0912 * 0.9088 / len(first))
    np.testing.assert_allclose(first.w, np.exp(first.theta - 3.0), rtol=1e-12)  # mapped at t = 0
    figure = plots.summary_of(tmp_path, groups["task"].performance, run.metrics_bin, run.control_dt)  # from the tables
    assert figure == tmp_path / "summary.png" and figure.stat().st_size > 10_000


@pytest.mark.slow
def test_same_seed_same_tables_other_seed_differs(tmp_path, compose_config):
    """The default device (the runtime device's: test_lane_following.py, where its Cython
    modules compile)."""
    tables = []
    for seed, sub in ((7, "a"), (7, "b"), (8, "c")):
        run, groups = compose_config([f"seed={seed}", "duration=2", "metrics_bin=1", "snapshot_every=1", "progress=false"])
        tables.append(pd.read_parquet(run_experiment(run, out_dir=tmp_path / sub, **groups)["synapses"]))
    pd.testing.assert_frame_equal(tables[0], tables[1])
    assert not tables[0].theta.equals(tables[2].theta)


def numpy_ball_frame(task, x: float, y: float) -> np.ndarray:
    """The analytic frame in numpy (the compiled kernel's formulation, products through BLAS)."""
    r = task.cfg.ball_radius_m
    to_eye = np.array([-x, -y, task.eye_z])
    b = task.rays @ to_eye
    disc = b * b - (x * x + y * y + task.eye_z**2 - r * r)
    frame = np.full(task.rays.shape[0], reaching._GROUND_GRAY, np.float32)
    hit = disc > 0
    normals = to_eye - (b[hit] + np.sqrt(disc[hit]))[:, None] * task.rays[hit]
    frame[hit] = reaching._AMBIENT + reaching._DIFFUSE / r * np.maximum(normals @ np.array(reaching._LIGHT), 0.0)
    return frame.reshape(task.frame_shape)


def test_compiled_ball_frame_equals_numpy_to_the_last_bit_of_a_float32():
    """The kernel sums the dot products in order, BLAS in its own: float64 results differ in
    their last bits, so a float32 gray level may round to its neighbour (47 of 1.45 million
    ball pixels at 200 000 positions), the ball's outline never."""
    task = Reaching().build()
    try:
        ball, ground = 0, reaching._GROUND_GRAY
        for x, y in np.random.default_rng(5).uniform(-8, 8, size=(3000, 2)):
            want, got = numpy_ball_frame(task, float(x), float(y)), task.render((float(x), float(y)))
            assert np.array_equal(want == ground, got == ground)
            np.testing.assert_array_max_ulp(got, want, maxulp=1)
            ball += np.count_nonzero(got != ground)
        assert ball > 3000 * 4  # the ball covers ~7 pixels of 256
    finally:
        task.close()


def test_analytic_renderer_matches_tinyrenderer():
    """Same ball outline at random positions, and nearly the same DVS events on a drive."""
    tiny, analytic = Reaching(renderer="tiny").build(), Reaching(renderer="analytic").build()
    rng = np.random.default_rng(3)
    for task in (tiny, analytic):
        task.reset(np.random.default_rng(0))
    mismatched, pixels = 0, 0
    for xy in rng.uniform(-8, 8, size=(300, 2)):
        tiny._place(xy)
        analytic._place(xy)
        a, b = tiny.render() > 75, analytic.render() > 75  # the ground is 71
        mismatched += np.count_nonzero(a != b)
        pixels += np.count_nonzero(a)
    assert mismatched < 0.1 * pixels  # facets of TinyRenderer's sphere mesh vs the true sphere
    counts = []
    for task in (tiny, analytic):
        task._place(np.array([-7.0, -6.0]))
        camera = DVS().build()
        camera.reset(task.render())
        per_frame = []
        for k in range(2000):
            heading = 0.3 * np.sin(k / 200)
            frame = task.step(np.array([2 * np.cos(heading), 1.5 * np.sin(heading + 1)]), 0.01).frame
            per_frame.append(len(camera.events(frame, k * 0.01, (k + 1) * 0.01)))
        counts.append(np.array(per_frame))
        task.close()
    assert abs(counts[1].sum() - counts[0].sum()) < 0.1 * counts[0].sum()
    assert np.corrcoef(*counts)[0, 1] > 0.6


def test_a_relative_output_directory_is_the_callers_on_the_standalone_device(tmp_path, monkeypatch, compose_config):
    """The standalone library runs with its project as the working directory: results must
    still land where the caller meant."""
    monkeypatch.chdir(tmp_path)
    run, groups = compose_config(["duration=1", "metrics_bin=1", "snapshot_every=1", "progress=false", "device=standalone"])
    paths = run_experiment(run, out_dir="relative/out", **groups)
    assert paths["metrics"] == tmp_path / "relative" / "out" / "metrics.parquet" and paths["metrics"].exists()
