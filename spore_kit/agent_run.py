"""The run of an agent policy (`policy=ppo`): a learner in the network's place, on the same
task and sensor, writing the same `metrics.parquet` (the task's rows: reward, counts, events
and the task's bin metrics; no network, so none of the network's) and `timing.json` into the
output directory, a bin at a time (a killed run keeps its bins)."""

from __future__ import annotations

import contextlib
import json
import logging
import math
import time
from pathlib import Path


from spore_kit.errors import NumericalError
from spore_kit.gym_envs import TaskEnv
from spore_kit.metrics import BinnedMetrics
from spore_kit.runtime.dir_lock import hold
from spore_kit.runtime.progress import advance, progress_bar
from spore_kit.runtime.tables import clear_interrupted_writes, write_table, write_text

__all__ = ["run_agent"]

logger = logging.getLogger(__name__)


def run_agent(run, *, task, sensor, decoder, policy, out_dir: str | Path) -> dict[str, Path]:
    """Train `policy` (an agent) on the task for `run.duration`, one env step per control interval."""
    out = Path(out_dir).resolve()
    paths = {"metrics": out / "metrics.parquet"}
    interval_s = run.control_s
    steps, bin_every = round(run.duration / interval_s), round(run.metrics_bin / interval_s)
    started = time.perf_counter()
    with contextlib.ExitStack() as stack:
        stack.enter_context(hold(out))
        clear_interrupted_writes(out)
        env = TaskEnv(task, sensor, decoder, interval_s, policy.episode_s)
        stack.callback(env.close)
        metrics = BinnedMetrics(env.task.count_names, interval_s)
        bar = stack.enter_context(progress_bar(run.duration, enabled=run.progress))
        done = 0

        def on_step(reward: float, info: dict) -> None:
            nonlocal done
            if not math.isfinite(reward):
                raise NumericalError(f"the task's reward is {reward} at t = {done * interval_s:g} s")
            metrics.add_interval(reward, reward, info, info["events"])  # the agent gets the raw reward
            done += 1
            if done % bin_every == 0 or done == steps:
                metrics.close_bin(round(done * interval_s, 9), None, env.task.bin_metrics())
                write_table(metrics.table(), paths["metrics"])
                advance(bar, done * interval_s, rtf=f"{done * interval_s / (time.perf_counter() - t0):.1f}x")

        logger.info("training policy=%s for %g s (%d env steps)", type(policy).__name__.lower(), run.duration, steps)
        t0 = time.perf_counter()
        policy.train(env, steps, run.seed, on_step)
        wall = time.perf_counter() - t0
    timing = {"build_s": t0 - started, "run_s": wall, "rtf": run.duration / wall}  # a network run's keys
    write_text(out / "timing.json", json.dumps(timing, indent=2))
    logger.info("simulated %.1f s at %.1fx real time", run.duration, timing["rtf"])
    return paths
