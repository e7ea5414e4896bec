"""Learning speed and reliability per seed on synthetic curves whose answers are known."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from spore_kit.learning_speed import (below_initial, bootstrap_interval, falls, keeps, lost_at, per_seed,
                                       time_to_criterion)


def _curve(values, bin_s=250.0) -> pd.Series:
    return pd.Series(values, index=bin_s * np.arange(1, len(values) + 1), dtype=float)


def test_the_first_full_window_reaching_the_level_is_the_time_to_criterion():
    # 250 s bins, an hour's window is the 14 bins ending in (t - 3600, t]
    ramp = _curve(np.arange(72))  # bin i (ending at 250 (i + 1)) holds i
    # the window ending at bin j holds j-13 .. j: mean j - 6.5 >= 60 first at j = 67 (66.5 - 6.5 = 60 at j = 66.5)
    assert time_to_criterion(ramp, 60.0, 3600.0) == 250.0 * 68
    assert time_to_criterion(ramp, 0.0, 3600.0) == 3750.0  # the first full window, not a partial one
    assert time_to_criterion(ramp, 1000.0, 3600.0) == math.inf
    # one bin (window 0 or one bin's length): the first bin at the level
    assert time_to_criterion(_curve([1, 5, 80, 2]), 60.0, 0.0) == 750.0
    assert time_to_criterion(_curve([1, 5, 80, 2]), 60.0, 250.0) == 750.0


def test_a_run_keeps_the_criterion_only_if_it_met_it_and_ends_above():
    assert keeps(70.0, 3600.0, 60.0) and not keeps(50.0, 3600.0, 60.0) and not keeps(70.0, math.inf, 60.0)


def test_per_seed_times_and_keep_rates_from_a_tidy_table():
    """Three seeds of 2 h in 250 s bins: one rises and stays, one rises and falls, one never."""
    n = 28
    curves = {0: np.full(n, 80.0), 1: np.r_[np.full(14, 80.0), np.zeros(14)], 2: np.full(n, 10.0)}
    rows = pd.concat([pd.DataFrame({"job": job, "seed": 10 + job, "t_s": 250.0 * np.arange(1, n + 1),
                                    "metric": "reaches", "value": v}) for job, v in curves.items()])
    speed = per_seed(rows, "reaches", 60.0, 3600.0)
    assert list(speed.first_s.index) == [10, 11, 12]
    assert speed.first_s.tolist() == [3750.0, 3750.0, math.inf]
    assert speed.kept.tolist() == [True, False, False]
    assert speed.share_met() == pytest.approx(2 / 3) and speed.share_kept() == pytest.approx(1 / 3)
    assert speed.median_s() == 3750.0 and speed.end_s == 7000.0


def test_a_per_episode_metric_keeps_by_its_episodes():
    """Lane following: the last hour's mean episode weights bins by their episodes, as the
    comparison does. The last hour holds the bins ending in (3400, 7000]: 15 of them."""
    t = 250.0 * np.arange(1, 29)
    time_on = np.r_[np.full(13, 1.0), np.full(15, 100.0)]
    resets = np.r_[np.full(13, 20.0), np.ones(15)]
    rows = pd.concat([pd.DataFrame({"job": 0, "seed": 0, "t_s": t, "metric": "time_on_lane_s", "value": time_on}),
                      pd.DataFrame({"job": 0, "seed": 0, "t_s": t, "metric": "resets", "value": resets})])
    speed = per_seed(rows, "time_on_lane_s", 60.0, 0.0, episodes="resets")
    assert speed.first_s.tolist() == [3500.0] and speed.kept.tolist() == [True]
    # one more bin of 20 short episodes inside the last hour: (20 * 1 + 14 * 100) / 34 < 60
    rows.loc[(rows.t_s == 3500.0) & (rows.metric == "time_on_lane_s"), "value"] = 1.0
    rows.loc[(rows.t_s == 3500.0) & (rows.metric == "resets"), "value"] = 20.0
    assert per_seed(rows, "time_on_lane_s", 60.0, 0.0, episodes="resets").kept.tolist() == [False]


def test_the_bootstrap_interval_covers_what_theory_gives():
    """The share of 1s in 200 Bernoulli(0.3) draws: its 95% percentile interval is close to the
    normal approximation 0.3 +- 1.96 sqrt(0.3 * 0.7 / 200) = +- 0.064; fixed seed, repeatable."""
    values = (np.random.default_rng(3).random(200) < 0.3).astype(float)
    low, high = bootstrap_interval(values, np.mean)
    assert low < values.mean() < high
    assert (high - low) / 2 == pytest.approx(1.96 * math.sqrt(0.3 * 0.7 / 200), rel=0.15)
    assert bootstrap_interval(values, np.mean) == (low, high)
    assert bootstrap_interval([1.0, math.inf, math.inf], np.median)[1] == math.inf  # never met stays unbounded


def test_a_policy_found_and_lost_is_lost_after_its_last_good_bin():
    found_lost = _curve([1, 80, 90, 5, 70, 2, 1])  # met at 500 s, last at the level in the bin ending at 1250
    assert lost_at(found_lost, 60.0, 0.0) == 1500.0
    assert falls(found_lost, 60.0) == 2
    kept = _curve([1, 80, 5, 90])
    assert lost_at(kept, 60.0, 0.0) == math.inf and falls(kept, 60.0) == 1
    assert math.isnan(lost_at(_curve([1, 5, 2]), 60.0, 0.0)) and falls(_curve([1, 5, 2]), 60.0) == 0
    # an hour's window: the first full one (ending at 3750 s, 14 bins of 80 and one of 10) meets
    # it; the last good bin ends at 3500 s, so the run is lost in the bin ending at 3750 s
    ramp_down = _curve(np.r_[np.full(14, 80.0), np.full(6, 10.0)])
    assert time_to_criterion(ramp_down, 60.0, 3600.0) == 3750.0 and lost_at(ramp_down, 60.0, 3600.0) == 3750.0


def test_ending_below_half_the_initial_network_is_a_loss():
    assert below_initial(1.4, 170.0) and not below_initial(90.0, 170.0) and not below_initial(5.0, 3.0)
    assert below_initial(2.9, 6.0) and not below_initial(3.0, 6.0)  # exactly half is not below it
