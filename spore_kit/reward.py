"""Exponential smoothing of the task reward before it reaches the synapses (paper Sec. 3.1.1)."""

from __future__ import annotations

import math

__all__ = ["RewardFilter"]


class RewardFilter:
    """r_s <- r_s + (1 - exp(-interval/tau))*(r - r_s) once per control interval; tau = 0: none."""

    def __init__(self, tau_s: float, interval_s: float):
        self.alpha = 1.0 - math.exp(-interval_s / tau_s) if tau_s > 0 else 1.0
        self.value = 0.0

    def __call__(self, reward: float) -> float:
        self.value += self.alpha * (reward - self.value)
        return self.value
