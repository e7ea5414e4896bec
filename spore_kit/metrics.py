"""Per-bin learning metrics of a closed-loop run, as tidy (t_s, metric, value) rows.

A bin's row time t_s is its end. Metrics: reward_mean (task reward, mean over control
intervals), reward_delivered_mean (after smoothing), every task count (reaches, resets, ...)
summed, events (DVS events), motor_rate_hz, and, from the weights at the bin's end,
weak_synapses (count with w < weak_threshold, the paper's 0.07) and active_fraction (w > 0);
the rule's diagnostics and the task's metrics come in through `close_bin(extra=...)`.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

__all__ = ["BinnedMetrics"]


class BinnedMetrics:
    """Accumulates control intervals and closes bins into tidy rows."""

    def __init__(self, count_names: tuple[str, ...], n_motor: int, interval_s: float, weak_threshold: float = 0.07):
        self.count_names, self.n_motor, self.interval_s = count_names, n_motor, interval_s
        self.weak_threshold = weak_threshold
        self.rows: list[tuple[float, str, float]] = []
        self._reset()

    def _reset(self) -> None:
        self.n_intervals = 0
        self.reward = self.delivered = 0.0
        self.counts = dict.fromkeys(self.count_names, 0)
        self.events = 0
        self.motor_spikes = 0

    def add_interval(self, reward: float, delivered: float, counts: dict[str, int], events: int) -> None:
        self.n_intervals += 1
        self.reward += reward
        self.delivered += delivered
        for name in self.count_names:
            self.counts[name] += counts.get(name, 0)
        self.events += events

    def add_motor_spikes(self, n: int) -> None:
        self.motor_spikes += n

    @property
    def recent_reward(self) -> float:
        return self.reward / self.n_intervals if self.n_intervals else float("nan")

    def close_bin(self, t_s: float, weights: np.ndarray, extra: dict[str, float] | None = None) -> None:
        """End the bin at t_s with the weights in force then; `extra` adds task/rule metrics."""
        if self.n_intervals == 0:
            return
        span = self.n_intervals * self.interval_s
        values = {
            "reward_mean": self.reward / self.n_intervals,
            "reward_delivered_mean": self.delivered / self.n_intervals,
            **{name: float(n) for name, n in self.counts.items()},
            "events": float(self.events),
            "motor_rate_hz": self.motor_spikes / span / self.n_motor,
            "weak_synapses": float(np.count_nonzero(weights < self.weak_threshold)),
            "active_fraction": float(np.mean(weights > 0)),
            **(extra or {}),
        }
        self.rows.extend((t_s, name, float(v)) for name, v in values.items())
        self._reset()

    def table(self) -> pd.DataFrame:
        return pd.DataFrame(self.rows, columns=["t_s", "metric", "value"])
