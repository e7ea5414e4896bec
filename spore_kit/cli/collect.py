"""`spore-kit-collect DIR [DIR ...]`: join every job's metrics of a multirun into one tidy table.

Each job directory of a Hydra multirun (`DIR/<n>/`) holds `metrics.parquet` and `.hydra/`;
the swept values (the job's overrides) and the task become columns of `DIR/sweep.parquet`
next to `job`, `t_s`, `metric`, `value`. Jobs that failed, were killed or are unfinished
(no done marker), have no metrics, or are missing from the numbering are listed and the
exit status is 1; they are never dropped silently (the bins a killed job wrote are kept).
It also runs by itself at the end of every multirun (`spore_kit.cli.callbacks`).

Beside it (or in `--into OUT`), `snapshots.parquet` holds every job's synapse snapshots at a few times
(`--snapshots`, default: up to 4 spread from the first to the last, `none` for none; theta and w
as float32, theta only where w is Eq. 8 of it)
and `jobs.yaml` each job's composed config and group choices: the three files are the
whole sweep for `spore-kit-report` and the notebooks, small enough to keep in `results/`.
Several sweep directories with `--into OUT` are joined into one (e.g. seeds run later); one of
them may be a folder collected before, whose job directories are gone (`results/...`).
"""

from __future__ import annotations

import argparse
import sys

from spore_kit.cli.refuse import refusing
from spore_kit.results.collect import collect_into

__all__ = ["main"]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="spore-kit-collect", description=__doc__.splitlines()[0])
    ap.add_argument("directory", nargs="+", help="a multirun directory (multirun/<date>/<time>); several: "
                                                  "joined (with --into)")
    ap.add_argument("--snapshots", metavar="T1,T2,...", type=_times,
                    help="snapshot times (s) to keep in snapshots.parquet (default: up to 4, first to last; "
                         "none: no snapshots, e.g. for frozen policies)")
    ap.add_argument("--into", metavar="OUT", help="write the collected files into OUT (e.g. results/...) instead")
    args = ap.parse_args(argv)
    if len(args.directory) > 1 and args.into is None:
        ap.error("several sweep directories are joined into one: give --into OUT")
    return refusing(ap.prog, lambda: 1 if collect_into(args.directory, args.snapshots, args.into) else 0)


def _times(text: str) -> list[float]:
    if text == "none":
        return []
    try:
        return [float(t) for t in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"--snapshots={text!r}: must be times in s, comma-separated") from None


if __name__ == "__main__":
    sys.exit(main())
