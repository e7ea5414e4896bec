"""Why lane following loses the laps it learns: how hot the SPORE walk runs while a policy laps.

`spore_kit.walk.heat` measures a snapshot interval's mean squared theta step in units of what
the temperature T alone gives (2 T beta dt). This reads

- one traced run (`--trace`: a job directory with dense snapshots, or an earlier --out, which
  keeps the trace's intervals, metrics and config) and draws, against time, its
  time on lane per episode and the heat of its active and its retracted synapses;
- collected sweeps (`--arm LABEL=DIR`, snapshots every hour or half hour) and gives per arm
  the heat of the active synapses in the intervals where the policy laps (>= the task's
  criterion, 60 s per episode) and where it does not, the clipped share of the updates in the
  bins of each kind, and per seed the criterion met, lost, kept;
- a short sweep over the gradient scale c_g (`--scale DIR`): per condition, the clipped share
  of the updates and the mean |c_g g|, which say whether a smaller c_g brings the gradient
  term inside the clip.

    python experiments/lane_collapse.py --trace TRACE_DIR --arm presets=results/lane_collapse/presets \\
        --out results/lane_collapse

writes `summary.md` (the tables) and `collapse.png` into --out.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
from pathlib import Path

import numpy as np
import pandas as pd
import yaml
from matplotlib.figure import Figure

from spore_kit import learning_speed
from spore_kit.rules.spore import SporeRule
from spore_kit.results import conditions, job_config, job_means, load_sweep, read_snapshots
from spore_kit.runtime.tables import write_table, write_text
from spore_kit.walk import heat, steps_between

LEVEL, EPISODES = 60.0, "resets"  # lane following's criterion: 60 s per episode (TaskConfig.criterion)


def rule_of(synapse: dict) -> SporeRule:
    """The SPORE rule of a composed config's synapse group (its schema's fields)."""
    return SporeRule(**{f.name: synapse[f.name] for f in dataclasses.fields(SporeRule) if f.name in synapse})


def intervals(snapshots: pd.DataFrame, metrics: pd.DataFrame, synapse: dict) -> pd.DataFrame:
    """Per interval between consecutive snapshots of one job: its heat (`walk.heat`, beta the
    mean over the interval's updates), time on lane per episode and clipped share over it."""
    times, rule = sorted(snapshots.t_s.unique()), rule_of(synapse)
    rows = []
    for t0, t1 in zip(times[:-1], times[1:]):
        beta = float(np.mean(rule.beta_at(np.arange(t0, t1, rule.T_u * 1e-3))))
        h = heat(steps_between(snapshots, t0, t1), t1 - t0, beta, rule.T, rule.theta_min, rule.theta_max)
        inside = metrics.assign(job=0)
        window = (t0, max(t1, float(inside.t_s[inside.t_s >= t1 - 1e-9].min())))  # at least the bin ending after t1
        lane = job_means(inside, "time_on_lane_s", EPISODES, window)
        clipped = job_means(inside, "clipped_fraction", None, window) / job_means(inside, "active_fraction", None, window)
        rows.append({"t0": t0, "t1": t1, **h, "time_on_lane_s": float(lane.iloc[0]) if len(lane) else math.nan,
                     "clipped_fraction": float(clipped.iloc[0]) if len(clipped) else math.nan})
    return pd.DataFrame(rows)


TRACE = ("trace_intervals.parquet", "trace_metrics.parquet", "trace_config.yaml")  # what --out keeps of the trace


def trace(directory: Path) -> tuple[pd.DataFrame, pd.DataFrame, dict]:
    """A traced job directory's intervals, its metrics and composed config; or the three as an
    earlier call wrote them into its --out (`TRACE`), which needs no snapshots."""
    if not (directory / "synapses.parquet").exists():
        parts, metrics, config = (directory / name for name in TRACE)
        return pd.read_parquet(parts), pd.read_parquet(metrics), yaml.safe_load(config.read_text())
    config = yaml.safe_load((directory / ".hydra" / "config.yaml").read_text())
    metrics = pd.read_parquet(directory / "metrics.parquet")
    snapshots = pd.read_parquet(directory / "synapses.parquet")
    return intervals(snapshots, metrics, config["synapse"]), metrics, config


def arm(directory: Path) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Per job of a collected sweep: its intervals (column job), and per seed the criterion's
    first time, loss time, falls, last hour and whether it kept it."""
    sweep = load_sweep(directory)
    snapshots = read_snapshots(directory, columns=["job", "t_s", "pre", "post", "k", "theta"])
    parts, seeds = [], []
    for job, rows in sweep.groupby("job"):
        config = job_config(directory, job)
        got = intervals(snapshots[snapshots.job == job], rows.drop(columns="job"), config["synapse"])
        parts.append(got.assign(job=job, seed=config["seed"], anneal=config["synapse"]["anneal"]))
        curve = rows[rows.metric == "time_on_lane_s"].set_index("t_s").value
        end = float(curve.index.max())
        last = float(job_means(rows, "time_on_lane_s", EPISODES, (end - learning_speed.KEEP_S, end)).iloc[0])
        first = learning_speed.time_to_criterion(curve, LEVEL, 0.0)
        seeds.append({"job": job, "seed": config["seed"], "anneal": config["synapse"]["anneal"], "first_s": first,
                      "lost_s": learning_speed.lost_at(curve, LEVEL, 0.0), "falls": learning_speed.falls(curve, LEVEL),
                      "last_hour": last, "kept": learning_speed.keeps(last, first, LEVEL)})  # fmt: skip
    return pd.concat(parts, ignore_index=True), pd.DataFrame(seeds)


def arm_row(label: str, parts: pd.DataFrame, seeds: pd.DataFrame) -> dict:
    """One arm's line of the summary (annealed runs only where the arm has both)."""
    laps = parts.time_on_lane_s >= LEVEL
    lo, hi = learning_speed.bootstrap_interval(seeds.kept.astype(float), np.mean)

    def median(values) -> str:
        return f"{np.nanmedian(values):.3g}" if len(values) else "-"

    return {"arm": label, "seeds": len(seeds), "interval (s)": f"{np.median(parts.t1 - parts.t0):g}",
            "met": f"{int(np.isfinite(seeds.first_s).sum())}",
            "kept": f"{seeds.kept.mean():.0%} [{lo:.0%}, {hi:.0%}] ({int(seeds.kept.sum())} of {len(seeds)})",
            "median last hour (s)": f"{np.nanmedian(seeds.last_hour):.0f}" if len(seeds) else "-",
            "falls per seed": median(seeds.falls),
            "heat, lapping": median(parts.active[laps]), "heat, not lapping": median(parts.active[~laps]),
            "heat, retracted": median(parts.retracted),
            "clipped (active), lapping": median(parts.clipped_fraction[laps]),
            "clipped (active), not lapping": median(parts.clipped_fraction[~laps]),
            "intervals lapping / not": f"{int(laps.sum())} / {int((~laps).sum())}"}  # fmt: skip


def scale_rows(directory: Path) -> list[dict]:
    """Per condition of a sweep over synapse.c_g (and the baseline): the clipped share of the
    updates (mean over bins), the mean |c_g g| and |g| (medians over bins), s per episode."""
    sweep = load_sweep(directory)
    keys = [k for k in conditions(sweep) if k != "seed"]
    rows = []
    for values, part in sweep.groupby(keys):
        wide = part.pivot_table(index=["job", "t_s"], columns="metric", values="value")
        c_g = float(dict(zip(keys, values))["synapse.c_g"])
        rows.append({**dict(zip(keys, values)), "seeds": part.job.nunique(), "s": f"{part.t_s.max():g}",
                     "clipped": f"{wide.clipped_fraction.mean():.2f}",
                     "mean abs(c_g g), median bin": f"{wide.gradient_mean.median():.3g}",
                     "mean abs(g), median bin": f"{wide.gradient_mean.median() / c_g:.3g}",
                     "s per episode": f"{job_means(part, 'time_on_lane_s', EPISODES).mean():.3g}"})  # fmt: skip
    return rows


def markdown(records: list[dict]) -> str:
    head = list(records[0])
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    return "\n".join(lines + ["| " + " | ".join(str(r[k]) for k in head) + " |" for r in records]) + "\n"


def figure(trace_parts: pd.DataFrame, trace_metrics: pd.DataFrame, config: dict, arms: dict[str, pd.DataFrame],
           path: Path) -> None:  # fmt: skip
    fig = Figure(figsize=(11, 7.5), layout="constrained")
    (a, b), (c, d) = fig.subplots(2, 2)
    lane = trace_metrics[trace_metrics.metric == "time_on_lane_s"].set_index("t_s").value
    a.step(lane.index, lane, where="pre", color="C0")
    a.axhline(LEVEL, color="C3", ls=":", lw=1, label="criterion: 60 s per episode")
    a.set_yscale("log")
    a.set_ylabel("time on lane per episode, per bin (s)")
    a.set_title(f"(a) one annealed run (seed {config['seed']}): laps found, then lost", fontsize="medium")
    a.legend(fontsize="small")
    mid = (trace_parts.t0 + trace_parts.t1) / 2
    b.plot(mid, trace_parts.active, color="C1", label="active synapses (theta >= 0): gradient + noise")
    b.plot(mid, trace_parts.retracted, color="C2", label="retracted synapses: the temperature T alone")
    b.axhline(1.0, color="0.4", ls="--", lw=1, label="a walk at the paper's T = 0.1")
    b.set_yscale("log")
    b.set_ylabel(f"heat per {trace_parts.t1.iloc[0] - trace_parts.t0.iloc[0]:g} s (step^2 / 2 T beta dt)")
    b.set_title("(b) the same run: the walk stays hot while it laps", fontsize="medium")
    b.legend(fontsize="small")
    laps = trace_parts.time_on_lane_s >= LEVEL
    b.scatter(mid[laps], trace_parts.active[laps], s=9, color="C0", zorder=3, label="while it laps (>= 60 s per episode)")
    b.legend(fontsize="small")
    for ax in (a, b):
        ax.set_xlabel("simulated time (s)")
    positions = np.arange(len(arms))
    for offset, (laps, color, name) in enumerate(((True, "C0", "intervals that lap"), (False, "C3", "intervals that do not"))):
        values = [parts.active[(parts.time_on_lane_s >= LEVEL) == laps].dropna().to_numpy() for parts in arms.values()]
        for x, v in zip(positions, values):
            c.scatter(np.full(v.size, x + (offset - 0.5) * 0.3), v, s=10, color=color, alpha=0.6,
                      label=name if x == 0 else None)  # fmt: skip
    c.axhline(1.0, color="0.4", ls="--", lw=1)
    c.set_yscale("log")
    c.set_xticks(positions, list(arms), fontsize="small", rotation=15, ha="right")
    c.set_ylabel("heat of the active synapses per interval")
    c.set_title("(c) every seed and interval: lapping does not cool the walk", fontsize="medium")
    c.legend(fontsize="small")
    for x, parts in zip(positions, arms.values()):
        d.scatter(np.full(len(parts), x) + np.linspace(-0.2, 0.2, len(parts)), parts.clipped_fraction, s=8,
                  c=np.where(parts.time_on_lane_s >= LEVEL, "C0", "C3"), alpha=0.6)  # fmt: skip
    d.set_xticks(positions, list(arms), fontsize="small", rotation=15, ha="right")
    d.set_ylabel("clipped share of active updates")
    d.set_title("(d) the gradient term sits at its clip (blue: lapping)", fontsize="medium")
    fig.savefig(path, dpi=110)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trace", type=Path, required=True)
    parser.add_argument("--arm", action="append", default=[], help="LABEL=DIR of a collected sweep")
    parser.add_argument("--scale", type=Path, help="a collected sweep over synapse.c_g")
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args(argv)
    trace_parts, trace_metrics, config = trace(args.trace)
    arms, records, per_seed = {}, [], []
    for spec in args.arm:
        label, directory = spec.split("=", 1)
        parts, seeds = arm(Path(directory))
        for anneal in sorted(parts.anneal.unique(), reverse=True):
            name = label if parts.anneal.nunique() == 1 else f"{label}, {'annealing on' if anneal else 'off'}"
            arms[name] = parts[parts.anneal == anneal]
            records.append(arm_row(name, parts[parts.anneal == anneal], seeds[seeds.anneal == anneal]))
            per_seed.append(seeds[seeds.anneal == anneal].assign(arm=name))
    args.out.mkdir(parents=True, exist_ok=True)
    write_table(trace_parts, args.out / TRACE[0], compact=True)
    write_table(trace_metrics, args.out / TRACE[1], compact=True)
    write_text(args.out / TRACE[2], yaml.safe_dump(config, sort_keys=False))
    figure(trace_parts, trace_metrics, config, arms, args.out / "collapse.png")
    seeds = pd.concat(per_seed, ignore_index=True)[["arm", "seed", "first_s", "lost_s", "falls", "last_hour", "kept"]]
    text = ["# Why lane following loses its laps", "",
            f"Traced run: seed {config['seed']}, heat per {trace_parts.t1.iloc[0] - trace_parts.t0.iloc[0]:g} s "
            f"(median of its intervals): active synapses {np.nanmedian(trace_parts.active):.3g} while lapping "
            f"{np.nanmedian(trace_parts.active[trace_parts.time_on_lane_s >= LEVEL]):.3g}, retracted "
            f"{np.nanmedian(trace_parts.retracted):.3g}.", "", "## Per arm", "",
            "Heat over each arm's snapshot interval (its median in the table): a persistent drift grows with the "
            "interval and the bounds cap it, so arms compare at equal intervals. Tuning arms run on seeds 100 and up, "
            "which no reported result uses; the committed arms on 0-11.", "", markdown(records),
            "## Per seed", "", markdown(seeds.round(3).to_dict("records"))]  # fmt: skip
    if args.scale is not None:
        text += ["## Gradient scale", "", "The gradient term's clip against c_g (a short sweep, `--scale`): where "
                 "|c_g g| stays above max_param_change, a smaller c_g does not bring the term inside the clip.", "",
                 markdown(scale_rows(args.scale))]  # fmt: skip
    write_text(args.out / "summary.md", "\n".join(text))


if __name__ == "__main__":
    main()
