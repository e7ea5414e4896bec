"""The lane-following task's pieces on real pybullet renders, and a short closed-loop run."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pandas as pd
import pytest
from experiment_scripts import experiment

from spore_kit.decoders.steering import Steering
from spore_kit.encoders.pooled import Pooled
from spore_kit.errors import NumericalError
from spore_kit.experiment import run_experiment
from spore_kit.sensors.base import Events
from spore_kit.sensors.dvs import DVS
from spore_kit.results import job_means
from spore_kit.tasks.lane_following import LaneFollowing, LaneFollowingTask, lane_reward
from spore_kit.tasks.track import Track, TrackGeometry


def _polyline(track: Track, step: float = 0.001):
    """The centre line by Euler-integrating the segments' curvature in small steps."""
    x = y = heading = s = 0.0
    pts = [(x, y, s)]
    for seg in track.segments:
        length = seg[1] if seg[0] == "straight" else seg[1] * math.radians(abs(seg[2]))
        curvature = 0.0 if seg[0] == "straight" else math.copysign(1 / seg[1], seg[2])
        n = int(math.ceil(length / step))
        for _ in range(n):
            heading += curvature * length / n / 2
            x, y = x + length / n * math.cos(heading), y + length / n * math.sin(heading)
            heading += curvature * length / n / 2
            s += length / n
            pts.append((x, y, s))
    return np.array(pts)


@pytest.mark.parametrize("per_point", [False, True], ids=["vectorised", "per_point"])
def test_ground_truth_matches_a_brute_force_polyline(per_point):
    track = Track()
    geo = TrackGeometry(track)
    poly = _polyline(track)
    assert math.hypot(*poly[-1, :2]) < 1e-3  # the integrated chain closes too
    rng = np.random.default_rng(0)
    idx = rng.integers(0, len(poly) - 1, 300)
    tangent = poly[idx + 1, :2] - poly[idx, :2]
    normal = np.stack([-tangent[:, 1], tangent[:, 0]], 1) / np.linalg.norm(tangent, axis=1, keepdims=True)
    offset = rng.uniform(-0.9, 0.9, 300)
    pts = poly[idx, :2] + offset[:, None] * normal
    if per_point:  # the scalar path the task uses every control step
        s, lateral, heading = np.array([geo.project_point(x, y) for x, y in pts]).T
    else:
        s, lateral, heading = geo.project(pts[:, 0], pts[:, 1])
    d = np.hypot(pts[:, None, 0] - poly[None, :, 0], pts[:, None, 1] - poly[None, :, 1])
    nearest = d.argmin(1)
    np.testing.assert_allclose(np.abs(lateral), d.min(1), atol=2e-3)
    np.testing.assert_allclose(np.sign(lateral), np.sign(offset))
    ds = np.abs(s - poly[nearest, 2])
    assert np.all(np.minimum(ds, geo.length - ds) < 0.02)
    t = poly[np.minimum(nearest + 1, len(poly) - 1), :2] - poly[nearest, :2]
    dh = np.remainder(heading - np.arctan2(t[:, 1], t[:, 0]) + np.pi, 2 * np.pi) - np.pi
    assert np.all(np.abs(dh) < 0.01)


def test_the_pruned_projection_is_the_full_scans_bit_for_bit():
    """project_point skips the segments that cannot be nearest (bounded by the last point's
    nearest segment): on points anywhere around the track and along a noisy lap, its result
    equals the scan of every segment in track order (the first of equally near ones wins)."""
    geo = TrackGeometry(Track())

    def full_scan(x, y):
        best = (math.inf, 0.0, 0.0, 0.0)
        for i in range(len(geo.segments)):
            candidate = geo._candidate(i, x, y)
            if candidate[0] < best[0]:
                best = candidate
        return best[1:]

    rng = np.random.default_rng(3)
    xmin, xmax, ymin, ymax = geo.bounds()
    anywhere = np.c_[rng.uniform(xmin - 2, xmax + 2, 20000), rng.uniform(ymin - 2, ymax + 2, 20000)]
    cx, cy, _ = geo.centre(np.linspace(0.0, 2 * geo.length, 20000))
    lap = np.c_[cx, cy] + rng.normal(0.0, 0.3, (cx.size, 2))
    for x, y in [*anywhere.tolist(), *lap.tolist()]:
        assert geo.project_point(x, y) == full_scan(x, y)


def test_unclosed_track_is_refused():
    with pytest.raises(Exception, match="segments"):
        Track(segments=[["straight", 5.0], ["arc", 2.0, 90.0]])


@pytest.fixture
def lane():
    """The task started at the first straight's beginning, where the straight-line tests need it."""
    task = LaneFollowing(start_s=0.0).build()
    task.reset(np.random.default_rng(0))
    yield task
    task.close()


def test_start_is_on_the_right_lane_centre(lane):
    d_err, beta, lateral = lane.errors()
    assert abs(d_err) < 1e-9 and abs(beta) < 1e-9 and lateral == pytest.approx(-0.25)
    assert lane_reward(beta, d_err) == 1.0


def test_a_start_in_the_u_turn_is_on_the_right_lane_centre_there():
    task = LaneFollowing(start_s=8.0).build()  # 2 m into the first U-turn
    task.reset(np.random.default_rng(0))
    s, d_err, beta, lateral = task._on_track()
    assert s == pytest.approx(8.0) and abs(d_err) < 1e-9 and abs(beta) < 1e-9
    task.close()
    with pytest.raises(Exception, match="start_s"):
        LaneFollowing(start_s=-1.0)


def test_a_random_start_is_uniform_along_the_track_on_the_right_lane_centre():
    """start=random: each episode starts at a uniform arc length (Kolmogorov-Smirnov against
    U(0, length) over 300 starts, fixed seed), on the right lane's centre, along the lane, and the
    same seed gives the same starts."""
    from scipy.stats import kstest

    task = LaneFollowing(start="random").build()
    starts = []
    for rng in (np.random.default_rng(3), np.random.default_rng(3)):
        task.reset(rng)
        drawn = []
        for _ in range(300):
            task.vehicle.reset(*task.start_pose())
            s, d_err, beta, _ = task._on_track()
            assert abs(d_err) < 1e-9 and abs(beta) < 1e-9
            drawn.append(s)
        starts.append(drawn)
    task.close()
    assert starts[0] == starts[1]
    assert kstest(np.array(starts[0]) / task.geometry.length, "uniform").pvalue > 0.01


def _hard_left_until_reset(task, max_s: float = 10.0) -> tuple[float, float]:
    """Hard left in 0.01 s steps until the first reset: the episode's length (s, the reset step
    included, as the task counts it) and the last lateral offset before the reset."""
    t, lateral = 0.0, task.errors()[2]
    for _ in range(round(max_s / 0.01)):
        t += 0.01
        if task.step(np.array([30.0]), 0.01).counts["resets"]:
            return t, lateral
        lateral = task.errors()[2]
    raise AssertionError(f"no reset in {max_s} s of hard left")


def test_leaving_the_track_resets_to_the_start(lane):
    _hard_left_until_reset(lane, max_s=3.0)  # a 0.56 m circle leaves the right lane, and a 1 m road
    np.testing.assert_allclose(lane.vehicle.pose, lane.start_pose(), atol=1e-12)


def test_right_lane_reset_restarts_on_crossing_the_centre_line(lane):
    lane_s, lane_last = _hard_left_until_reset(lane)
    np.testing.assert_allclose(lane.vehicle.pose, lane.start_pose(), atol=1e-12)
    task = LaneFollowing(start_s=0.0, reset_on="road").build()
    task.reset(np.random.default_rng(0))
    road_s, road_last = _hard_left_until_reset(task)
    task.close()
    assert -0.5 <= lane_last <= 0.0 and road_last > 0.0  # the road reset lets it into the left lane
    assert lane_s < road_s  # a 30 deg turn crosses the centre line first


def test_time_on_lane_is_the_mean_episode(lane):
    lane.step(np.array([0.0]), 1.0)
    assert lane.bin_metrics()["time_on_lane_s"] == pytest.approx(1.0)  # none ended: the running one
    lengths = [_hard_left_until_reset(lane)[0] for _ in range(2)]
    lengths[0] += 1.0  # the first episode began with the straight second
    assert lane.bin_metrics()["time_on_lane_s"] == pytest.approx(np.mean(lengths))


def test_a_windows_time_on_lane_counts_each_episode_once(lane):
    """Over bins of 5 s: a ~15 s straight episode spans three bins, hard left then ends ~1 s
    episodes. Weighted by the resets (`LaneFollowing.per_episode`), the bins give the mean of
    the episodes that ended; the plain mean of the bins counts the long one once per bin."""
    rows, lengths, running = [], [], 0.0
    for b, angle in enumerate([0.0] * 4 + [30.0]):
        resets = 0
        for _ in range(500):
            running += 0.01
            if lane.step(np.array([angle]), 0.01).counts["resets"]:
                lengths.append(running)
                running, resets = 0.0, resets + 1
        t_s = 5.0 * (b + 1)
        rows += [(0, t_s, "time_on_lane_s", lane.bin_metrics()["time_on_lane_s"]), (0, t_s, "resets", resets)]
    table = pd.DataFrame(rows, columns=["job", "t_s", "metric", "value"])
    episodes = LaneFollowing.per_episode["time_on_lane_s"]
    assert len(lengths) >= 4 and job_means(table, "time_on_lane_s", episodes)[0] == pytest.approx(np.mean(lengths))
    assert job_means(table, "time_on_lane_s")[0] > 1.2 * np.mean(lengths)
    # no episode ended in the first two bins: the running one, 10 s so far
    assert job_means(table, "time_on_lane_s", episodes, window=(0.0, 10.0))[0] == pytest.approx(10.0)


def test_distance_on_lane_counts_only_driving_along_the_lane(lane):
    """Following the lane gives speed x time; circling on the road gives ~0, backwards < 0."""
    speed = lane.cfg.speed_mps
    for _ in range(100):
        lane.step(np.array([0.0]), 0.01)  # 1 s straight ahead, along the start's straight
    assert lane.bin_metrics()["distance_on_lane_m"] == pytest.approx(speed * 1.0, rel=1e-6)
    x, y, yaw = lane.vehicle.pose
    lane.vehicle.reset(x, y, yaw + np.pi)  # turned round where it is, on the straight
    for _ in range(50):
        assert not lane.step(np.array([0.0]), 0.01).counts["resets"]
    # the running episode: 1 s forward, then 0.5 s back along the same straight
    assert lane.bin_metrics()["distance_on_lane_m"] == pytest.approx(speed * 0.5, rel=1e-6)


def test_straight_drive_gives_events_only_while_moving(lane):
    cam = DVS().build()
    cam.reset(lane.render())
    assert len(cam.events(lane.render(), 0.0, 0.01)) == 0  # same pose, same frame
    n = sum(len(cam.events(lane.step(np.array([0.0]), 0.01).frame, 0.0, 0.01)) for _ in range(100))
    assert n > 1000


def test_pooled_encoder_counts_events_per_window():
    enc = Pooled(window=8).build((32, 128))
    assert enc.n_neurons == 64
    counts = np.zeros((10, 64), np.int32)
    ev = Events(np.array([0, 7, 8, 127]), np.array([0, 7, 0, 31]), np.ones(4, np.int8), np.array([0.0, 0.001, 0.002, 0.0095]))
    enc.encode(ev, 0.0, 0.001, counts)
    assert counts[0, 0] == 1 and counts[1, 0] == 1 and counts[2, 1] == 1 and counts[9, 63] == 1 and counts.sum() == 4
    assert list(Pooled(window=7).check_frame((32, 128)))  # 7 does not divide 128x32


@pytest.mark.parametrize(
    "r, angle",
    [(-50.0, -30.0), (-10.0001, -30.0), (-10.0, -15.0), (-2.6, -15.0), (0.0, 0.0), (2.4999, 0.0), (2.5, 15.0), (9.9, 15.0), (10.0, 30.0)],
)
def test_decoder_boundaries(r, angle):
    assert Steering().build(8, 0.001, 10).command(r) == angle


def test_decoder_difference_and_ratio_signals():
    a = np.array([10.0, 10.0, 5.0, 5.0, 1.0, 1.0, 1.0, 1.0])
    assert Steering().build(8, 0.001, 10).signal(a) == pytest.approx(26.0)
    ratio = Steering(mode="ratio").build(8, 0.001, 10)
    assert ratio.signal(a) == pytest.approx(26.0 / 34.0) and ratio.command(26.0 / 34.0) == 30.0
    assert ratio.signal(np.zeros(8)) == 0.0


def test_reward_halves_at_a_tenth_of_a_metre_or_five_degrees():
    assert lane_reward(0.0, 0.1) == pytest.approx(0.5, abs=0.01)  # exp(-0.7) = 0.497
    assert lane_reward(5.0, 0.0) == pytest.approx(0.5, abs=0.03)  # exp(-0.75) = 0.472
    assert lane_reward(5.0, 0.1) == pytest.approx(math.exp(-1.45))


def test_racecar_drives_with_physics():
    task = LaneFollowing(vehicle="racecar", speed_mps=1.0).build()
    try:
        task.reset(np.random.default_rng(0))
        start = task.vehicle.pose.copy()
        for _ in range(100):
            task.step(np.array([0.0]), 0.01)
        moved = np.hypot(*(task.vehicle.pose[:2] - start[:2]))
        assert 0.7 < moved < 1.05  # 1 m/s for 1 s, a little slower from spin-up and slip
        assert task.render().shape == (32, 128)
    finally:
        task.close()


@pytest.mark.parametrize("device", ["runtime", "standalone"])
def test_lane_run_writes_tables(tmp_path, compose_config, device):
    run, groups = compose_config(["task=lane_following", "duration=6", "metrics_bin=3", "snapshot_every=3", "progress=false",
                                  f"device={device}"])  # fmt: skip
    assert groups["synapse"].anneal and groups["synapse"].tau_e == 2000.0 and groups["network"].synapses_per_pair == 1
    paths = run_experiment(run, out_dir=tmp_path, **groups)
    wide = pd.read_parquet(paths["metrics"]).pivot(index="t_s", columns="metric", values="value")
    assert list(wide.index) == [3.0, 6.0]
    for name in ("time_on_lane_s", "resets", "reward_mean", "weak_synapses", "learning_rate", "active_fraction"):
        assert name in wide
    assert (wide.learning_rate == 1e-7).all()  # first annealing step at 600 s
    assert (wide.reward_mean > 0).all() and (wide.reward_mean <= 1).all()
    syn = pd.read_parquet(paths["synapses"])
    assert len(syn[syn.t_s == 0.0]) == 512
    if device == "runtime":  # the same seed again: the same tables (the default device's: test_reaching.py)
        again = run_experiment(run, out_dir=tmp_path / "again", **groups)
        pd.testing.assert_frame_equal(pd.read_parquet(again["synapses"]), syn)
        pd.testing.assert_frame_equal(pd.read_parquet(again["metrics"]), pd.read_parquet(paths["metrics"]))


class _FailingTask(LaneFollowingTask):
    """A real lane-following scene that breaks after 50 control steps: raises, or returns NaN reward."""

    def step(self, action, duration_s):
        self.calls = getattr(self, "calls", 0) + 1
        result = super().step(action, duration_s)
        if self.calls > 50:
            if self.cfg.fail_with == "nan":
                return dataclasses.replace(result, reward=float("nan"))
            raise RuntimeError("controller broke")
        return result


@dataclasses.dataclass(frozen=True)
class _FailingLane(LaneFollowing):
    fail_with: str = "raise"  # or "nan"

    def build(self):
        return _FailingTask(self)


def test_a_nan_reward_stops_the_run_with_a_clear_error(tmp_path, compose_config):
    run, groups = compose_config(["task=lane_following", "duration=5", "metrics_bin=0.2", "snapshot_every=0.2", "progress=false"])
    groups["task"] = _FailingLane(fail_with="nan")
    with pytest.raises(NumericalError, match="reward is nan at t = 0.5 s"):
        run_experiment(run, out_dir=tmp_path, **groups)
    assert sorted(pd.read_parquet(tmp_path / "metrics.parquet").t_s.unique()) == pytest.approx([0.2, 0.4])


@pytest.mark.parametrize("device", ["runtime", "standalone"])
def test_a_failing_control_step_stops_the_run_and_keeps_finished_bins(tmp_path, compose_config, device):
    """The task breaks at 0.5 s: the run raises its error, the bins up to 0.4 s are on disk."""
    run, groups = compose_config(["task=lane_following", "duration=5", "metrics_bin=0.2", "snapshot_every=0.2", "progress=false", f"device={device}"])
    groups["task"] = _FailingLane()
    with pytest.raises(RuntimeError, match="controller broke"):
        run_experiment(run, out_dir=tmp_path, **groups)
    metrics = pd.read_parquet(tmp_path / "metrics.parquet")
    assert sorted(metrics.t_s.unique()) == pytest.approx([0.2, 0.4])
    assert sorted(pd.read_parquet(tmp_path / "synapses.parquet").t_s.unique()) == pytest.approx([0.0, 0.2, 0.4])
    assert not list(tmp_path.glob(".*.tmp"))  # no partial files left behind


def test_homography_renderer_matches_tiny_renderer():
    """Same poses, both renderers: the images agree (TinyRenderer samples the texture at
    pixel centres, the homography interpolates), correlation and mean difference bounded."""
    tiny, warp = LaneFollowing(renderer="tiny").build(), LaneFollowing(renderer="homography").build()
    try:
        rng = np.random.default_rng(0)
        tiny.reset(rng), warp.reset(rng)
        corr, diff = [], []
        for k in range(120):
            steer = np.array([(0.0, 15.0, 0.0, -15.0)[k // 30]])
            for task in (tiny, warp):
                task.step(steer, 0.05)
            a, b = tiny.render(), warp.render()
            if k % 10 == 0 and a.std() > 5:
                corr.append(np.corrcoef(a.ravel(), b.ravel())[0, 1])
                diff.append(np.abs(a - b).mean())
        assert len(corr) >= 8 and np.median(corr) > 0.8 and min(corr) > 0.7, corr
        assert max(diff) < 15.0, diff
    finally:
        tiny.close(), warp.close()


@pytest.mark.parametrize("start_s", [0.0, 6.0])
def test_the_reward_pays_for_following_the_lane_only_from_a_start_in_the_u_turn(start_s):
    """From the first straight's beginning, driving straight and restarting earns as much
    reward per step as following the lane; from the U-turn's beginning a quarter of it."""
    incentive = experiment("lane_reward_incentive")
    cfg = LaneFollowing(start_s=start_s, reset_on="right_lane", speed_mps=0.5)
    runs = {name: incentive.drive(cfg, steer, 60.0, 0.01) for name, steer in incentive.drivers(150.0, 3.0).items()}
    assert runs["follow"]["resets"] == 0 and runs["follow"]["reward_per_step"] > 0.8
    ratio = runs["straight"]["reward_per_step"] / runs["follow"]["reward_per_step"]
    assert runs["straight"]["resets"] >= 3
    assert ratio > 0.95 if start_s == 0.0 else ratio < 0.35


def test_leaving_where_the_u_turn_ends_earns_nearly_what_lapping_earns():
    """From v2's start, a driver that follows the first U-turn and leaves where the road
    straightens (episodes of ~22 s, 9.4 m: the learned policies' plateau) earns > 90% of the
    lapping driver's reward per step: the reward barely asks for the rest of the lap."""
    incentive = experiment("lane_reward_incentive")
    steer = incentive.drivers(150.0, 3.0)
    runs = {name: incentive.drive(LaneFollowing(), steer[name], 90.0, 0.01) for name in ("follow", "u_turn_only")}
    assert runs["u_turn_only"]["resets"] >= 3 and 15.0 < runs["u_turn_only"]["time_on_lane_s"] < 30.0
    assert 0.9 < runs["u_turn_only"]["reward_per_step"] / runs["follow"]["reward_per_step"] < 1.0


def test_a_reset_hold_keeps_the_car_still_and_unrewarded_then_restarts():
    """reset_hold_s: after leaving the lane the car stands where it left for that long, with
    reward 0, no motion (so the DVS sees nothing) and no second reset; then it is at the start
    and a new episode runs. The lane episode's length is the same as without the hold."""
    task = LaneFollowing(start_s=0.0, reset_hold_s=0.5).build()
    task.reset(np.random.default_rng(0))
    length, _ = _hard_left_until_reset(task)
    left_at = task.vehicle.pose.copy()
    frame = task.render()
    for _ in range(49):  # 0.49 s of the 0.5 s hold
        res = task.step(np.array([-30.0]), 0.01)
        assert res.reward == 0.0 and res.counts["resets"] == 0
        np.testing.assert_array_equal(task.vehicle.pose, left_at)
        np.testing.assert_array_equal(res.frame, frame)
    task.step(np.array([0.0]), 0.01)  # the hold's last step
    np.testing.assert_allclose(task.vehicle.pose, task.start_pose(), atol=1e-12)
    assert task.on_lane_s == 0.0 and task.bin_metrics()["time_on_lane_s"] == pytest.approx(length)
    task.close()
    with pytest.raises(Exception, match="reset_hold_s"):
        LaneFollowing(reset_hold_s=-1.0)


def test_a_reset_hold_makes_leaving_where_the_u_turn_ends_cost_reward():
    """With a 10 s hold, the driver that leaves where the U-turn ends (~22 s episodes) earns
    about 22/32 of what it earned per step without it (the hold pays 0): under 75% of the lapping
    driver's, where without the hold it earns over 90% (test above)."""
    incentive = experiment("lane_reward_incentive")
    steer = incentive.drivers(150.0, 3.0)
    cfg = LaneFollowing(reset_hold_s=10.0)
    runs = {name: incentive.drive(cfg, steer[name], 90.0, 0.01) for name in ("follow", "u_turn_only")}
    assert runs["follow"]["resets"] == 0 and runs["u_turn_only"]["resets"] >= 2
    assert runs["u_turn_only"]["reward_per_step"] / runs["follow"]["reward_per_step"] < 0.75
