"""The walk's heat on synthetic snapshots whose answer theory gives."""

from __future__ import annotations

import numpy as np
import pandas as pd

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
