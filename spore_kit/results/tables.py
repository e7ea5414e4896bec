"""Reading a collected sweep: its metrics table and its synapse snapshots, by condition.

A condition is one combination of the swept values other than the seed: curves are averaged
over the seeds of a condition. Older or uncollected directories are read from the job
directories instead. Where a rule's w is Eq. 8 of theta (SPORE, static), the snapshots hold
theta only and `read_snapshots` derives w (numpy only: reading needs no Brian2).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq

from spore_kit.errors import ResultsError
from spore_kit.results.files import SNAPSHOTS, SWEEP, SYNAPSES, job_config, read_parquet
from spore_kit.rules.theta_to_w import weights
from spore_kit.runtime.tables import at_times

__all__ = ["load_sweep", "conditions", "condition_label", "snapshot_times", "spread_times", "weights_of_theta",
           "read_snapshots", "load_synapses", "full_bins"]

_NOT_SWEPT = ("job", "t_s", "metric", "value", "seed", "task")


def load_sweep(directory: str | Path) -> pd.DataFrame:
    """The tidy table `spore-kit-collect` wrote: job, t_s, metric, value, swept values, task.

    Raises:
        FileNotFoundError: naming the absolute path and what makes the table.
        ResultsError: the table is not readable.
    """
    path = Path(directory) / SWEEP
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


def snapshot_times(directory: str | Path, job: int | str) -> list[float]:
    """The sorted times (s) of the job's synapse snapshots that the directory holds (none for
    a job without synapses: an agent policy's)."""
    directory = Path(directory)
    if (directory / SNAPSHOTS).exists():
        table = read_parquet(directory / SNAPSHOTS, columns=["t_s"], filters=[("job", "==", int(job))])
    elif (directory / str(job) / SYNAPSES).exists():
        table = read_parquet(directory / str(job) / SYNAPSES, columns=["t_s"])
    else:
        return []
    return sorted(table.t_s.unique())


def spread_times(times, most: int = 4) -> list[float]:
    """Up to `most` of the sorted distinct `times`, evenly spread from the first to the last."""
    times = np.sort(np.unique(times))
    return list(times[np.unique(np.linspace(0, len(times) - 1, min(most, len(times))).round().astype(int))])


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
        elif (directory / str(row.job) / SYNAPSES).exists():
            table = read_parquet(directory / str(row.job) / SYNAPSES,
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
