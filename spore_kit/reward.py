"""The reward delivered to the synapses: the task's reward smoothed (paper Sec. 3.1.1) and,
optionally, normalised by its running mean as the SPORE examples' `reward.py` does.

Smoothing: r_s <- r_s + (1 - exp(-T_c/tau))*(r - r_s) once per control interval T_c.
Normalisation (`norm_tau` > 0): m <- max(g*m + (1 - g)*r_s, 0.02) with g = exp(-T_c/norm_tau),
delivered r_s/m + 0.02 if r_s > 0 else 0.02 (the examples: tau ~750 s, 15 ms cycles). The paper
only mentions the smoothing; the examples feed NEST the normalised reward, so that the learning
rate beta does not depend on the task reward's scale (reaching rewards reach several hundred).
The examples normalise the raw reward; here the smoothed one is normalised (smoothing first).
"""

from __future__ import annotations

import math

__all__ = ["RewardFilter"]

_FLOOR = 0.02  # the examples' lower bound of the running mean and of the delivered reward


class RewardFilter:
    """Task reward -> delivered reward, once per control interval; tau = 0 turns a stage off."""

    def __init__(self, tau_s: float, interval_s: float, norm_tau_s: float = 0.0):
        self.alpha = 1.0 - math.exp(-interval_s / tau_s) if tau_s > 0 else 1.0
        self.gamma = math.exp(-interval_s / norm_tau_s) if norm_tau_s > 0 else None
        self.value = 0.0
        self.mean = _FLOOR

    def __call__(self, reward: float) -> float:
        self.value += self.alpha * (reward - self.value)
        if self.gamma is None:
            return self.value
        self.mean = max(self.gamma * self.mean + (1 - self.gamma) * self.value, _FLOOR)
        return self.value / self.mean + _FLOOR if self.value > 0 else _FLOOR
