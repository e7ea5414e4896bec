"""How hot the SPORE walk of theta runs, read from two synapse snapshots.

Eq. 7 moves theta by T_u beta (c_p (mu - theta) + clip(c_g g, +-Delta)) plus Langevin noise of
variance 2 T T_u beta per update, so without the gradient a synapse's step over dt has mean
square 2 T beta dt (the prior's drift is second order over short dt). `heat` is a step's mean
square in units of that: about 1 for a walk driven by the temperature T alone (a retracted
synapse, whose e and g are frozen at 0), above 1 where the gradient term moves theta. A
gradient that only carries noise but is clipped at Delta every update walks at the clip's
speed T_u beta Delta per update whatever the reward says: that walk's heat grows as
(beta Delta)^2 dt tau_c / (T beta dt) with the gradient's correlation time tau_c, far above 1.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

__all__ = ["heat", "steps_between"]


def steps_between(snapshots: pd.DataFrame, t0: float, t1: float) -> pd.DataFrame:
    """theta at `t0` and `t1` (s) per synapse (pre, post, k) of one job's `snapshots`:
    columns theta0, theta1."""
    keys = ["pre", "post", "k"]
    a = snapshots[np.isclose(snapshots.t_s, t0)].set_index(keys).theta
    b = snapshots[np.isclose(snapshots.t_s, t1)].set_index(keys).theta
    return pd.DataFrame({"theta0": a, "theta1": b}).dropna()


def heat(steps: pd.DataFrame, dt_s: float, beta_per_ms: float, T: float, theta_min: float,
         theta_max: float) -> dict[str, float]:  # fmt: skip
    """The walk's heat over `dt_s` (`steps` from `steps_between`; beta the mean rate over the
    interval): for active synapses (theta >= 0 at both ends, w > 0) and retracted ones (theta <
    0 at both ends), the mean of (theta1 - theta0)^2 over 2 T beta dt; synapses at a bound at
    either end are left out (the bound hides their motion) and counted as `pinned` (share of
    all). NaN where a class has no synapse."""
    a, b = steps.theta0.to_numpy(), steps.theta1.to_numpy()
    free = (a > theta_min) & (a < theta_max) & (b > theta_min) & (b < theta_max)
    langevin = 2.0 * T * beta_per_ms * dt_s * 1e3
    out = {"pinned": float(1.0 - free.mean()) if free.size else float("nan")}
    for name, inside in (("active", (a >= 0) & (b >= 0)), ("retracted", (a < 0) & (b < 0))):
        chosen = free & inside
        out[name] = float(np.mean((b[chosen] - a[chosen]) ** 2) / langevin) if chosen.any() else float("nan")
        out[f"{name}_n"] = int(chosen.sum())
    return out
