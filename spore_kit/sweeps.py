"""Reading a collected sweep (`sweep.parquet` and its job directories) for figures and notebooks.

A condition is one combination of the swept values other than the seed: curves are averaged
over the seeds of a condition.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import yaml

__all__ = ["conditions", "condition_label", "load_sweep", "load_synapses", "job_config", "job_choices",
           "performance_table"]

_NOT_SWEPT = ("job", "t_s", "metric", "value", "seed", "task")


def load_sweep(directory: str | Path) -> pd.DataFrame:
    """The tidy table `spore-kit-collect` wrote: job, t_s, metric, value, swept values, task."""
    return pd.read_parquet(Path(directory) / "sweep.parquet")


def conditions(sweep: pd.DataFrame) -> list[str]:
    """The override columns whose value varies across the runs (a value common to every run,
    like `duration=18000`, does not split them), except job, seed, time and value."""
    return [c for c in sweep.columns if c not in _NOT_SWEPT and sweep[c].nunique(dropna=False) > 1]


def condition_label(keys: list[str], values) -> str:
    values = values if isinstance(values, tuple) else (values,)
    return ", ".join(f"{k}={v}" for k, v in zip(keys, values)) or "all runs"


def job_config(directory: str | Path, job: int) -> dict:
    """The composed config a job ran (its `.hydra/config.yaml`)."""
    return yaml.safe_load((Path(directory) / str(job) / ".hydra" / "config.yaml").read_text())


def job_choices(directory: str | Path, job: int | str) -> dict[str, str]:
    """The config group options a job ran with (task, encoder, ...: Hydra's runtime choices)."""
    hydra = yaml.safe_load((Path(directory) / str(job) / ".hydra" / "hydra.yaml").read_text())
    return hydra["hydra"]["runtime"]["choices"]


def load_synapses(directory: str | Path, sweep: pd.DataFrame, times: list[float] | None = None) -> pd.DataFrame:
    """Every collected job's synapse snapshots (only at `times` if given), with the job's
    swept values as columns, like `sweep`."""
    keys = [c for c in ("job", "task", "seed") if c in sweep] + conditions(sweep)
    frames = []
    for row in sweep[keys].drop_duplicates("job").itertuples(index=False):
        filters = [("t_s", "in", list(times))] if times is not None else None
        table = pd.read_parquet(Path(directory) / str(row.job) / "synapses.parquet", filters=filters)
        for key, value in zip(keys, row):
            table[key] = value
        frames.append(table)
    return pd.concat(frames, ignore_index=True)


def performance_table(sweep: pd.DataFrame, metric_of_task: dict[str, str]) -> pd.DataFrame:
    """Per task and condition: its performance metric (`metric_of_task[task]`) averaged over
    each job's bins, then the mean, s.e.m. and number of jobs. Columns: task, the condition
    columns, metric, mean, sem, n, per_job (the jobs' values, comma-separated)."""
    rows = []
    by = conditions(sweep)
    for task, in_task in sweep.groupby("task"):
        metric = metric_of_task[str(task)]
        per_job = in_task[in_task.metric == metric].groupby(["job", *by], dropna=False).value.mean().reset_index()
        groups = per_job.groupby(by, dropna=False) if by else [((), per_job)]
        for values, jobs in groups:
            values = values if isinstance(values, tuple) else (values,)
            n = len(jobs)
            rows.append({"task": task, **dict(zip(by, values)), "metric": metric, "mean": jobs.value.mean(),
                         "sem": jobs.value.std(ddof=1) / n**0.5 if n > 1 else float("nan"), "n": n,
                         "per_job": ", ".join(f"{v:.3g}" for v in jobs.value)})  # fmt: skip
    return pd.DataFrame(rows)
