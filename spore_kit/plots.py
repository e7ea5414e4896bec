"""Figures drawn from result tables only (so notebooks and reports can redraw them)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

__all__ = ["summary_figure"]


def summary_figure(metrics: pd.DataFrame, synapses: pd.DataFrame, path: str | Path, performance: str) -> Path:
    """Learning curve (`performance` per bin, and mean reward) beside the weight histograms."""
    fig, (ax_perf, ax_w) = plt.subplots(1, 2, figsize=(10, 3.8))
    wide = metrics.pivot_table(index="t_s", columns="metric", values="value")
    if performance in wide:
        ax_perf.plot(wide.index, wide[performance], marker="o", color="C0")
        ax_perf.set_ylabel(f"{performance} per bin", color="C0")
    ax_r = ax_perf.twinx()
    ax_r.plot(wide.index, wide["reward_mean"], color="C1", alpha=0.7)
    ax_r.set_ylabel("mean reward", color="C1")
    ax_perf.set_xlabel("simulated time (s)")
    ax_perf.set_title("learning curve")
    times = np.sort(synapses.t_s.unique())
    w_max = max(float(synapses.w.max()), 1e-3)
    bins = np.linspace(0, w_max, 40)
    for t, color in zip((times[0], times[-1]), ("C7", "C3")):
        w = synapses.w[synapses.t_s == t]
        ax_w.hist(w, bins=bins, histtype="step", color=color, label=f"t = {t:g} s")
    ax_w.set_yscale("log")
    ax_w.set_xlabel("weight w")
    ax_w.set_ylabel("synapses")
    ax_w.set_title("weights")
    ax_w.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return Path(path)
