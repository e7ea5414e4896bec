"""Eq. 8 on arrays, w = w0*exp(theta - theta0) if theta >= 0 else 0, with numpy alone: what the
tables' readers derive w with from a stored theta (no Brian2 needed to read results)."""

from __future__ import annotations

import numpy as np

__all__ = ["weights"]


def weights(theta, w0: float, theta0: float) -> np.ndarray:
    """Eq. 8 on arrays (float64), as the tables' readers derive w from a stored theta."""
    theta = np.asarray(theta, dtype=np.float64)
    with np.errstate(over="ignore"):
        return np.where(theta >= 0, w0 * np.exp(theta - theta0), 0.0)
