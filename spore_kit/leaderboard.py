"""The bench's leaderboard: per task and rule of a collected `+experiment=rules/leaderboard`
sweep (a `rule` column), each rule's last-hour level, when its seeds first met the task's
criterion and whether they kept it, its seed-paired p against the random policy, its synaptic
operations per second, the share of its weights that change per control step and its wall
time per job."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from spore_kit import learning_speed
from spore_kit.results.files import TaskDeclaration
from spore_kit.results.stats import job_means, signed_rank_p

__all__ = ["REFERENCE", "leaderboard", "markdown"]

REFERENCE = "random"  # the arm every rule is paired with, seed for seed
LAST_S = 3600.0  # the level's window: the last hour (the whole run of a 1 h job)


def _level(rows: pd.DataFrame, task: TaskDeclaration) -> pd.Series:
    end = float(rows.t_s.max())
    return job_means(rows, task.performance, task.per_episode.get(task.performance), (max(0.0, end - LAST_S), end))


def leaderboard(sweep: pd.DataFrame, tasks: dict[str, TaskDeclaration], wall_s: dict[int, float] | None = None) -> pd.DataFrame:
    """One row per task and rule: n, level mean and s.e.m. over seeds, the median time to the
    task's criterion (s, inf if a seed never met it; NaN for a task without one) and the share
    of seeds that kept it through the last hour, the mean difference to the random policy of
    the same seed and its one-sided signed-rank p, synops per second, the share of weights that
    change per control step (`network.count_weight_changes`), wall time per job (s).

    Args:
        sweep: a collected sweep with `task`, `rule` and `seed` columns.
        tasks: task name -> its declaration (performance metric, per-episode metric, criterion).
        wall_s: job -> its wall time (build and run), where known.
    """
    out = []
    for task_name, in_task in sweep.groupby("task"):
        task = tasks[str(task_name)]
        level = _level(in_task, task)
        jobs = in_task.groupby("job")[["rule", "seed"]].first().join(level.rename("level"))
        synops, updates = (job_means(in_task, m) if (in_task.metric == m).any() else None
                           for m in ("synops_per_s", "weight_update_fraction"))  # fmt: skip
        reference = jobs[jobs.rule == REFERENCE].set_index("seed").level
        for rule, arm in jobs.groupby("rule"):
            rows = in_task[in_task.job.isin(arm.index)]
            speed = learning_speed.of_task(rows, task) if task.criterion else None
            paired = arm.set_index("seed").level.sub(reference).dropna() if rule != REFERENCE else pd.Series(dtype=float)
            walls = [wall_s[j] for j in arm.index if wall_s and j in wall_s]
            out.append({
                "task": str(task_name), "rule": str(rule), "metric": task.performance, "n": len(arm),
                "level": float(arm.level.mean()), "sem": float(arm.level.sem()) if len(arm) > 1 else float("nan"),
                "per_seed": ", ".join(f"{v:.3g}" for v in arm.sort_values("seed").level),
                "median_time_s": speed.median_s() if speed else float("nan"),
                "kept": speed.share_kept() if speed else float("nan"),
                "vs_random": float(paired.mean()) if len(paired) else float("nan"),
                "p": signed_rank_p(paired) if len(paired) else float("nan"),
                "synops_per_s": _mean_of(synops, arm.index),  # NaN for an agent (rule=ppo): no network
                "weight_update_fraction": _mean_of(updates, arm.index),
                "wall_s": float(np.mean(walls)) if walls else float("nan"),
            })  # fmt: skip
    return pd.DataFrame(out)


def _mean_of(per_job: pd.Series | None, jobs: pd.Index) -> float:
    return float(per_job.reindex(jobs).mean()) if per_job is not None else float("nan")


def _cell(value: float, spec: str = ".3g") -> str:
    return "-" if value is None or (isinstance(value, float) and math.isnan(value)) else format(value, spec)


def markdown(table: pd.DataFrame, tasks: dict[str, TaskDeclaration]) -> str:
    """The leaderboard as one Markdown table per task, rules by level (best first)."""
    lines = ["# Leaderboard", "",
             "Per task and rule: the performance metric over each job's last hour (per episode where it is "
             "one), mean +- s.e.m. over seeds and every seed's value; when the seeds first met the task's "
             "criterion (median, h) and the share that kept it through the last hour; the mean difference "
             f"to the random policy of the same seed and the one-sided signed-rank p that it lies above; "
             "synaptic operations per simulated second (NeuroBench's effective synops) and the share of weights "
             "that change per control step (its closed-loop weight updates); wall time per job."]  # fmt: skip
    for task_name, rows in table.groupby("task"):
        task = tasks[str(task_name)]
        criterion = learning_speed.criterion_text(task) if task.criterion else "none declared (task.criterion)"
        lines += ["", f"## {task_name}: {task.performance}", "", f"Criterion: {criterion}.", "",
                  "| rule | seeds | level | per seed | median time to criterion, h | kept | vs random | p | "
                  "synops/s | weights updated per step | wall s/job |", "|---|---|---|---|---|---|---|---|---|---|---|"]  # fmt: skip
        for r in rows.sort_values("level", ascending=False).itertuples():
            hours = "-" if math.isnan(r.median_time_s) else ("never" if math.isinf(r.median_time_s)
                                                             else f"{r.median_time_s / 3600:.2g}")  # fmt: skip
            lines.append(f"| {r.rule} | {r.n} | {_cell(r.level)} +- {_cell(r.sem, '.2g')} | {r.per_seed} | {hours} | "
                         f"{_cell(r.kept, '.0%')} | {_cell(r.vs_random, '+.3g')} | {_cell(r.p, '.3g')} | "
                         f"{_cell(r.synops_per_s, '.3g')} | {_cell(r.weight_update_fraction, '.3g')} | "
                         f"{_cell(r.wall_s, '.0f')} |")  # fmt: skip
    return "\n".join(lines) + "\n"
