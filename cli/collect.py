"""`spore-kit-collect DIR`: join every job's metrics of a multirun into one tidy table.

Each job directory of a Hydra multirun (`DIR/<n>/`) holds `metrics.parquet` and `.hydra/`;
the swept values (the job's overrides) and the task become columns of `DIR/sweep.parquet`
next to `job`, `t_s`, `metric`, `value`. Jobs that failed, were killed or are unfinished
(no done marker), have no metrics, or are missing from the numbering are listed and the
exit status is 1; they are never dropped silently (the bins a killed job wrote are kept).
It also runs by itself at the end of every multirun (`spore_kit_cli.callbacks`).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import pandas as pd
import yaml

from spore_kit.sweeps import job_choices
from spore_kit.tables import write_table
from spore_kit_cli import jobs

__all__ = ["collect", "collect_into", "main"]


def _swept(job: Path) -> dict[str, object]:
    """The job's command-line overrides as {key: value}, plus the task it ran."""
    overrides = yaml.safe_load((job / ".hydra" / "overrides.yaml").read_text()) or []
    values: dict[str, object] = {}
    for item in overrides:
        key, _, value = str(item).partition("=")
        values[key.lstrip("+~")] = yaml.safe_load(value)
    values.setdefault("task", job_choices(job.parent, job.name).get("task"))
    return values


def _expected_jobs(directory: Path) -> int:
    """How many jobs the sweep recorded in `multirun.yaml` expands to (0 if it is absent)."""
    from hydra._internal.core_plugins.basic_sweeper import BasicSweeper
    from hydra.core.override_parser.overrides_parser import OverridesParser

    record = directory / "multirun.yaml"
    if not record.exists():
        return 0
    overrides = yaml.safe_load(record.read_text())["hydra"]["overrides"]["task"] or []
    batches = BasicSweeper.split_arguments(OverridesParser.create().parse_overrides(overrides), None)
    return sum(len(batch) for batch in batches)


def collect(directory: str | Path) -> tuple[pd.DataFrame, list[str]]:
    """(the joined table, the jobs that have no metrics, as "job: reason" lines)."""
    directory = Path(directory)
    job_dirs = sorted((p for p in directory.iterdir() if p.is_dir() and p.name.isdigit()), key=lambda p: int(p.name))
    expected = max(_expected_jobs(directory), len(job_dirs) and int(job_dirs[-1].name) + 1)
    problems = [f"{n}: no job directory" for n in range(expected) if not (directory / str(n)).is_dir()]
    frames = []
    for job in job_dirs:
        metrics = job / "metrics.parquet"
        if not (job / ".hydra" / "overrides.yaml").exists():
            problems.append(f"{job.name}: no .hydra/overrides.yaml")
            continue
        why = jobs.status(job)
        if why is not None:
            problems.append(f"{job.name}: {why}")
        if not metrics.exists():
            if why is None:
                problems.append(f"{job.name}: no metrics.parquet")
            continue
        table = pd.read_parquet(metrics)
        for key, value in _swept(job).items():
            table[key] = value
        table.insert(0, "job", int(job.name))
        frames.append(table)
    joined = pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(columns=["job", "t_s", "metric", "value"])
    return joined, sorted(problems, key=lambda line: int(line.split(":")[0]))


def collect_into(directory: str | Path) -> list[str]:
    """Write `directory/sweep.parquet`, print a summary and the problems; return the problems."""
    table, problems = collect(directory)
    path = write_table(table, Path(directory) / "sweep.parquet")
    print(f"spore-kit-collect: {table['job'].nunique()} jobs, {len(table)} rows -> {path}")
    for line in problems:
        print(f"spore-kit-collect: job {line}", file=sys.stderr)
    return problems


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="spore-kit-collect", description=__doc__.splitlines()[0])
    ap.add_argument("directory", help="a multirun directory (multirun/<date>/<time>)")
    args = ap.parse_args(argv)
    return 1 if collect_into(args.directory) else 0


if __name__ == "__main__":
    sys.exit(main())
