"""Collecting a multirun: every job's metrics joined into one tidy table, beside a few synapse
snapshots and each job's config, the three files that are the whole sweep (`files`).

Each job directory of a Hydra multirun (`DIR/<n>/`) holds `metrics.parquet` and `.hydra/`;
the swept values (the job's overrides) and the task become columns of `sweep.parquet` next
to `job`, `t_s`, `metric`, `value`. Jobs that failed, were killed or are unfinished (no done
marker), have no metrics, or are missing from the numbering are returned as problems; they are
never dropped silently (the bins a killed job wrote are kept). `snapshots.parquet` holds the
jobs' synapse snapshots at a few times (theta and w as float32, theta only where w is Eq. 8 of
it) and `jobs.yaml` each job's composed config and group choices. Several sweep directories
are joined into one (jobs numbered on); one may be a folder collected before, whose job
directories are gone.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import yaml
from hydra.core.override_parser.overrides_parser import OverridesParser

from spore_kit.results import markers
from spore_kit.results.files import JOBS, METRICS, SNAPSHOTS, SWEEP, SYNAPSES, TASK, hydra_choices, read_parquet, read_yaml
from spore_kit.results.tables import load_sweep, read_snapshots, spread_times, weights_of_theta
from spore_kit.runtime.tables import at_times, write_table, write_text

__all__ = ["collect", "collect_into", "expected_jobs", "swept", "joined_conditions", "shared_parts"]


def swept(job: Path) -> dict[str, object]:
    """The job's command-line overrides as {key: value}, typed as Hydra reads them (`1e-05`
    is a float, which YAML 1.1 would leave a string), plus the task and policy it ran (an
    experiment preset may choose them: `policy=random` is how a reference is found)."""
    overrides = read_yaml(job / ".hydra" / "overrides.yaml") or []
    values: dict[str, object] = {o.key_or_group: o.value() for o in OverridesParser.create().parse_overrides(overrides)
                                 if o.key_or_group not in markers.HOW_NOT_WHAT}  # resume=true makes no other job
    choices = hydra_choices(job)
    for group in ("task", "policy"):
        if choices.get(group) is not None:
            values.setdefault(group, choices[group])
    return values


def expected_jobs(directory: Path) -> int:
    """How many jobs the sweep recorded in `multirun.yaml` expands to (0 if it is absent): its
    config's `hydra.sweeper.params` (an experiment preset's sweep), then its command line's."""
    from hydra._internal.core_plugins.basic_sweeper import BasicSweeper

    record = directory / "multirun.yaml"
    if not record.exists():
        return 0
    hydra = read_yaml(record)["hydra"]
    params = (hydra.get("sweeper") or {}).get("params") or {}
    overrides = [f"{key}={value}" for key, value in params.items()] + (hydra["overrides"]["task"] or [])
    batches = BasicSweeper.split_arguments(OverridesParser.create().parse_overrides(overrides), None)
    return sum(len(batch) for batch in batches)


def collect(directory: str | Path) -> tuple[pd.DataFrame, list[str]]:
    """(the joined table, the jobs that have no metrics, as "job: reason" lines)."""
    directory = Path(directory)
    job_dirs = sorted((p for p in directory.iterdir() if p.is_dir() and p.name.isdigit()), key=lambda p: int(p.name))
    expected = max(expected_jobs(directory), len(job_dirs) and int(job_dirs[-1].name) + 1)
    problems = [f"{n}: no job directory" for n in range(expected) if not (directory / str(n)).is_dir()]
    frames = []
    for job in job_dirs:
        metrics = job / METRICS
        if not (job / ".hydra" / "overrides.yaml").exists():
            problems.append(f"{job.name}: no .hydra/overrides.yaml")
            continue
        why = markers.status(job)
        if why is not None:
            problems.append(f"{job.name}: {why}")
        if not metrics.exists():
            if why is None:
                problems.append(f"{job.name}: no metrics.parquet")
            continue
        table = read_parquet(metrics)
        for key, value in swept(job).items():
            table[key] = value
        table.insert(0, "job", int(job.name))
        frames.append(table)
    joined = pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(columns=["job", "t_s", "metric", "value"])
    return joined, sorted(problems, key=lambda line: int(line.split(":")[0]))


def snapshots(directory: Path, jobs: list[int], times: list[float] | None = None) -> pd.DataFrame:
    """The jobs' synapse snapshots at `times` (None: up to 4 of the first job's, spread; []:
    none), one table with a `job` column; theta and w as float32 (the figures need no more)."""
    frames = []
    for job in jobs if times != [] else ():  # [] (--snapshots none): no snapshots kept
        path = directory / str(job) / SYNAPSES
        if not path.exists():
            continue
        if times is None:
            times = spread_times(read_parquet(path, columns=["t_s"]).t_s)
        table = read_parquet(path, filters=at_times(times))
        table.insert(0, "job", job)
        frames.append(table.astype({"theta": "float32", "w": "float32"}))
    return pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(columns=["job", "t_s", "pre", "post", "k", "theta", "w"])


def _theta_only(shots: pd.DataFrame, records: dict[int, dict]) -> pd.DataFrame:
    """`shots` without w where every job's w is Eq. 8 of its theta to float32's precision
    (SPORE, static: `tables.read_snapshots` derives it again), halving the file; as it is
    otherwise (R-STDP's w is its own)."""
    for job, rows in shots.groupby("job"):
        derived = weights_of_theta(rows, records[int(job)]["config"])  # float64, from the stored theta
        if derived is None or not np.allclose(rows.w, derived, rtol=1e-6, atol=1e-12):
            return shots
    return shots.drop(columns="w")


def job_records(directory: Path, jobs: list[int]) -> dict[int, dict]:
    """{job: {config, choices[, task][, timing]}} from each job's `.hydra/`, `task.json` and
    `timing.json` (what `jobs.yaml` holds; task: its declaration; timing: the run's build and run
    wall times, s)."""
    records = {}
    for job in jobs:
        hydra = directory / str(job) / ".hydra"
        records[job] = {"config": read_yaml(hydra / "config.yaml"),
                        "choices": hydra_choices(directory / str(job))}  # fmt: skip
        task = directory / str(job) / TASK
        if task.exists():
            records[job]["task"] = json.loads(task.read_text())
        timing = directory / str(job) / "timing.json"
        if timing.exists():
            records[job]["timing"] = {k: float(v) for k, v in json.loads(timing.read_text()).items()}
    return records


ALIASED_CHARS = 80  # a part of a job record repeated in another is written once if at least this long


def shared_parts(records: dict[int, dict]) -> dict[int, dict]:
    """`records` with each mapping that recurs across them (a group's config, the choices) one
    object, which YAML writes once (an anchor) and refers to after (an alias): a sweep's jobs
    differ in a few run values, so `jobs.yaml` shrinks ~4x, and reads back equal."""
    seen: dict[str, dict] = {}

    def share(value):
        if not isinstance(value, dict):
            return value
        value = {k: share(v) for k, v in value.items()}
        key = json.dumps(value, default=repr)
        return seen.setdefault(key, value) if len(key) >= ALIASED_CHARS else value

    return {job: {part: share(v) for part, v in record.items()} for job, record in records.items()}


def _collected(directory: Path, times: list[float] | None) -> tuple[pd.DataFrame, pd.DataFrame, dict, list[str]]:
    """A folder `collect_into` wrote (no job directories): its table, its snapshots at `times`
    (all if None), its job records and the requested times it lacks, as problem lines."""
    table = load_sweep(directory)
    shot = (read_snapshots(directory, filters=at_times(times) if times is not None else None) if times != []
            else snapshots(directory, [], []))  # fmt: skip
    records = read_yaml(directory / JOBS) or {}
    missing = sorted(set(times or []) - set(shot.t_s))
    problems = [f"{job}: no snapshot at {missing} s in the collected folder" for job in records] if missing else []
    return table, shot, {int(job): record for job, record in records.items()}, problems


def _is_collected(directory: Path) -> bool:
    return (directory / SWEEP).exists() and (directory / JOBS).exists() and not any(
        p.is_dir() and p.name.isdigit() for p in directory.iterdir())


def joined_conditions(table: pd.DataFrame, records: dict[int, dict]) -> pd.DataFrame:
    """Joined sweeps' swept columns as conditions: a top-level run key that one sweep set and
    another left alone takes the job's composed value (then a value common to all jobs splits
    none: `tables.conditions`), and a key that makes no other job (`progress`) goes."""
    for column in [c for c in table.columns if c not in ("job", "t_s", "metric", "value", "task", "policy")]:
        if column in markers.HOW_NOT_WHAT:
            table = table.drop(columns=column)
        elif "." not in column and table[column].isna().any():
            composed = table["job"].map(lambda job: records[int(job)]["config"].get(column))
            table[column] = table[column].where(table[column].notna(), composed)
    return table


def collect_into(directories, times: list[float] | None = None, into: str | Path | None = None) -> list[str]:
    """Write `sweep.parquet`, `snapshots.parquet` (at `times`) and `jobs.yaml` of one sweep
    directory, or of several joined (jobs numbered on: the second sweep's job 0 follows the
    first's last), into `into` (default: the one directory; elsewhere with a copy of each
    `multirun.yaml`); print a summary and the problems; return the problems. A directory may
    also be a folder this wrote before (e.g. in `results/`, its job directories gone): its
    tables join as they are."""
    directories = [Path(directories)] if isinstance(directories, (str, Path)) else [Path(d) for d in directories]
    if into is None and len(directories) > 1:
        raise ValueError("several sweep directories are joined into one output directory: give `into`")
    out = Path(into) if into is not None else directories[0]
    tables, shots, records, problems, copies, rewritten, offset = [], [], {}, [], [], set(), 0
    for directory in directories:
        if _is_collected(directory):
            rewritten.add(directory.resolve())
            table, shot, recs, bad = _collected(directory, times)
            jobs = sorted(recs)
            copies += [p.read_text() for p in sorted(directory.glob("multirun*.yaml"))]
        else:
            table, bad = collect(directory)
            jobs = sorted(int(j) for j in table["job"].unique())
            shot, recs = snapshots(directory, jobs, times), job_records(directory, jobs)
            if out != directory and (directory / "multirun.yaml").exists():
                copies.append((directory / "multirun.yaml").read_text())
        table["job"] += offset
        shot["job"] += offset
        records.update({job + offset: record for job, record in recs.items()})
        tables.append(table)
        shots.append(shot)
        problems += [f"{int(line.split(':')[0]) + offset}:{line.split(':', 1)[1]} ({directory})" for line in bad]
        offset += max(expected_jobs(directory), max(jobs, default=-1) + 1)
    table = pd.concat(tables, ignore_index=True)
    if len(directories) > 1:
        table = joined_conditions(table, records)
    path = write_table(table, out / SWEEP, compact=True)
    write_table(_theta_only(pd.concat(shots, ignore_index=True), records), out / SNAPSHOTS, compact=True)
    write_text(out / JOBS, yaml.safe_dump(shared_parts(records), sort_keys=False))
    if copies:  # each joined sweep's multirun.yaml, numbered when there are several
        if out.resolve() in rewritten:  # a collected folder joined into itself: its copies renumbered
            for old in out.glob("multirun*.yaml"):
                old.unlink()
        for n, text in enumerate(copies):
            write_text(out / ("multirun.yaml" if len(copies) == 1 else f"multirun-{n}.yaml"), text)
    print(f"spore-kit-collect: {len(records)} jobs, {len(table)} rows -> {path} (+ {SNAPSHOTS}, {JOBS})")
    for line in problems:
        print(f"spore-kit-collect: job {line}", file=sys.stderr)
    return problems
