"""Real-time factor of `spore-kit` measured from outside: the wall time of a long run minus
that of a 1 s run of the same configuration (start-up, build and tables cancel), warm caches;
and, beside it, the closed loop's own (`timing.json`: the simulation without start-up and build).

    python benchmarks/from_outside.py "task=gym" "task=reaching seed=3" --seconds 300
    python benchmarks/from_outside.py "task=reaching seed=3" "task=lane_following seed=3" "task=gym" \
        --seconds 900 --out results/performance/from_outside.md      # the table the performance page shows

Each configuration first runs once for 1 s to fill the compile cache; then the 1 s and the
long run are timed `--repeats` times each, and the best of each is used. Run it with
nothing else on the machine: a second job halves the numbers.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import shlex
import subprocess
import sys
import tempfile
import time


def wall_s(overrides: list[str], seconds: float) -> tuple[float, float]:
    """Wall time of one `spore-kit` run of `seconds` simulated seconds, and the real-time factor
    of its closed loop (timing.json); its output thrown away."""
    with tempfile.TemporaryDirectory() as out:
        command = [sys.executable, "-P", "-m", "spore_kit.cli.main", *overrides, f"duration={seconds:g}",
                   f"metrics_bin={seconds:g}", f"snapshot_every={seconds:g}", "progress=false", f"hydra.run.dir={out}"]  # fmt: skip
        start = time.perf_counter()
        done = subprocess.run(command, capture_output=True, text=True)
        wall = time.perf_counter() - start
        if done.returncode != 0:
            raise RuntimeError(f"{' '.join(overrides)} failed:\n{done.stderr[-3000:]}")
        with open(f"{out}/timing.json") as f:
            return wall, json.load(f)["rtf"]


def machine() -> str:
    """The machine a figure was measured on: CPU model, cores, and the compile target."""
    from spore_kit.runtime import backend
    from spore_kit.runtime.machine import target

    model = next((line.split(":", 1)[1].strip() for line in open("/proc/cpuinfo") if line.startswith("model name")),
                 platform.processor()) if os.path.exists("/proc/cpuinfo") else platform.processor()  # fmt: skip
    return f"{model}, {os.cpu_count()} cores, compile target {target(backend._compiler() or 'c++', ('-march=native',))}"


def write_table(path: str | None, lines: list[str]) -> None:
    """Write a benchmark's table (`lines`, a newline after each) into `path`, its folder made;
    nothing without a path (no `--out`)."""
    if path:
        os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
        with open(path, "w") as f:
            f.write("\n".join([*lines, ""]))


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("configs", nargs="+", help="overrides of one configuration, quoted together")
    ap.add_argument("--seconds", type=float, default=300.0, help="simulated seconds of the long run")
    ap.add_argument("--repeats", type=int, default=2)
    ap.add_argument("--out", help="also write the figures as a Markdown table into this file")
    args = ap.parse_args(argv)
    rows = []
    for config in args.configs:
        overrides = shlex.split(config)
        wall_s(overrides, 1.0)  # compile into the cache
        short = min(wall_s(overrides, 1.0)[0] for _ in range(args.repeats))
        runs = [wall_s(overrides, args.seconds) for _ in range(args.repeats)]
        long, loop = min(wall for wall, _ in runs), max(rtf for _, rtf in runs)
        rtf = (args.seconds - 1.0) / (long - short)
        print(f"{config}: {args.seconds:g} s run {long:.1f} s, 1 s run {short:.1f} s wall -> {rtf:.1f}x real time "
              f"(the closed loop alone: {loop:.1f}x)")
        rows.append(f"| `{config}` | {rtf:.1f}x | {loop:.1f}x |")
    if args.out:
        write_table(args.out, [f"Measured on {machine()}, nothing else running: a {args.seconds:g} s run minus a 1 s "
                               f"run, best of {args.repeats}, warm caches (`python benchmarks/from_outside.py ... "
                               f"--seconds {args.seconds:g}`).", "",
                               "| spore-kit with | from outside | the closed loop alone (`timing.json`) |",
                               "|---|---|---|", *rows])  # fmt: skip


if __name__ == "__main__":
    main()
