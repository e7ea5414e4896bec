"""Does lane following's reward tell a learned policy that laps from one that leaves where the
first U-turn ends? Per job of collected 5 h lane sweeps, over its last hour: the mean reward per
step (`reward_mean`, what SPORE's gradient follows) against the time on lane per episode (the
task's measure), as a table per arm and one scatter figure.

If the policies that leave every 20-50 s earn about what lapping ones earn per step, the rule
has little to climb from that plateau to the lap: the keep rate is then the reward's, not only
the walk's (docs/research-notes.md, note 12).

    python experiments/lane_plateau.py --arm "preset=results/kaiser2019/presets/lane_following" \\
        --arm "hold 10 s=results/lane_hold/tuning" --out results/lane_hold

writes `plateau.md` and `plateau.png` into --out.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from spore_kit.results import job_means, load_sweep
from spore_kit.runtime.tables import write_text

LAST_S = 3600.0  # the last hour
LAPS_S = 60.0  # the task's criterion: a lapping policy holds >= 60 s per episode
PLATEAU_S = (15.0, 60.0)  # policies that leave the lane the same place every episode, after the U-turn


def last_hour(directory: Path) -> pd.DataFrame:
    """Per job of the sweep in `directory`: seed, annealing, time on lane per episode and reward
    per step over its last hour."""
    sweep = load_sweep(directory)
    end = float(sweep.t_s.max())
    window = (end - LAST_S, end)
    jobs = sweep.drop_duplicates("job").set_index("job")
    out = pd.DataFrame({"seed": jobs.seed.astype(int),
                        "anneal": jobs["synapse.anneal"] if "synapse.anneal" in jobs else True,
                        "time_on_lane_s": job_means(sweep, "time_on_lane_s", "resets", window),
                        "reward_per_step": job_means(sweep, "reward_mean", None, window)})  # fmt: skip
    return out.reset_index()


def kind(time_on_lane_s: float) -> str:
    if time_on_lane_s >= LAPS_S:
        return "laps"
    return "plateau" if PLATEAU_S[0] <= time_on_lane_s < PLATEAU_S[1] else "leaves early"


def summary(arms: dict[str, pd.DataFrame]) -> str:
    lines = ["| arm | kind (last hour) | jobs | time on lane, s per episode (median) | reward per step: median [min, max] |",
             "|---|---|---|---|---|"]
    for label, table in arms.items():
        for name, rows in table.groupby(table.time_on_lane_s.map(kind)):
            r = rows.reward_per_step
            lines.append(f"| {label} | {name} | {len(rows)} | {rows.time_on_lane_s.median():.3g} | "
                         f"{r.median():.3f} [{r.min():.3f}, {r.max():.3f}] |")
    return "\n".join(lines) + "\n"


def figure(arms: dict[str, pd.DataFrame]) -> Figure:
    fig = Figure(figsize=(6.4, 4.0))
    ax = fig.subplots()
    for (label, table), marker in zip(arms.items(), "osD^v"):
        ax.scatter(table.time_on_lane_s, table.reward_per_step, marker=marker, alpha=0.7, label=label)
    ax.axvline(LAPS_S, color="grey", ls="--", lw=1)
    ax.set_xscale("log")
    ax.set_xlabel("last hour: time on lane, s per episode")
    ax.set_ylabel("last hour: reward per step")
    ax.set_title("what the reward pays a policy that laps and one that does not")
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--arm", action="append", required=True, help="LABEL=DIR of a collected 5 h lane sweep")
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args()
    arms = {label: last_hour(Path(path)) for label, path in (a.split("=", 1) for a in args.arm)}
    args.out.mkdir(parents=True, exist_ok=True)
    text = summary(arms)
    write_text(args.out / "plateau.md", "# Reward per step against time on lane, last hour\n\n"
               f"Kinds: laps >= {LAPS_S:g} s per episode; plateau {PLATEAU_S[0]:g}-{PLATEAU_S[1]:g} s; "
               f"leaves early below. Written by `python experiments/lane_plateau.py`.\n\n" + text)
    figure(arms).savefig(args.out / "plateau.png", dpi=110)
    print(text)


if __name__ == "__main__":
    main()
