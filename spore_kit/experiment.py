"""One closed-loop run from typed configs to result tables: the library's entry point.

`Run` holds the top-level keys (duration, seed, time steps, sampling, back end);
`run_experiment` takes it with the built config groups and writes, into an output directory,
`metrics.parquet` (t_s, metric, value), `synapses.parquet` (t_s, pre, post, k, theta, w),
`summary.png` and `timing.json`. Usable from Python without Hydra; the CLI only composes.
"""

from __future__ import annotations

import dataclasses
import json
import logging
import math
from collections.abc import Iterator
from pathlib import Path

import numpy as np

from spore_kit import backend
from spore_kit.closed_loop import ClosedLoop
from spore_kit.errors import ConfigError, Violation, choice_error
from spore_kit.network import FeedforwardNetwork, SporeNetwork
from spore_kit.plots import summary_figure
from spore_kit.rules.spore import SporeRule
from spore_kit.schema import Schema, nonnegative, positive
from spore_kit.tables import write_table

__all__ = ["Run", "run_experiment"]

logger = logging.getLogger(__name__)


def _multiple(value: float, of: float) -> bool:
    ratio = value / of
    return math.isclose(ratio, round(ratio), rel_tol=0, abs_tol=1e-9 * max(1.0, ratio))


@dataclasses.dataclass(frozen=True)
class Run(Schema):
    """Top-level keys of a run (times in s unless the name says ms)."""

    duration: float = 500.0  # simulated seconds
    seed: int = 0  # seeds Brian2, numpy, the network's initial state and the task
    dt: float = 1.0  # network time step h, ms
    control_dt: float = 10.0  # ms between control steps (frames, actions, reward): 100 Hz
    reward_tau: float = 1.0  # s, smoothing of the reward delivered to the synapses (0: none)
    metrics_bin: float = 250.0  # s per metrics bin (the paper's 250 s)
    snapshot_every: float = 250.0  # s between synapse snapshots (t = 0 and the end included)
    progress: bool = True  # progress bar: simulated time, real-time factor, recent reward
    target: str = "cython"  # Brian2 code generation target: cython, or numpy to debug
    cache_dir: str | None = None  # compiled-code cache (None: Brian2's default)

    def check(self) -> Iterator[Violation]:
        yield from positive(self, "duration", "dt", "control_dt", "metrics_bin", "snapshot_every")
        yield from nonnegative(self, "reward_tau")
        if self.target not in ("cython", "numpy"):
            yield choice_error("target", self.target, ("cython", "numpy"))
        if self.dt > 0 and self.control_dt > 0 and not _multiple(self.control_dt, self.dt):
            yield Violation("control_dt", self.control_dt, f"must be a multiple of dt={self.dt} ms")
        for key in ("duration", "metrics_bin", "snapshot_every"):
            value = getattr(self, key)
            if value > 0 and self.control_dt > 0 and not _multiple(value * 1e3, self.control_dt):
                yield Violation(key, value, f"must be a multiple of control_dt={self.control_dt} ms")


def check_compatible(run: Run, task, encoder, synapse: SporeRule) -> list[Violation]:
    """Rules across groups: control interval vs physics step, T_u vs dt, sensor vs encoder."""
    bad = list(getattr(encoder, "check_frame", lambda shape: ())(task.frame_shape))
    physics = getattr(task, "physics_dt", None)
    if physics and not _multiple(run.control_dt * 1e-3, physics):
        bad.append(Violation("task.physics_dt", physics, f"must divide control_dt={run.control_dt} ms"))
    if not _multiple(synapse.T_u, run.dt):
        bad.append(Violation("synapse.T_u", synapse.T_u, f"must be a multiple of dt={run.dt} ms"))
    return bad


def run_experiment(
    run: Run, *, task, sensor, encoder, decoder, network: FeedforwardNetwork, synapse: SporeRule, out_dir: str | Path
) -> dict[str, Path]:
    """Simulate one closed-loop run and write its tables and figure into `out_dir`."""
    bad = check_compatible(run, task, encoder, synapse)
    if bad:
        raise ConfigError(bad)
    out = Path(out_dir)
    backend.configure(run.target, run.cache_dir, run.seed)
    seeds = np.random.SeedSequence(run.seed).spawn(2)  # network init, task
    env = task.build()
    try:
        coder = encoder.build(env.frame_shape)
        slots = int(round(run.control_dt / run.dt))
        net = SporeNetwork(coder.n_neurons, network, synapse, run.dt, slots, np.random.default_rng(seeds[0]),
                           visual_inputs=getattr(coder, "pixel_neurons", None))  # fmt: skip
        loop = ClosedLoop(
            env, sensor.build(), coder, decoder.build(network.n_motor, run.dt * 1e-3, slots), net,
            np.random.default_rng(seeds[1]), dt_ms=run.dt, control_dt_ms=run.control_dt,
            reward_tau_s=run.reward_tau, bin_s=run.metrics_bin, snapshot_every_s=run.snapshot_every,
            extra_metrics=lambda t_s: {"learning_rate": float(synapse.beta_at(t_s)), **env.bin_metrics()},
        )  # fmt: skip
        result = loop.run(run.duration, progress=run.progress)
    finally:
        env.close()
    paths = {
        "metrics": write_table(result.metrics, out / "metrics.parquet"),
        "synapses": write_table(result.synapses, out / "synapses.parquet"),
        "summary": summary_figure(result.metrics, result.synapses, out / "summary.png", env.count_names[0]),
    }
    (out / "timing.json").write_text(json.dumps(result.timing, indent=2))
    logger.info("simulated %.1f s at %.1fx real time", run.duration, result.timing["rtf"])
    return paths
