"""The compiled per-step kernels (the log DVS, the encoders' binning) against their numpy
formulation, on real frames of both tasks: the same events and counts, bit for bit."""

from __future__ import annotations

import math

import numpy as np
import pytest

from spore_kit.compose import compose
from spore_kit.sensors.base import Events


def numpy_log_events(ref: np.ndarray, prev: np.ndarray, level: np.ndarray, c: float, t0_s: float, t1_s: float):
    """The log model in numpy (spore-kit's implementation until the kernel): flat `ref`
    updated in place; the j-th event of a pixel where L crosses ref0 + sign*j*c."""
    delta = level - ref
    n = (np.abs(delta) / c).astype(np.int64)
    pixels = np.flatnonzero(n)
    counts, sign = n[pixels], np.sign(delta[pixels])
    ref0 = ref[pixels]
    ref[pixels] = ref0 + sign * counts * c
    rep = np.repeat(np.arange(pixels.size), counts)
    j = np.arange(rep.size) - np.repeat(np.cumsum(counts) - counts, counts) + 1
    pixels, sign, crossing = pixels[rep], sign[rep], ref0[rep] + sign[rep] * j * c
    prev, cur = prev[pixels], level[pixels]
    span = np.where(cur != prev, cur - prev, 1.0)
    frac = np.clip((crossing - prev) / span, 0.0, 1.0)
    return pixels, sign.astype(np.int8), t0_s + frac * (t1_s - t0_s)


def _libm_log(x: np.ndarray) -> np.ndarray:
    """ln x per element with the C library's `log`, the kernel's (numpy's SIMD log may differ by
    an ulp on some CPUs, e.g. with AVX-512), so that the comparison below is exact anywhere."""
    return np.fromiter(map(math.log, x.tolist()), np.float64, x.size)


def numpy_counts(events: Events, t0_s: float, dt_s: float, steps: int, neurons_of_pixel: np.ndarray, width: int):
    """Spike counts in numpy: every neuron of an event's pixel, at the step of its time."""
    step = np.minimum(((events.t_s - t0_s) / dt_s + 1e-9).astype(np.int64), steps - 1)
    neuron = neurons_of_pixel[events.y * width + events.x]  # (events, k)
    counts = np.zeros((steps, neurons_of_pixel.max() + 1), np.int32)
    np.add.at(counts, (np.repeat(step, neuron.shape[1]), neuron.reshape(-1)), 1)
    return counts


def _action(task: str, k: int) -> np.ndarray:
    """A smooth sweep of commands, so that the scene moves at many speeds."""
    return np.array([25.0 * np.sin(k / 40)]) if task == "lane_following" else np.array([np.cos(k / 30), np.sin(k / 30)])


@pytest.mark.parametrize("task", ["lane_following", "reaching"])
def test_kernels_equal_their_numpy_formulation_on_real_frames(task):
    run, groups = compose([f"task={task}"])
    env, camera = groups["task"].build(), groups["sensor"].build()
    try:
        first = env.reset(np.random.default_rng(0))
        camera.reset(first)
        coder = groups["encoder"].build(env.frame_shape)
        steps, dt_s, c = int(run.control_dt / run.dt), run.dt * 1e-3, groups["sensor"].contrast_threshold
        ref = prev = _libm_log(first.astype(np.float64).reshape(-1) + groups["sensor"].log_eps)
        ref, counts, n_events, multi = ref.copy(), np.zeros((steps, coder.n_neurons), np.int32), 0, 0
        for k in range(400):
            t0 = k * run.control_dt * 1e-3
            frame = env.step(_action(task, k), run.control_dt * 1e-3).frame
            events = camera.events(frame, t0, t0 + run.control_dt * 1e-3)
            level = _libm_log(frame.astype(np.float64).reshape(-1) + groups["sensor"].log_eps)
            pixels, sign, t_s = numpy_log_events(ref, prev, level, c, t0, t0 + run.control_dt * 1e-3)
            prev = level
            assert np.array_equal(events.y * frame.shape[1] + events.x, pixels)
            assert np.array_equal(events.polarity, sign) and np.array_equal(events.t_s, t_s)
            coder.encode(events, t0, dt_s, counts)
            want = numpy_counts(events, t0, dt_s, steps, coder.neurons_of_pixel, frame.shape[1])
            assert np.array_equal(counts[:, : want.shape[1]], want) and counts[:, want.shape[1]:].sum() == 0
            n_events += len(events)
            multi += int(len(events) > np.unique(pixels).size)  # some pixel crossed twice or more
        assert np.array_equal(camera.reference.reshape(-1), ref)
        assert n_events > 100 and (multi > 0 or task == "reaching")  # the kernels saw real work
    finally:
        env.close()


@pytest.mark.parametrize("dtype", [np.float32, np.float64, np.uint8])
def test_log_events_take_any_gray_frame_type(dtype):
    """float32 (the renderers'), float64 and uint8 frames give the same events as float64."""
    _, groups = compose(["task=reaching"])
    base = np.zeros((4, 4))
    moved = base.copy()
    moved[1, 2], moved[3, 0] = 200.0, 3.0
    cameras = [groups["sensor"].build() for _ in range(2)]
    for camera, kind in zip(cameras, (np.float64, dtype)):
        camera.reset(base.astype(kind))
    ev64, ev = (camera.events(moved.astype(kind), 0.0, 0.01) for camera, kind in zip(cameras, (np.float64, dtype)))
    assert len(ev) == len(ev64) > 0
    for field in ("x", "y", "polarity", "t_s"):
        assert np.array_equal(getattr(ev, field), getattr(ev64, field))


def test_an_event_outside_the_sensor_or_a_frame_of_another_size_is_refused():
    """The kernels index without bounds checks: they check what would write out of bounds."""
    _, groups = compose(["task=reaching"])
    coder = groups["encoder"].build((16, 16))
    counts = np.zeros((10, coder.n_neurons), np.int32)
    with pytest.raises(IndexError, match=r"x=16, y=0"):
        coder.encode(Events(np.array([16]), np.array([0]), np.ones(1, np.int8), np.zeros(1)), 0.0, 0.001, counts)
    camera = groups["sensor"].build()
    camera.reset(np.zeros((16, 16), np.float32))
    with pytest.raises(ValueError, match="reset with a frame of another size"):
        camera.events(np.zeros((8, 8), np.float32), 0.0, 0.01)
