"""Statistics of collected sweeps: per-job means over full bins or per episode, tables by
condition, and seed-paired comparisons (with a reference policy, or with the same sweep run
elsewhere) by Wilcoxon's exact signed-rank test."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from spore_kit.errors import ResultsError
from spore_kit.results.tables import condition_label, conditions, full_bins

__all__ = ["job_means", "performance_table", "WINDOWS", "against_reference", "versus_sweep", "half_level",
           "reference_level", "mean_sem", "signed_rank_p"]


def job_means(rows: pd.DataFrame, metric: str, episodes: str | None = None,
              window: tuple[float, float] | None = None) -> pd.Series:
    """Per job: `metric`'s mean over its bins ending in `window` (t0, t1] (default: all), from
    the job's rows from its first bin on. A per-bin metric (a count, a mean over the bin) is
    averaged over full bins (`full_bins`). A per-episode metric (the mean over the episodes
    that ended in each bin, `episodes` the metric counting them) is weighted by that count, so
    each episode counts once wherever it ended; a job whose bins ended none keeps its last bin
    (the running episode so far, a lower bound). See `TaskConfig.per_episode`."""
    if episodes is None:
        rows = full_bins(rows)
    if window is not None:
        rows = rows[(rows.t_s > window[0] + 1e-9) & (rows.t_s <= window[1] + 1e-9)]
    values = rows[rows.metric == metric].set_index(["job", "t_s"]).value.sort_index()
    if episodes is None:
        return values.groupby("job").mean()
    count = rows[rows.metric == episodes].set_index(["job", "t_s"]).value.reindex(values.index)
    ended = (values * count).groupby("job").sum() / count.groupby("job").sum()
    return ended.where(count.groupby("job").sum() > 0, values.groupby("job").last())


def performance_table(sweep: pd.DataFrame, metric_of_task: dict[str, str],
                      episodes_of_task: dict[str, str | None] | None = None) -> pd.DataFrame:
    """Per task and condition: its performance metric (`metric_of_task[task]`) averaged over
    each job's bins (`job_means`: full bins, or per episode where `episodes_of_task[task]`
    names the count), then the mean, s.e.m. and number of jobs. Columns: task, the condition
    columns, metric, mean, sem, n, per_job (the jobs' values, comma-separated)."""
    rows = []
    by = conditions(sweep)
    keys = sweep.groupby("job")[by].first() if by else None
    for task, in_task in sweep.groupby("task"):
        metric = metric_of_task[str(task)]
        means = job_means(in_task, metric, (episodes_of_task or {}).get(str(task))).rename("value")
        per_job = means.to_frame().join(keys).reset_index() if by else means.reset_index()
        groups = per_job.groupby(by, dropna=False) if by else [((), per_job)]
        for values, jobs in groups:
            values = values if isinstance(values, tuple) else (values,)
            mean, sem, n = mean_sem(jobs.value)
            rows.append({"task": task, **dict(zip(by, values)), "metric": metric, "mean": mean, "sem": sem, "n": n,
                         "per_job": ", ".join(f"{v:.3g}" for v in jobs.value)})  # fmt: skip
    return pd.DataFrame(rows)


WINDOWS = ("all", "last quarter")  # the spans of a run the paired comparisons average over


def _window_means(rows: pd.DataFrame, metric: str, episodes: str | None, end: float) -> pd.DataFrame:
    """Per job (rows), `metric`'s `job_means` over each of `WINDOWS` of a run ending at `end` s:
    the whole run and its last quarter."""
    spans = {"all": None, "last quarter": (0.75 * end, end)}
    return pd.DataFrame({w: job_means(rows, metric, episodes, spans[w]) for w in WINDOWS})


def against_reference(sweep: pd.DataFrame, metric_of_task: dict[str, str],
                      episodes_of_task: dict[str, str | None] | None = None, key: str = "policy",
                      value: str = "random") -> pd.DataFrame:
    """Per task and condition of a sweep that swept `key` with `value` (by default the random
    policy): its performance minus that of `key=value` with the same seed and other keys, as
    job means over the whole run and over its last quarter, with the one-sided signed-rank p
    that it lies above. Columns: task, condition, metric, pairs, then the mean difference and p
    of each window."""
    by = conditions(sweep)
    if key not in by or "seed" not in sweep or value not in set(sweep[key].astype(str)):
        return pd.DataFrame()
    others = [k for k in by if k != key]
    keys = sweep.groupby("job")[[key, "seed", *others]].first()
    keys["reference"] = keys[key].astype(str) == value
    rows = []
    for task, in_task in sweep.groupby("task"):
        metric, episodes = metric_of_task[str(task)], (episodes_of_task or {}).get(str(task))
        means = _window_means(in_task, metric, episodes, float(in_task.t_s.max())).join(keys)
        paired = means[~means.reference].merge(means[means.reference].drop(columns=[key, "reference"]),
                                               on=["seed", *others], suffixes=("", " reference"))  # fmt: skip
        for values, jobs in paired.groupby([key, *others], dropna=False):
            record = {"task": task, "condition": condition_label([key, *others], values), "metric": metric,
                      "pairs": len(jobs)}  # fmt: skip
            for w in WINDOWS:
                d = jobs[w] - jobs[f"{w} reference"]
                record |= {f"difference, {w}": float(d.mean()), f"p, {w}": signed_rank_p(d)}
            rows.append(record)
    return pd.DataFrame(rows)


def versus_sweep(sweep: pd.DataFrame, other: pd.DataFrame, metric_of_task: dict[str, str],
                 episodes_of_task: dict[str, str | None] | None = None) -> pd.DataFrame:
    """Per task and condition of `sweep`: its performance minus that of the same task, condition
    and seed in the collected sweep `other` (the same experiment run by another version of
    spore-kit, on another machine or device), as job means over the whole run and over its last
    quarter, with the two-sided signed-rank p: the two agree where the differences are within
    noise. Conditions are the keys that vary in either sweep and both record. Columns: task,
    condition, metric, pairs, then per window this sweep's mean, the other's, the mean
    difference and p.

    Raises:
        ResultsError: a task ran for another duration in `other`.
    """
    keys = [k for k in dict.fromkeys(conditions(sweep) + conditions(other)) if k in sweep and k in other]
    rows = []
    for task, in_task in sweep.groupby("task"):
        there = other[other.task == task]
        if there.empty:
            continue
        end, end_there = float(in_task.t_s.max()), float(there.t_s.max())
        if not math.isclose(end, end_there):
            raise ResultsError(f"{task}: the sweeps ran for {end:g} s and {end_there:g} s: nothing to pair")
        metric, episodes = metric_of_task[str(task)], (episodes_of_task or {}).get(str(task))

        def per_job(rows: pd.DataFrame) -> pd.DataFrame:
            means = _window_means(rows, metric, episodes, end)
            ids = rows.groupby("job")[[*keys, "seed"]].first()
            return means.join(ids.assign(**{f"{k} as text": ids[k].map(_as_text) for k in [*keys, "seed"]}))

        on = [f"{k} as text" for k in [*keys, "seed"]]
        paired = per_job(in_task).merge(per_job(there).drop(columns=[*keys, "seed"]), on=on, suffixes=("", " other"))
        for values, jobs in paired.groupby(keys, dropna=False) if keys else [((), paired)]:
            record = {"task": task, "condition": condition_label(keys, values), "metric": metric, "pairs": len(jobs)}
            for w in WINDOWS:
                d = jobs[w] - jobs[f"{w} other"]
                p = min(1.0, 2 * min(signed_rank_p(d), signed_rank_p(-d))) if (d != 0).any() else 1.0  # identical: 1
                record |= {f"this, {w}": float(jobs[w].mean()), f"other, {w}": float(jobs[f"{w} other"].mean()),
                           f"difference, {w}": float(d.mean()), f"p, {w}": p}  # fmt: skip
            rows.append(record)
    return pd.DataFrame(rows)


def _as_text(value) -> str:
    """A swept value as both sweeps spell it (0.25 and "0.25" alike; unset as empty)."""
    return "" if pd.isna(value) else str(value)


def half_level(values, means) -> float | None:
    """Where a performance that falls with a swept quantity (e.g. a noise level) first reaches
    half its value at the smallest one: linear between the two swept values around it; None if
    it never falls that far over the values swept."""
    order = np.argsort(np.asarray(values, float))
    x, y = np.asarray(values, float)[order], np.asarray(means, float)[order]
    half = y[0] / 2
    below = np.flatnonzero(y <= half)
    if y[0] <= 0 or not below.size:
        return None
    i = int(below[0])
    return float(x[i - 1] + (y[i - 1] - half) / (y[i - 1] - y[i]) * (x[i] - x[i - 1]))


def reference_level(sweep: pd.DataFrame, task: str, metric: str,
                    episodes: str | None = None) -> tuple[float, float, int]:
    """A reference sweep's (e.g. `policy=random`) level of `metric` for `task`: each job's
    mean over its bins (`job_means`), then (mean, s.e.m., number of jobs) over jobs."""
    rows = sweep[sweep.task == task]
    if not (rows.metric == metric).any():
        raise ValueError(f"the reference sweep has no {metric!r} for task {task!r}")
    return mean_sem(job_means(rows, metric, episodes))


def mean_sem(values: pd.Series) -> tuple[float, float, int]:
    """(mean, s.e.m., count) of per-job values; NaN where there are too few for either."""
    n = len(values)
    mean = float(values.mean()) if n else float("nan")
    return mean, float(values.std(ddof=1) / n**0.5) if n > 1 else float("nan"), n


def signed_rank_p(differences) -> float:
    """Exact one-sided p of Wilcoxon's signed-rank test that paired differences lie above 0:
    P(W+ >= w) over the 2^n equally likely signs of the ranks of |d|, zero differences left
    out, tied |d| given their mean rank; NaN with no nonzero difference. Robust to the one
    seed whose lap makes a mean, where a t-test on seeds is not."""
    d = pd.Series(differences, dtype=float)
    d = d[d != 0]
    if d.empty:
        return float("nan")
    ranks = (2 * d.abs().rank(method="average")).round().astype(int)  # doubled: mean ranks are halves
    observed = int(ranks[d > 0].sum())
    counts = {0: 1}  # sum of doubled ranks with a + sign -> number of sign patterns
    for r in ranks:
        grown = dict(counts)
        for total, ways in counts.items():
            grown[total + r] = grown.get(total + r, 0) + ways
        counts = grown
    return sum(ways for total, ways in counts.items() if total >= observed) / 2 ** len(ranks)
