"""The noisy DVS (`sensor.noise`) against closed forms: shot noise on a still scene is Poisson
at its rate, half ON; mismatched thresholds have the configured spread and set each pixel's
count of a step; leak events come at their rate; the refractory period thins noise to the
dead-time rate; the low-pass delays a step's events to their exponential times; off, nothing
is drawn."""

from __future__ import annotations

import math

import numpy as np
import pytest

from spore_kit.errors import ConfigError
from spore_kit.sensors.dvs import DVS, DVSNoise

SHAPE = (32, 32)
DT = 0.01  # s per frame, the tasks' control interval


def _camera(rng_seed: int = 7, **noise):
    camera = DVS(noise=DVSNoise(**noise)).build()
    camera.reset(np.full(SHAPE, 100.0), np.random.default_rng(rng_seed))
    return camera


def _still(camera, frames: int) -> list:
    still = np.full(SHAPE, 100.0)
    return [camera.events(still, k * DT, (k + 1) * DT) for k in range(frames)]


def test_shot_noise_on_a_still_scene_is_poisson_at_its_rate_half_on():
    rate, frames = 5.0, 1000  # v2e's 'noisy' preset; 10 s
    events = _still(_camera(shot_rate_hz=rate), frames)
    total = sum(len(e) for e in events)
    expected = rate * SHAPE[0] * SHAPE[1] * frames * DT  # 51 200
    assert abs(total - expected) < 4 * math.sqrt(expected)
    on = sum(int((e.polarity > 0).sum()) for e in events)
    assert abs(on - total / 2) < 4 * math.sqrt(total / 4)
    times = np.concatenate([e.t_s - k * DT for k, e in enumerate(events)])
    assert times.min() >= 0 and times.max() <= DT and abs(times.mean() - DT / 2) < 4 * DT / math.sqrt(12 * total)


def test_mismatch_spreads_the_thresholds_and_a_steps_counts():
    sigma, c = 0.03, 0.2  # v2e's default spread
    camera = _camera(threshold_sigma=sigma)
    n = camera.c_on.size
    for thresholds in (camera.c_on, camera.c_off):
        assert abs(thresholds.mean() - c) < 4 * sigma / math.sqrt(n)
        assert abs(thresholds.std(ddof=1) - sigma) < 4 * sigma / math.sqrt(2 * (n - 1))
    assert not np.array_equal(camera.c_on, camera.c_off)  # drawn apart
    step = math.log(101.0) + 2.0  # every pixel's log intensity up by 2 (10 nominal thresholds)
    events = camera.events(np.full(SHAPE, math.exp(step) - 1.0), 0.0, DT)
    counts = np.bincount(events.y * SHAPE[1] + events.x, minlength=n)
    np.testing.assert_array_equal(counts, np.floor(2.0 / camera.c_on + 1e-12).astype(int))
    assert (events.polarity > 0).all() and counts.std() > 0.5  # ~ (2/C)(sigma/C) = 1.5 events


def test_leak_events_come_at_their_rate_on_a_still_scene():
    rate, frames = 0.5, 2100  # 21 s: 10.5 leak periods
    events = _still(_camera(leak_rate_hz=rate), frames)
    counts = np.bincount(np.concatenate([e.y * SHAPE[1] + e.x for e in events]), minlength=SHAPE[0] * SHAPE[1])
    assert all((e.polarity > 0).all() for e in events)  # the reference leaks down: ON events
    # each pixel: floor(rate*T + its phase) events, the phase uniform in [0, 1): 10 or 11, mean rate*T
    assert set(np.unique(counts)) == {10, 11}
    assert abs(counts.mean() - rate * frames * DT) < 4 * 0.5 / math.sqrt(counts.size)


def test_the_refractory_period_thins_poisson_noise_to_its_dead_time_rate():
    rate, tau, frames = 50.0, 0.01, 1000  # 10 s; a non-paralysable dead time: r/(1 + r*tau) = 33.3 Hz
    events = _still(_camera(shot_rate_hz=rate, refractory_s=tau), frames)
    pixel, t_s = (np.concatenate([getattr(e, a) for e in events]) for a in ("x", "t_s"))
    pixel = pixel + SHAPE[1] * np.concatenate([e.y for e in events])
    expected = rate / (1 + rate * tau) * SHAPE[0] * SHAPE[1] * frames * DT
    assert abs(pixel.size - expected) < 4 * math.sqrt(expected)  # the count's s.d. is below sqrt(mean) (Fano < 1)
    order = np.lexsort((t_s, pixel))
    same = pixel[order][1:] == pixel[order][:-1]
    assert np.diff(t_s[order])[same].min() >= tau  # no pixel fires twice within tau


def test_the_low_pass_delays_a_steps_events_to_the_closed_form_times():
    cutoff, dt, c = 10.0, 0.001, 0.2  # tau = 15.9 ms, frames every 1 ms
    tau = 1 / (2 * math.pi * cutoff)
    camera = DVS(noise=DVSNoise(cutoff_hz=cutoff)).build()
    camera.reset(np.full(SHAPE, 100.0), np.random.default_rng(1))
    step = np.full(SHAPE, math.exp(math.log(101.0) + 2.0) - 1.0)  # L up by 2 = 10 thresholds at t = 0
    events = [camera.events(step, k * dt, (k + 1) * dt) for k in range(100)]
    t_s = np.concatenate([e.t_s for e in events])
    first = np.concatenate([e.y * SHAPE[1] + e.x for e in events]) == 0
    # L_f(t) = 2*(1 - exp(-t/tau)) crosses j*c at -tau*ln(1 - j*c/2); by 100 ms it is 9.96 thresholds up
    exact = -tau * np.log(1 - np.arange(1, 10) * c / 2.0)
    assert first.sum() == 9 and t_s.size == 9 * SHAPE[0] * SHAPE[1]
    assert np.abs(np.sort(t_s[first]) - exact).max() < dt  # linear between frames: within a frame


def test_no_noise_draws_nothing_and_a_noisy_gazebo_model_is_refused():
    rng = np.random.default_rng(3)
    state = rng.bit_generator.state
    camera = DVS().build()
    camera.reset(np.full(SHAPE, 100.0), rng)
    assert not any(len(e) for e in _still(camera, 10)) and rng.bit_generator.state == state
    with pytest.raises(ConfigError, match="noise='on': is a log model's; model='gazebo_plugin' has none"):
        DVS(model="gazebo_plugin", noise=DVSNoise(shot_rate_hz=1.0))
    with pytest.raises(ConfigError, match="shot_rate_hz=-1.0: must be >= 0"):
        DVSNoise(shot_rate_hz=-1.0)


def test_the_documented_noise_commands_compose():
    """docs/event-cameras.md's first commands (shown, not run: each would cost a run in CI)."""
    from spore_kit.compose import compose

    for overrides in (["sensor=dvs_v2e"], ["sensor=dvs_noisy"], ["sensor.noise.shot_rate_hz=2", "sensor.noise.refractory_s=0.001"]):
        _, groups = compose(overrides)
        assert groups["sensor"].noise.on
