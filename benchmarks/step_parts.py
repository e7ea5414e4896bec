"""Where a control step's time goes outside the network: CPU microseconds per step of the
decoder, the task (physics and rendering), the sensor (DVS) and the encoder, per task.

CPU time of this process (time.process_time), so that a second job on the machine changes
the figures less than wall time would; the network's share is `closed_loop.py`'s "network
alone". Together they give the serial floor of the closed loop on one core.

    python benchmarks/step_parts.py                 # 30 simulated s per task
    python benchmarks/step_parts.py --seconds 60 --tasks lane_following
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from closed_loop import compose


def parts(task: str, seconds: float) -> dict[str, float]:
    """Mean CPU microseconds per control step of each part, and the events per step."""
    run, groups = compose(task, [])
    env = groups["task"].build()
    try:
        rng = np.random.default_rng(0)
        camera = groups["sensor"].build()
        camera.reset(env.reset(rng))
        coder = groups["encoder"].build(env.frame_shape)
        slots = int(round(run.control_dt / run.dt))
        decoder = groups["decoder"].build(groups["network"].n_motor, run.dt * 1e-3, slots)
        counts = np.zeros((slots, coder.n_neurons), np.int32)
        interval = run.control_dt * 1e-3
        n = int(round(seconds / interval))
        spikes = (rng.random((n, slots, groups["network"].n_motor)) < 0.02).astype(np.int32)  # 20 Hz
        total = dict.fromkeys(("decoder", "task", "sensor", "encoder"), 0.0)
        events = 0
        clock = time.process_time
        for k in range(n):
            t0 = clock()
            action = decoder.decode(spikes[k])
            t1 = clock()
            frame = env.step(action, interval).frame
            t2 = clock()
            ev = camera.events(frame, k * interval, (k + 1) * interval)
            t3 = clock()
            coder.encode(ev, k * interval, run.dt * 1e-3, counts)
            t4 = clock()
            for key, dt in zip(total, (t1 - t0, t2 - t1, t3 - t2, t4 - t3)):
                total[key] += dt
            events += len(ev)
        out = {key: value / n * 1e6 for key, value in total.items()}
        out["events_per_step"] = events / n
        return out
    finally:
        env.close()


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seconds", type=float, default=30.0, help="simulated seconds per task")
    ap.add_argument("--tasks", nargs="+", default=["reaching", "lane_following"])
    args = ap.parse_args(argv)
    for task in args.tasks:
        p = parts(task, args.seconds)
        env_us = sum(p[k] for k in ("decoder", "task", "sensor", "encoder"))
        interval_ms = compose(task, [])[0].control_dt
        print(f"== {task}: {p['events_per_step']:.0f} events per step")
        for key in ("decoder", "task", "sensor", "encoder"):
            print(f"  {key:8s} {p[key]:7.1f} us per step")
        print(f"  all      {env_us:7.1f} us per step -> environment alone at most {interval_ms * 1e3 / env_us:.0f}x")


if __name__ == "__main__":
    main()
