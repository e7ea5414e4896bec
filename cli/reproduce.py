"""`spore-kit-reproduce RESULTS`: the paper's figures and side-by-side table from collected sweeps.

RESULTS holds one folder per arm (`as_stated/`, `baseline/`: a variant of the rule, each
with the sweeps `reaching/`, `lane_following/`, ...) and the reference `random/` all arms
share (`spore-kit-collect` output: sweep.parquet, snapshots.parquet, jobs.yaml). Every sweep
but the reference gets `spore-kit-report`'s figures with the random policy's level drawn in;
`RESULTS/comparison.md` sets each number of Kaiser et al. 2019 beside each arm's
(`spore_kit.reproduction`). Nothing is simulated: this redraws from the tables.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from spore_kit.reproduction import ARMS, arms, compare, markdown, overview, sweeps_in
from spore_kit_cli.report import report

__all__ = ["reproduce", "main"]

REFERENCE = "random"


def reproduce(results: str | Path) -> list[Path]:
    """Draw every arm's sweeps' figures in `results` and write `comparison.md`; return the files."""
    results = Path(results)
    reference = results / REFERENCE
    written = []
    for shared in sweeps_in(results):
        written += report(shared)  # the reference's own figures and performance table
    tables = {}
    for arm in arms(results):
        for sweep in sweeps_in(arm):
            written += report(sweep, reference if reference.is_dir() else None)
        tables[arm.name] = compare(arm, shared=results)
    sections = [f"## `{name}/`: {ARMS.get(name, name)}\n\n{markdown(table)}" for name, table in tables.items()]
    glance = overview(tables) if tables else ""
    print(glance, end="")
    (results / "comparison.md").write_text(
        "# Kaiser et al. 2019 beside spore-kit\n\nWritten by `spore-kit-reproduce " + results.name + "` from the "
        "collected sweeps in this folder, one table per arm (the reference `" + REFERENCE + "/` is shared); the "
        "commands that ran them are in `reproduce.md`. A seed-paired p is the exact one-sided Wilcoxon signed-rank "
        "p that a row exceeds the row its target compares it with, seed n against seed n (seed n's random policy is "
        "seed n's initial network, frozen; annealing on and off start from the same network).\n\n## The targets at a glance\n\n" + glance + "\n"
        + "\n".join(sections))
    return written + [results / "comparison.md"]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="spore-kit-reproduce", description=__doc__.splitlines()[0])
    ap.add_argument("results", help="a folder of collected sweeps, e.g. results/kaiser2019")
    args = ap.parse_args(argv)
    if not Path(args.results).is_dir():
        ap.error(f"results={args.results}: no such folder")
    for path in reproduce(args.results):
        print(f"spore-kit-reproduce: {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
