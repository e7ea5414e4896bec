"""Reading a collected sweep for figures and notebooks.

A collected sweep directory holds `sweep.parquet` (every job's metrics), `snapshots.parquet`
(the jobs' synapse snapshots at a few times) and `jobs.yaml` (each job's composed config and
group choices), so it can be copied into `results/` without its job directories. Older or
uncollected directories are read from the job directories instead. Where a rule's w is Eq. 8
of theta (SPORE, static), the snapshots hold theta only and `read_snapshots` derives w.

A condition is one combination of the swept values other than the seed: curves are averaged
over the seeds of a condition.
"""

from __future__ import annotations

import copy
import functools
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq
import yaml

from spore_kit.errors import ResultsError
from spore_kit.rules.theta_to_w import weights
from spore_kit.runtime.tables import at_times

__all__ = ["SNAPSHOTS", "JOBS", "read_parquet", "read_yaml", "conditions", "condition_label", "load_sweep", "load_synapses", "snapshot_times",
           "job_config", "job_choices", "hydra_choices", "full_bins", "job_means", "performance_table",
           "against_reference", "versus_sweep", "half_level", "reference_level", "mean_sem", "signed_rank_p", "read_snapshots", "weights_of_theta"]

SNAPSHOTS, JOBS = "snapshots.parquet", "jobs.yaml"

_NOT_SWEPT = ("job", "t_s", "metric", "value", "seed", "task")


def read_parquet(path: str | Path, **kwargs) -> pd.DataFrame:
    """`pd.read_parquet(path, **kwargs)`, a file that is not a readable table refused naming it.

    Raises:
        ResultsError: the file is corrupt, truncated or not Parquet.
    """
    try:
        return pd.read_parquet(path, **kwargs)
    except (pa.ArrowException, OSError, ValueError) as err:
        if isinstance(err, FileNotFoundError):
            raise
        reason = str(err).splitlines()[0] if str(err) else type(err).__name__
        raise ResultsError(f"{Path(path).resolve()}: not a readable Parquet table ({reason})") from None


def read_yaml(path: str | Path):
    """A YAML file the project wrote (jobs.yaml, Hydra's records), a corrupt one refused naming it.

    Raises:
        ResultsError: the file is not valid YAML.
    """
    try:
        return yaml.load(Path(path).read_text(), Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
    except (yaml.YAMLError, UnicodeDecodeError) as err:
        raise ResultsError(f"{Path(path).resolve()}: not a readable YAML file ({type(err).__name__})") from None


def load_sweep(directory: str | Path) -> pd.DataFrame:
    """The tidy table `spore-kit-collect` wrote: job, t_s, metric, value, swept values, task.

    Raises:
        FileNotFoundError: naming the absolute path and what makes the table.
        ResultsError: the table is not readable.
    """
    path = Path(directory) / "sweep.parquet"
    if not path.exists():
        raise FileNotFoundError(f"no collected sweep at {path.resolve()}: run `spore-kit-collect "
                                f"{Path(directory).resolve()}` after its multirun (results/kaiser2019/reproduce.md)")
    return read_parquet(path)


def conditions(sweep: pd.DataFrame) -> list[str]:
    """The override columns whose value varies across the runs (a value common to every run,
    like `duration=18000`, does not split them), except job, seed, time and value."""
    return [c for c in sweep.columns if c not in _NOT_SWEPT and sweep[c].nunique(dropna=False) > 1]


def condition_label(keys: list[str], values) -> str:
    """"key=value, ..." of a condition; a key its sweep did not set (NaN in joined sweeps) is
    left out, and a condition that set none of them is "defaults"."""
    values = values if isinstance(values, tuple) else (values,)
    return ", ".join(f"{k}={v}" for k, v in zip(keys, values) if not pd.isna(v)) or ("defaults" if keys else "all runs")


@functools.lru_cache(maxsize=16)
def _jobs_file(path: Path, mtime_ns: int) -> dict:
    """A `jobs.yaml`, parsed once per version of the file (a sweep's is megabytes of YAML)."""
    return read_yaml(path)


def _collected_job(directory: Path, job: int | str) -> dict | None:
    """The job's entry of `jobs.yaml` ({config, choices}), or None without that file."""
    path = (directory / JOBS).resolve()
    return copy.deepcopy(_jobs_file(path, path.stat().st_mtime_ns)[int(job)]) if path.exists() else None


def job_config(directory: str | Path, job: int | str) -> dict:
    """The composed config a job ran (`jobs.yaml`, or its `.hydra/config.yaml`)."""
    entry = _collected_job(Path(directory), job)
    if entry is not None:
        return entry["config"]
    return read_yaml(Path(directory) / str(job) / ".hydra" / "config.yaml")


def job_choices(directory: str | Path, job: int | str) -> dict[str, str]:
    """The config group options a job ran with (task, encoder, ...: Hydra's runtime choices)."""
    entry = _collected_job(Path(directory), job)
    return entry["choices"] if entry is not None else hydra_choices(Path(directory) / str(job))


def hydra_choices(job_dir: str | Path) -> dict[str, str]:
    """The group options recorded in a job directory's `.hydra/hydra.yaml`."""
    hydra = read_yaml(Path(job_dir) / ".hydra" / "hydra.yaml")
    return hydra["hydra"]["runtime"]["choices"]


def snapshot_times(directory: str | Path, job: int | str) -> list[float]:
    """The sorted times (s) of the job's synapse snapshots that the directory holds (none for
    a job without synapses: an agent policy's)."""
    directory = Path(directory)
    if (directory / SNAPSHOTS).exists():
        table = read_parquet(directory / SNAPSHOTS, columns=["t_s"], filters=[("job", "==", int(job))])
    elif (directory / str(job) / "synapses.parquet").exists():
        table = read_parquet(directory / str(job) / "synapses.parquet", columns=["t_s"])
    else:
        return []
    return sorted(table.t_s.unique())


def weights_of_theta(table: pd.DataFrame, config: dict) -> pd.Series | None:
    """w by Eq. 8 from `table`'s theta with the job's `synapse.w0` and `theta0`, where its
    rule has that map (theta learned or set, no NaN); None otherwise (R-STDP's own w)."""
    synapse = config.get("synapse", {})
    if "w0" not in synapse or "theta0" not in synapse or table.theta.isna().any():
        return None
    return pd.Series(weights(table.theta.to_numpy(), synapse["w0"], synapse["theta0"]), index=table.index)


def read_snapshots(directory: str | Path, filters=None, columns: list[str] | None = None) -> pd.DataFrame:
    """Rows of a collected `snapshots.parquet` (a Parquet `filters`; the `columns` wanted, job
    among them), with w as float32: stored, or derived from theta by Eq. 8 with each job's w0
    and theta0 (`jobs.yaml`) where the file holds theta only (`spore-kit-collect`)."""
    directory = Path(directory)
    try:
        stored = set(pq.read_schema(directory / SNAPSHOTS).names)
    except (pa.ArrowException, OSError) as err:
        raise ResultsError(f"{(directory / SNAPSHOTS).resolve()}: not a readable Parquet table ({err})") from None
    derive = "w" not in stored and (columns is None or "w" in columns)
    read = None if columns is None else [c for c in columns if c in stored] + (["theta"] * (derive and "theta" not in columns))
    table = read_parquet(directory / SNAPSHOTS, columns=read, filters=filters)
    if derive:
        table["w"] = np.float32(0)
        for job, rows in table.groupby("job"):
            table.loc[rows.index, "w"] = weights_of_theta(rows, job_config(directory, job)).astype("float32")
        table = table[columns] if columns is not None else table
    return table


def load_synapses(directory: str | Path, sweep: pd.DataFrame, times: list[float] | None = None) -> pd.DataFrame:
    """Every collected job's synapse snapshots (only at `times` if given), with the job's
    swept values as columns, like `sweep`: from `snapshots.parquet` where the directory has
    one, else from the job directories (a job without synapses, an agent policy's, has no rows)."""
    directory = Path(directory)
    keys = [c for c in ("job", "task", "seed") if c in sweep] + conditions(sweep)
    collected = (directory / SNAPSHOTS).exists()
    frames = []
    for row in sweep[keys].drop_duplicates("job").itertuples(index=False):
        if collected:
            job = ("job", "==", int(row.job))
            table = read_snapshots(directory, filters=at_times(times, job) if times is not None else [job])
            table = table.drop(columns="job").astype({"theta": "float64", "w": "float64"})
        elif (directory / str(row.job) / "synapses.parquet").exists():
            table = read_parquet(directory / str(row.job) / "synapses.parquet",
                                    filters=at_times(times) if times is not None else None)  # fmt: skip
        else:
            continue
        for key, value in zip(keys, row):
            table[key] = value
        frames.append(table)
    return pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(columns=[*keys, "t_s", "pre", "post", "k", "theta", "w"])


def full_bins(sweep: pd.DataFrame) -> pd.DataFrame:
    """`sweep` without each job's last bin where that bin is shorter than the job's others (a
    duration that is not a multiple of metrics_bin: 13 h in 250 s bins ends with 50 s, 1 h with
    100 s). A count over it is not comparable with a full bin's (a 50 s bin holds a fifth of
    the reaches). Pass each job's rows from its first bin on: the bin lengths are the gaps
    between bin ends, from 0."""
    ends = sweep[["job", "t_s"]].drop_duplicates().sort_values(["job", "t_s"])
    length = ends.t_s - ends.groupby("job").t_s.shift(fill_value=0.0)
    short = (length < length.groupby(ends.job).transform("max") - 1e-9) & (
        ends.t_s == ends.groupby("job").t_s.transform("max"))
    partial = pd.MultiIndex.from_frame(ends[short])
    return sweep[~pd.MultiIndex.from_frame(sweep[["job", "t_s"]]).isin(partial)]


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
