"""What does lane following's reward pay for? Open-loop drivers on the real task, no network.

Each driver picks one of the decoder's steering commands every control step from the ground
truth (d_err, beta_err), for `--seconds` per start point s:
- straight: always 0 deg; it drives on until it leaves and restarts;
- follow: the command nearest to -k_d d_err - k_b beta_err (a proportional driver that
  never leaves the lane at any start here), and
- u_turn_only: follow inside the first U-turn (s in [6, 15.42) m), 15 deg left after it: it
  leaves the lane where the U-turn ends, as the learned policies of 20 s per episode do
  (docs/research-notes.md, note 7).
If straight earns about as much reward per step as follow, a learner that maximises the
reward has no reason to learn the curves. It does at the first straight's beginning (s = 0):
a reset puts the car back on the lane's centre, aligned, where the reward is 1.

    python experiments/lane_reward_incentive.py --out results/calibration/lane_reward_incentive

writes `drivers.parquet` (start_s, driver, reward per step, resets, time on lane) and
`summary.md` into --out.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd

from spore_kit.decoders.steering import Steering
from spore_kit.runtime.tables import write_table, write_text
from spore_kit.tasks.lane_following import LaneFollowing
from spore_kit.tasks.track import Track, TrackGeometry


def drive(cfg: LaneFollowing, steer, seconds: float, dt_s: float) -> dict[str, float]:
    """Mean reward per step, resets and mean time on lane of driver `steer(d_err, beta, s)`."""
    task = cfg.build()
    task.reset(np.random.default_rng(0))  # the task draws nothing: a fixed start
    rewards, resets = [], 0
    for _ in range(round(seconds / dt_s)):
        d_err, beta, _ = task.errors()
        res = task.step(np.array([steer(d_err, beta, task.s)]), dt_s)
        rewards.append(res.reward)
        resets += res.counts["resets"]
    time_on_lane = task.bin_metrics()["time_on_lane_s"]
    task.close()
    return {"reward_per_step": float(np.mean(rewards)), "resets": resets, "time_on_lane_s": time_on_lane}


def drivers(k_d: float, k_b: float) -> dict[str, object]:
    commands = np.array(Steering().commands_deg)
    follow = lambda d, b, s: float(commands[np.argmin(np.abs(commands - (-k_d * d - k_b * b)))])  # noqa: E731
    u_turn = next(g for g in TrackGeometry(Track()).segments if g["kind"] == "arc")  # the default track's first
    begin, end = u_turn["s0"], u_turn["s0"] + u_turn["length"]
    u_turn_only = lambda d, b, s: follow(d, b, s) if begin <= s < end else 15.0  # noqa: E731
    return {"straight": lambda d, b, s: 0.0, "follow": follow, "u_turn_only": u_turn_only}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--starts", type=float, nargs="+", default=[0.0, 3.0, 5.0, 6.0, 8.0, 15.4, 17.4, 21.56])
    ap.add_argument("--reset-on", default="right_lane")
    ap.add_argument("--speed", type=float, default=LaneFollowing.speed_mps)
    ap.add_argument("--seconds", type=float, default=300.0)
    ap.add_argument("--dt-ms", type=float, default=10.0, help="control step (conf/config.yaml control_dt)")
    ap.add_argument("--k-d", type=float, default=150.0, help="deg per m of d_err")
    ap.add_argument("--k-b", type=float, default=3.0, help="deg per deg of beta_err")
    args = ap.parse_args()
    rows = []
    for start in args.starts:
        cfg = LaneFollowing(start_s=start, reset_on=args.reset_on, speed_mps=args.speed)
        for name, steer in drivers(args.k_d, args.k_b).items():
            rows.append({"start_s": start, "driver": name, **drive(cfg, steer, args.seconds, args.dt_ms / 1000)})
    table = pd.DataFrame(rows)
    args.out.mkdir(parents=True, exist_ok=True)
    write_table(table, args.out / "drivers.parquet")
    wide = table.pivot(index="start_s", columns="driver", values=["reward_per_step", "time_on_lane_s"])
    head = (f"Open-loop drivers, {args.seconds:g} s per start, reset_on={args.reset_on}, "
            f"{args.speed:g} m/s, follow: k_d = {args.k_d:g} deg/m, k_b = {args.k_b:g} deg/deg\n\n")  # fmt: skip
    names = list(drivers(args.k_d, args.k_b))
    lines = ["| start s (m) | " + " | ".join(f"reward per step: {n}" for n in names) + " | "
             + " | ".join(f"time on lane (s): {n}" for n in names) + " |", "|---" * (1 + 2 * len(names)) + "|"]
    for start, r in wide.iterrows():
        lines.append(f"| {start:g} | " + " | ".join(f"{r[('reward_per_step', n)]:.3f}" for n in names) + " | "
                     + " | ".join(f"{r[('time_on_lane_s', n)]:.3g}" for n in names) + " |")
    write_text(args.out / "summary.md", head + "\n".join(lines) + "\n")
    print(head + "\n".join(lines))


if __name__ == "__main__":
    main()
