"""Table-writing time of a long run: part files (the saving in use) against rewriting the whole
synapse table at every bin (the layout before), on this machine's file system.

It writes what a run of the given length writes at its bin ends, with the real writers
(`tables.PartedTable`, `tables.write_table`): the metrics table so far and the new synapse
snapshot (23 040 synapses for reaching: 288 x 8 pairs x 10), and prints the total seconds.

    python benchmarks/tables.py                    # 5 h of reaching, 250 s bins
    python benchmarks/tables.py --hours 13 --synapses 512
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np
import pandas as pd

from spore_kit.runtime.tables import PartedTable, write_table

METRICS_PER_BIN = 14  # rows of metrics.parquet per bin (reaching, with the rule's diagnostics)


def snapshot(t_s: float, n: int, rng: np.random.Generator) -> pd.DataFrame:
    """One snapshot's rows, with the column types a run writes."""
    theta = rng.normal(0.8, 0.6, n)
    return pd.DataFrame({"t_s": t_s, "pre": np.arange(n) // 80, "post": np.arange(n) // 10 % 8, "k": np.arange(n) % 10,
                         "theta": theta, "w": np.where(theta >= 0, np.exp(theta - 3), 0.0)})  # fmt: skip


def write_run(directory: Path, bins: int, bin_s: float, n: int, parted: bool) -> float:
    """Seconds spent writing the tables of `bins` bin ends (data made outside the timing)."""
    rng = np.random.default_rng(0)
    snapshots, metrics, spent = [snapshot(0.0, n, rng)], [], 0.0
    parts = PartedTable(directory / "synapses.parquet")
    parts.keep(below=0)
    saved = 0
    for b in range(1, bins + 1):
        snapshots.append(snapshot(b * bin_s, n, rng))
        metrics += [(b * bin_s, f"m{i}", float(i)) for i in range(METRICS_PER_BIN)]
        table = pd.DataFrame(metrics, columns=["t_s", "metric", "value"])
        new = pd.concat(snapshots[saved:], ignore_index=True)
        whole = None if parted else pd.concat(snapshots, ignore_index=True)
        start = time.perf_counter()
        write_table(table, directory / "metrics.parquet")
        if parted:
            parts.append(new, saved)
        else:
            write_table(whole, directory / "whole.parquet")
        spent += time.perf_counter() - start
        saved = len(snapshots)
    return spent


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--hours", type=float, default=5.0)
    parser.add_argument("--bin", type=float, default=250.0, help="s per metrics bin (= snapshot interval)")
    parser.add_argument("--synapses", type=int, default=23040)
    args = parser.parse_args()
    bins = int(round(args.hours * 3600 / args.bin))
    with tempfile.TemporaryDirectory() as tmp:
        parted = write_run(Path(tmp) / "parted", bins, args.bin, args.synapses, parted=True)
        whole = write_run(Path(tmp) / "whole", bins, args.bin, args.synapses, parted=False)
    print(f"{args.hours:g} h, {bins} bins of {args.bin:g} s, {args.synapses} synapses per snapshot:")
    print(f"  part files (in use):      {parted:7.2f} s of table writing")
    print(f"  whole table at every bin: {whole:7.2f} s  ({whole / parted:.0f}x)")


if __name__ == "__main__":
    main()
