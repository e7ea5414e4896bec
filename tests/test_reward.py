"""The delivered reward: exponential smoothing, and the SPORE examples' running-mean normalisation."""

from __future__ import annotations

import math

import numpy as np
import pytest

from spore_kit.reward import RewardFilter


def test_smoothing_follows_the_exponential_filter():
    f = RewardFilter(tau_s=1.0, interval_s=0.01)
    values = [f(2.0) for _ in range(300)]
    n = np.arange(1, 301)
    np.testing.assert_allclose(values, 2.0 * (1 - np.exp(-0.01 * n)), rtol=1e-12)
    assert RewardFilter(0.0, 0.01)(5.0) == 5.0  # tau = 0: no smoothing


@pytest.mark.parametrize("scale", [1.0, 300.0])
def test_normalised_reward_does_not_depend_on_the_reward_scale(scale):
    rng = np.random.default_rng(0)
    rewards = rng.exponential(1.0, 60_000) * (rng.random(60_000) < 0.7)  # 10 ms steps, 600 s
    unit, scaled = RewardFilter(1.0, 0.01, 75.0), RewardFilter(1.0, 0.01, 75.0)
    a = np.array([unit(r) for r in rewards])
    b = np.array([scaled(scale * r) for r in rewards])
    late = slice(40_000, None)  # > 5 normalisation time constants: the start (mean at its floor) forgotten
    np.testing.assert_allclose(b[late], a[late], rtol=1e-3)
    assert abs(a[late].mean() - 1.02) < 0.05  # r/mean + 0.02 averages ~1.02
    assert min(a) >= 0.02 and unit.mean >= 0.02


def test_no_reward_delivers_the_floor():
    f = RewardFilter(1.0, 0.01, 750.0)
    assert [f(0.0) for _ in range(10)] == [0.02] * 10
    assert math.isclose(f.mean, 0.02)
