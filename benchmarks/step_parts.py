"""Where a control step's time goes outside the network: CPU microseconds per step of the
decoder, the task (physics and rendering), the sensor (DVS) and the encoder, per task
(`closed_loop.environment_parts`). With `closed_loop.py`'s "network alone" they give the
serial floor of the closed loop on one core.

    python benchmarks/step_parts.py                 # 30 simulated s per task
    python benchmarks/step_parts.py --seconds 60 --tasks lane_following
"""

from __future__ import annotations

import argparse

from closed_loop import PARTS, compose, environment_parts


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seconds", type=float, default=30.0, help="simulated seconds per task")
    ap.add_argument("--tasks", nargs="+", default=["reaching", "lane_following"])
    args = ap.parse_args(argv)
    for task in args.tasks:
        parts = environment_parts(task, args.seconds)
        spent = sum(parts[key] for key in PARTS)
        interval_us = compose(task, [])[0].control_dt * 1e3
        print(f"== {task}: {parts['events_per_step']:.0f} events per step")
        for key in PARTS:
            print(f"  {key:8s} {parts[key]:7.1f} us per step")
        print(f"  all      {spent:7.1f} us per step: the environment alone runs at {interval_us / spent:.0f}x")


if __name__ == "__main__":
    main()
