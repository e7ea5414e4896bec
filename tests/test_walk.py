"""The walk's heat on synthetic snapshots whose answer theory gives."""

from __future__ import annotations

import numpy as np
import pandas as pd
from experiment_scripts import experiment

from spore_kit.walk import heat, steps_between


def _snapshots(theta0, theta1, t0=100.0, t1=150.0) -> pd.DataFrame:
    n = len(theta0)
    keys = {"pre": np.arange(n), "post": 0, "k": 0}
    return pd.concat([pd.DataFrame({"t_s": t0, **keys, "theta": theta0}),
                      pd.DataFrame({"t_s": t1, **keys, "theta": theta1})])


def test_a_walk_of_the_temperature_alone_has_heat_one():
    """Langevin steps of variance 2 T beta dt: the mean square over n steps has relative
    s.d. sqrt(2/n), so n = 20 000 puts the heat within 5 s.d. (0.05) of 1."""
    rng = np.random.default_rng(0)
    n, T, beta, dt = 20_000, 0.1, 1e-7, 50.0
    start = np.r_[rng.uniform(0.5, 4.0, n // 2), rng.uniform(-1.5, -0.5, n // 2)]
    step = rng.normal(0.0, np.sqrt(2 * T * beta * dt * 1e3), n)  # 0.032: never crosses 0 or a bound here
    h = heat(steps_between(_snapshots(start, start + step), 100.0, 150.0), dt, beta, T, -2.0, 5.0)
    assert abs(h["active"] - 1) < 0.05 and abs(h["retracted"] - 1) < 0.05
    assert h["active_n"] == h["retracted_n"] == n // 2 and h["pinned"] == 0.0


def test_a_clipped_walk_is_as_hot_as_its_clip_speed_says_and_bounds_pin():
    """Every active synapse moves T_u beta Delta per update for dt (its sign persists): heat =
    (beta Delta dt)^2 / (2 T beta dt) exactly; those starting at theta_max are pinned."""
    T, beta, dt, clip = 0.1, 1e-7, 50.0, 40.0
    move = beta * clip * dt * 1e3  # 0.2
    start = np.array([1.0, 2.0, 3.0, 5.0, 5.0, -1.0])
    end = np.array([1.0 + move, 2.0 - move, 3.0 + move, 5.0, 5.0, -1.0])
    h = heat(steps_between(_snapshots(start, end), 100.0, 150.0), dt, beta, T, -2.0, 5.0)
    assert np.isclose(h["active"], move**2 / (2 * T * beta * dt * 1e3))  # 40: forty times the temperature's walk
    assert h["retracted"] == 0.0 and np.isclose(h["pinned"], 2 / 6) and h["active_n"] == 3


def _walk_heat(theta: np.ndarray, every_s: float, lag_s: float, T: float, beta: float) -> float:
    """experiments/lane_gradient_walk.job_heat on snapshots theta[time, synapse] taken every `every_s`."""
    n = theta.shape[1]
    shots = pd.concat([pd.DataFrame({"t_s": i * every_s, "pre": np.arange(n), "post": 0, "k": 0, "theta": row})
                       for i, row in enumerate(theta)])  # fmt: skip
    synapse = {"beta": beta, "T": T, "anneal": False, "theta_min": -2.0, "theta_max": 5.0, "T_u": 100.0}
    return experiment("lane_gradient_walk").job_heat(shots, synapse, lag_s, every_s)


def test_the_heat_against_the_lag_is_flat_for_noise_and_grows_for_a_drift():
    """A Langevin walk of T alone has heat 1 at every lag (n = 2000 synapses: relative s.d.
    well under 0.1); a constant drift v has heat (v lag)^2 / (2 T beta lag), eight times as
    much at 800 s as at 100 s."""
    rng = np.random.default_rng(1)
    T, beta, every, n = 0.1, 1e-7, 50.0, 2000
    start = rng.uniform(1.0, 4.0, n)
    steps = rng.normal(0.0, np.sqrt(2 * T * beta * every * 1e3), (32, n))
    noise = start + np.vstack([np.zeros(n), np.cumsum(steps, axis=0)])
    assert all(abs(_walk_heat(noise, every, lag, T, beta) - 1) < 0.1 for lag in (100.0, 800.0))
    drift = start + 3e-4 * every * np.arange(33)[:, None]  # 0.5 in 1650 s: inside the bounds
    slow, fast = (_walk_heat(drift, every, lag, T, beta) for lag in (100.0, 800.0))
    assert np.isclose(slow, (3e-4 * 100) ** 2 / (2 * T * beta * 100 * 1e3)) and np.isclose(fast / slow, 8.0)
