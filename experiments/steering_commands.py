"""What does the steering decoder make of balanced motor activity? The decoder alone, no task.

Both populations (N/2 motor neurons each) fire as Poisson processes at the same rate f, so a
policy that knows nothing of the lane has r at its centre; the share of control steps at each
command is what the car does with it. `mode=difference` compares a_L - a_R (Hz) with the
paper's boundaries (+-2.5, +-10 Hz): the low-passed activities of 4 neurons at tens of Hz
spread by far more than 10 Hz, so almost every step is a full turn, and a policy steers by
biasing a coin between hard left and hard right. `mode=ratio` divides by a_L + a_R (the
paper's formula), whose spread shrinks as the rates grow.

    python experiments/steering_commands.py --out results/lane_decoder/steering_commands

writes `commands.parquet` (mode, rate_hz, command_deg, share) and `summary.md` into --out.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd

from spore_kit.decoders.steering import Steering
from spore_kit.runtime.tables import write_table, write_text


def command_shares(mode: str, rate_hz: float, n_motor: int, steps: int, dt_s: float, intervals: int,
                   rng: np.random.Generator) -> dict[float, float]:
    """The share of control intervals (after 1 s of warm-up) at each command, Poisson motors at `rate_hz`."""
    cfg = Steering(mode=mode)
    decoder = cfg.build(n_motor, dt_s, steps)
    warm = round(1.0 / (steps * dt_s))
    commands = [float(decoder.decode(rng.random((steps, n_motor)) < rate_hz * dt_s)[0]) for _ in range(warm + intervals)]
    kept = np.array(commands[warm:])
    return {c: float(np.mean(kept == c)) for c in cfg.commands_deg}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--rates", default="20,45,100,150", help="Hz per motor neuron (comma-separated)")
    ap.add_argument("--n-motor", type=int, default=8, help="the lane network's motor neurons")
    ap.add_argument("--control-ms", type=float, default=10.0, help="the loop's control_dt")
    ap.add_argument("--intervals", type=int, default=20000)
    args = ap.parse_args(argv)
    rng = np.random.default_rng(0)
    steps = round(args.control_ms)  # 1 ms network steps
    rows = [{"mode": mode, "rate_hz": float(rate), "command_deg": c, "share": share}
            for mode in ("difference", "ratio") for rate in args.rates.split(",")
            for c, share in command_shares(mode, float(rate), args.n_motor, steps, 1e-3, args.intervals, rng).items()]  # fmt: skip
    table = pd.DataFrame(rows)
    write_table(table, args.out / "commands.parquet")
    wide = table.pivot_table(index=["mode", "rate_hz"], columns="command_deg", values="share")
    lines = [f"# Steering commands under balanced Poisson motor firing ({args.n_motor} motor neurons, "
             f"{args.intervals} control steps of {args.control_ms:g} ms per row)", "",
             "Share of control steps at each command (deg, + left); both populations at the rate. Written by "
             "`python experiments/steering_commands.py`.", "",
             "| mode | Hz per neuron | " + " | ".join(f"{c:+g}" for c in wide.columns) + " |",
             "|---|---|" + "---|" * len(wide.columns)]  # fmt: skip
    for (mode, rate), row in wide.iterrows():
        lines.append(f"| {mode} | {rate:g} | " + " | ".join(f"{v:.2f}" for v in row) + " |")
    write_text(args.out / "summary.md", "\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
