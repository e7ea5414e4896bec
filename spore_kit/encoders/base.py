"""What every encoder shares: events of one control interval -> a (steps, neurons) count array."""

from __future__ import annotations

import numpy as np

from spore_kit.sensors.base import Events

__all__ = ["event_steps", "add_spikes"]


def event_steps(events: Events, t0_s: float, dt_s: float, n_steps: int) -> np.ndarray:
    """The network step of the interval [t0_s, t0_s + n_steps*dt_s) each event falls into.

    An event stamped exactly at the interval's end (a frame time) goes to its last step.
    """
    steps = ((events.t_s - t0_s) / dt_s + 1e-9).astype(np.int64)  # floor: times are >= t0_s
    return np.minimum(steps, n_steps - 1)


def add_spikes(counts: np.ndarray, steps: np.ndarray, neurons: np.ndarray) -> None:
    """counts[steps[i], neurons[i]] += 1 for every i (repeats add up), in one bincount."""
    flat = counts.reshape(-1)
    flat += np.bincount(steps * counts.shape[1] + neurons, minlength=flat.size).astype(counts.dtype)
