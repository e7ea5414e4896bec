"""`spore-kit-collect DIR`: join every job's metrics of a multirun into one tidy table.

Each job directory of a Hydra multirun (`DIR/<n>/`) holds `metrics.parquet` and `.hydra/`;
the swept values (the job's overrides) and the task become columns of `DIR/sweep.parquet`
next to `job`, `t_s`, `metric`, `value`. Jobs without metrics (failed, killed, unfinished,
or missing from the numbering) are listed, and the exit status is 1, never dropped silently.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import pandas as pd
import yaml

from spore_kit.tables import write_table

__all__ = ["collect", "main"]


def _swept(job: Path) -> dict[str, object]:
    """The job's command-line overrides as {key: value}, plus the task it ran."""
    overrides = yaml.safe_load((job / ".hydra" / "overrides.yaml").read_text()) or []
    values: dict[str, object] = {}
    for item in overrides:
        key, _, value = str(item).partition("=")
        values[key.lstrip("+~")] = yaml.safe_load(value)
    hydra = yaml.safe_load((job / ".hydra" / "hydra.yaml").read_text())
    values.setdefault("task", hydra["hydra"]["runtime"]["choices"].get("task"))
    return values


def collect(directory: str | Path) -> tuple[pd.DataFrame, list[str]]:
    """(the joined table, the jobs that have no metrics, as "job: reason" lines)."""
    directory = Path(directory)
    jobs = sorted((p for p in directory.iterdir() if p.is_dir() and p.name.isdigit()), key=lambda p: int(p.name))
    problems = [f"{n}: no job directory" for n in range(len(jobs) and int(jobs[-1].name) + 1)
                if not (directory / str(n)).is_dir()]  # fmt: skip
    frames = []
    for job in jobs:
        metrics = job / "metrics.parquet"
        if not (job / ".hydra" / "overrides.yaml").exists():
            problems.append(f"{job.name}: no .hydra/overrides.yaml")
            continue
        if not metrics.exists():
            problems.append(f"{job.name}: no metrics.parquet (failed or unfinished)")
            continue
        table = pd.read_parquet(metrics)
        for key, value in _swept(job).items():
            table[key] = value
        table.insert(0, "job", int(job.name))
        frames.append(table)
    joined = pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(columns=["job", "t_s", "metric", "value"])
    return joined, sorted(problems, key=lambda line: int(line.split(":")[0]))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="spore-kit-collect", description=__doc__.splitlines()[0])
    ap.add_argument("directory", help="a multirun directory (multirun/<date>/<time>)")
    args = ap.parse_args(argv)
    table, problems = collect(args.directory)
    path = write_table(table, Path(args.directory) / "sweep.parquet")
    print(f"spore-kit-collect: {table['job'].nunique()} jobs, {len(table)} rows -> {path}")
    for line in problems:
        print(f"spore-kit-collect: missing job {line}", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
