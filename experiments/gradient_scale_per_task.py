"""Could one gradient scale c_g serve both tasks? The gradient's size per task, from the tables.

The presets run reaching at c_g = 1e-6 and lane following at the module's 1. The SPORE update
takes clip(c_g g, +-max_param_change) with g the reward-weighted eligibility (Eq. 6), so what a
task needs is a size of |c_g g|, and g scales with the reward (r) and with the eligibility
(e, which sums w y (z - rho h) over the input's spikes). For every collected sweep given, per
task, reward normalisation and c_g, this reads from `sweep.parquet` and `jobs.yaml`: the raw
and the delivered reward per step, the DVS events per second, the mean |c_g g| per update and
|g| = that / c_g, the share of clipped updates, in the first and the last hour, and the
task's performance in the last hour (mean over jobs, the jobs' count).

    python experiments/gradient_scale_per_task.py --out results/learning/gradient_scale_per_task \
        results/kaiser2019/presets/reaching results/kaiser2019/as_stated/reaching ...

writes `summary.md` (the table) into --out.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd

from spore_kit import registry
from spore_kit.results import job_config, job_means, load_sweep
from spore_kit.runtime.tables import write_text

HOUR = 3600.0


def rows_of(directory: Path) -> list[dict]:
    """One row per (task, reward_norm_tau, c_g, anneal) of the sweep in `directory`."""
    sweep = load_sweep(directory)
    configs = {job: job_config(directory, job) for job in sweep.job.unique()}
    keys = pd.DataFrame([{"job": job, "norm_tau": c["reward_norm_tau"], "c_g": c["synapse"]["c_g"],
                          "cp": c["synapse"]["cp"], "anneal": c["synapse"]["anneal"], "bin_s": c["metrics_bin"]}
                         for job, c in configs.items()])  # fmt: skip
    out = []
    registry.import_all()
    for (task, norm, c_g, cp, anneal), jobs in sweep.merge(keys, on="job").groupby(
            ["task", "norm_tau", "c_g", "cp", "anneal"]):  # fmt: skip
        end = float(jobs.t_s.max())
        first, last = (0.0, min(HOUR, end)), (max(end - HOUR, 0.0), end)
        cfg = registry.lookup("task", str(task))

        def mean(metric: str, window) -> float:
            return float(job_means(jobs, metric, cfg.per_episode.get(metric), window).mean())

        out.append({"sweep": directory.as_posix(), "task": task, "norm_tau": norm, "c_g": c_g, "c_p": cp,
                    "anneal": anneal, "jobs": jobs.job.nunique(), "hours": end / HOUR,
                    "reward": mean("reward_mean", first), "delivered": mean("reward_delivered_mean", first),
                    "events_per_s": mean("events", first) / float(jobs.bin_s.iloc[0]),
                    "g_first": mean("gradient_mean", first) / c_g, "g_last": mean("gradient_mean", last) / c_g,
                    "cg_g_last": mean("gradient_mean", last), "clipped_last": mean("clipped_fraction", last),
                    "performance": cfg.performance, "last_hour": mean(cfg.performance, last)})  # fmt: skip
    return out


def markdown(rows: list[dict]) -> str:
    lines = ["| sweep | task | reward_norm_tau | c_g | c_p | anneal | jobs x h | reward per step | delivered "
             "| DVS events per s | abs(g), hour 1 | abs(g), last hour | abs(c_g g), last hour | clipped, last hour "
             "| performance, last hour |", "|" + "---|" * 15]
    for r in rows:
        lines.append(f"| `{r['sweep']}` | {r['task']} | {r['norm_tau']:g} | {r['c_g']:g} | {r['c_p']:g} | {r['anneal']} "
                     f"| {r['jobs']} x {r['hours']:.3g} | {r['reward']:.3g} | {r['delivered']:.3g} "
                     f"| {r['events_per_s']:.3g} | {r['g_first']:.3g} | {r['g_last']:.3g} | {r['cg_g_last']:.3g} "
                     f"| {r['clipped_last']:.0%} | {r['last_hour']:.3g} {r['performance']} |")  # fmt: skip
    return "\n".join(lines) + "\n"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sweeps", nargs="+", help="collected sweep folders")
    ap.add_argument("--out", required=True, help="folder for summary.md")
    args = ap.parse_args()
    rows = [row for directory in args.sweeps for row in rows_of(Path(directory))]
    table = markdown(rows)
    write_text(Path(args.out) / "summary.md", "# The gradient's size per task (experiments/gradient_scale_per_task.py)\n\n"
               + table)
    print(table, end="")


if __name__ == "__main__":
    main()
