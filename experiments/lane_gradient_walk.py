"""Is lane following's gradient term a drift or noise? The walk's heat against the lag.

`spore_kit.walk.heat` is theta's mean squared step over a lag in units of what the temperature
T alone gives (2 T beta lag). A term that only carries noise, correlated over tau_g (g is a
low-pass of r*e), adds a constant to the heat once the lag is past tau_g: steps add like a
random walk. A drift, a gradient that keeps its sign, adds a part that grows with the lag.
Read from a collected sweep over synapse.c_g (the preset's 1 against 0, the walk without its
gradient) with dense snapshots; per condition, the median over seeds of the heat of the active
synapses at each lag, the start times every `--every` s.

    python experiments/lane_gradient_walk.py SWEEP --out results/lane_hold/gradient_walk.md
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd

from lane_collapse import markdown, rule_of
from spore_kit.results import job_config, load_sweep, read_snapshots
from spore_kit.runtime.tables import write_text
from spore_kit.walk import heat, steps_between

LAGS_S = (50, 100, 200, 400, 800, 1600, 3200)


def job_heat(snapshots: pd.DataFrame, synapse: dict, lag_s: float, every_s: float) -> float:
    """Mean heat of the active synapses over the lag, starts every `every_s` (beta: its mean
    over each step's interval)."""
    rule, end = rule_of(synapse), float(snapshots.t_s.max())
    values = []
    for t0 in np.arange(0.0, end - lag_s + 1e-9, every_s):
        beta = float(np.mean(rule.beta_at(np.arange(t0, t0 + lag_s, rule.T_u * 1e-3))))
        values.append(heat(steps_between(snapshots, t0, t0 + lag_s), lag_s, beta, rule.T, rule.theta_min,
                           rule.theta_max)["active"])  # fmt: skip
    return float(np.nanmean(values))


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sweep", type=Path, help="a collected sweep over synapse.c_g with dense snapshots")
    parser.add_argument("--every", type=float, default=100.0, help="s between the steps' start times")
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args(argv)
    sweep = load_sweep(args.sweep)
    snapshots = read_snapshots(args.sweep, columns=["job", "t_s", "pre", "post", "k", "theta"])
    heats = []
    for job in sorted(sweep.job.unique()):
        config = job_config(args.sweep, job)
        shots = snapshots[snapshots.job == job]
        for lag in LAGS_S:
            heats.append({"c_g": config["synapse"]["c_g"], "seed": config["seed"], "lag": lag,
                          "heat": job_heat(shots, config["synapse"], lag, args.every)})  # fmt: skip
    table = pd.DataFrame(heats).groupby(["c_g", "lag"]).heat.agg(["median", "min", "max", "count"])
    rows = []
    for lag in LAGS_S:
        row = {"lag (s)": f"{lag:g}"}
        for c_g in table.index.unique("c_g"):
            got = table.loc[(c_g, lag)]
            row[f"heat, c_g = {c_g:g}: median [min, max]"] = f"{got['median']:.2f} [{got['min']:.2f}, {got['max']:.2f}]"
            if c_g != 0.0 and 0.0 in table.index.unique("c_g"):
                row[f"the gradient's part, c_g = {c_g:g}"] = f"{got['median'] - table.loc[(0.0, lag), 'median']:.2f}"
        rows.append(row)
    seeds = int(table["count"].max())
    text = ["# Lane following's gradient term against the lag", "",
            f"Heat of the active synapses (theta's mean squared step over the lag / 2 T beta lag), median over {seeds} "
            f"seeds [range], start times every {args.every:g} s. The gradient's part is the heat "
            "with the gradient minus the heat without it: constant in the lag for noise past its correlation time, "
            "growing with the lag for a drift.", "", markdown(rows)]  # fmt: skip
    write_text(args.out, "\n".join(text))


if __name__ == "__main__":
    main()
