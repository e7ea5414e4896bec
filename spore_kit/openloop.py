"""Open-loop drive of a SPORE network: Poisson input spikes and a constant reward.

The network alone, without environment: what the benchmarks time as "network only", and the
default job until a task is chosen. Inputs are drawn at the control rate for the coming
control interval, exactly as a sensor would deliver them.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Iterator

import numpy as np
import pandas as pd
from brian2 import defaultclock, ms, network_operation, second

from spore_kit.errors import Violation
from spore_kit.registry import register
from spore_kit.network import FeedforwardNetwork, SporeNetwork
from spore_kit.rules.spore import SporeRule
from spore_kit.schema import Schema, nonnegative, positive

__all__ = ["OpenLoop", "run_open_loop"]


@register("task", "openloop")
@dataclasses.dataclass(frozen=True)
class OpenLoop(Schema):
    """Input size, Poisson rate (Hz) per input neuron and constant reward of an open-loop run."""

    n_input: int = 288
    input_rate_hz: float = 5.0
    reward: float = 1.0
    control_dt: float = 10.0  # ms between input/reward writes

    def check(self) -> Iterator[Violation]:
        yield from positive(self, "n_input", "control_dt")
        yield from nonnegative(self, "input_rate_hz", "reward")


def run_open_loop(
    drive: OpenLoop,
    net_cfg: FeedforwardNetwork,
    rule: SporeRule,
    duration_s: float,
    dt_ms: float,
    seed: int,
    snapshot_every_s: float,
) -> tuple[pd.DataFrame, pd.DataFrame, dict[str, float]]:
    """Simulate `duration_s` in one `run()`; return (metrics, synapse snapshots, timings).

    metrics: tidy (t_s, metric, value) with motor_rate_hz and active_fraction per snapshot;
    snapshots: (t_s, pre, post, k, theta, w); timings: build_s, run_s, rtf.
    """
    t_build = time.perf_counter()
    defaultclock.dt = dt_ms * ms
    rng = np.random.default_rng(seed)
    slots = int(round(drive.control_dt / dt_ms))
    net = SporeNetwork(drive.n_input, net_cfg, rule, dt_ms, slots, rng)
    p_spike = drive.input_rate_hz * dt_ms * 1e-3
    net.set_reward(drive.reward)

    @network_operation(dt=drive.control_dt * ms, when="start", order=-1, name="sk_openloop_drive")
    def drive_inputs():
        net.counts[:] = rng.poisson(p_spike, size=net.counts.shape)

    snapshots, metrics = [], []
    last = {"n": 0, "t": 0.0}

    @network_operation(dt=snapshot_every_s * second, when="end", name="sk_openloop_sample")
    def sample(t):
        t_s = float(t / second) + dt_ms * 1e-3  # state at the end of this step
        st = net.state()
        snapshots.append(pd.DataFrame({"t_s": t_s, **st}))
        n = net.motor_spikes.num_spikes
        span = t_s - last["t"]
        if span > 0:
            metrics.append((t_s, "motor_rate_hz", (n - last["n"]) / span / net_cfg.n_motor))
        metrics.append((t_s, "active_fraction", float(np.mean(st["w"] > 0))))
        last.update(n=n, t=t_s)

    net.network.add(drive_inputs, sample)
    net.network.run(0 * ms, namespace={})  # compiles everything
    build_s = time.perf_counter() - t_build
    t_run = time.perf_counter()
    net.network.run(duration_s * second, namespace={})
    run_s = time.perf_counter() - t_run
    table = pd.DataFrame(metrics, columns=["t_s", "metric", "value"])
    return table, pd.concat(snapshots, ignore_index=True), {
        "build_s": build_s,
        "run_s": run_s,
        "rtf": duration_s / run_s,
    }
