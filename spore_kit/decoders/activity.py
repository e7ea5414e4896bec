"""Low-pass activity of motor neurons, shared by the decoders.

a_k(t) = sum over spikes s of neuron k of exp(-(t - t_s)/tau)/tau, in Hz (the ROS-MUSIC
linear readout's trace), updated once per control interval from that interval's spikes.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["Activity"]


class Activity:
    """Exact exponential filter of spike trains given per network step."""

    def __init__(self, n: int, tau_s: float, dt_s: float, steps: int):
        self.a = np.zeros(n)
        self.tau = tau_s
        self.interval_decay = math.exp(-steps * dt_s / tau_s)
        # a spike in step j of the interval (j = 0..steps-1) has aged (steps - j)*dt at its end
        self.weights = np.exp(-(steps - np.arange(steps)) * dt_s / tau_s) / tau_s

    def update(self, spikes: np.ndarray) -> np.ndarray:
        """Fold in one interval's spikes (steps, n); return the activities at its end (Hz)."""
        self.a = self.a * self.interval_decay + self.weights @ spikes
        return self.a
