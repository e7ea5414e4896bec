"""The names of a sweep's files and their readers: a job directory's `metrics.parquet`,
`synapses.parquet` and `.hydra/` records, and a collected sweep's `sweep.parquet`,
`snapshots.parquet` and `jobs.yaml`, and the declaration of the task a job ran. A file that is not
readable is refused naming it."""

from __future__ import annotations

import copy
import dataclasses
import functools
import json
from pathlib import Path

import pandas as pd
import pyarrow as pa
import yaml

from spore_kit.errors import ResultsError

__all__ = ["SWEEP", "SNAPSHOTS", "JOBS", "METRICS", "SYNAPSES", "TASK", "TaskDeclaration", "read_parquet",
           "read_yaml", "job_config", "job_choices", "hydra_choices", "recorded_task"]

SWEEP, SNAPSHOTS, JOBS = "sweep.parquet", "snapshots.parquet", "jobs.yaml"  # a collected sweep
METRICS, SYNAPSES, TASK = "metrics.parquet", "synapses.parquet", "task.json"  # a job directory (what a run writes)


@dataclasses.dataclass(frozen=True)
class TaskDeclaration:
    """What a task declares for its results' readers (`TaskConfig.declaration`): the metric its
    curves show, its per-episode metrics with their count metrics, and its criterion."""

    performance: str
    per_episode: dict[str, str]
    criterion: tuple[float, float] | None

    @classmethod
    def of(cls, data: dict) -> "TaskDeclaration":
        """From its plain data (a `task.json`, a `jobs.yaml` entry's `task`)."""
        criterion = data.get("criterion")
        return cls(str(data["performance"]), dict(data.get("per_episode") or {}),
                   tuple(float(v) for v in criterion) if criterion is not None else None)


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


def recorded_task(directory: str | Path, job: int | str) -> TaskDeclaration | None:
    """The task declaration job `job` of the sweep in `directory` recorded (`jobs.yaml`, or its
    `task.json`); None for a job run before runs recorded it."""
    entry = _collected_job(Path(directory), job)
    if entry is not None:
        return TaskDeclaration.of(entry["task"]) if "task" in entry else None
    path = Path(directory) / str(job) / TASK
    if not path.exists():
        return None
    try:
        return TaskDeclaration.of(json.loads(path.read_text()))
    except (ValueError, KeyError, TypeError) as err:
        raise ResultsError(f"{path.resolve()}: not a task declaration ({type(err).__name__}: {err})") from None
