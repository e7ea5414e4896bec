"""One closed-loop run from typed configs to result tables: the library's entry point.

`Run` holds the top-level keys (duration, seed, time steps, sampling, back end);
`run_experiment` takes it with the built config groups and writes, into an output directory,
`metrics.parquet` (t_s, metric, value), `synapses.parquet` (t_s, pre, post, k, theta, w),
`summary.png` and `timing.json`. Usable from Python without Hydra; the CLI only composes.
"""

from __future__ import annotations

import contextlib
import dataclasses
import fcntl
import hashlib
import itertools
import json
import logging
import math
from collections.abc import Iterator
from pathlib import Path

import brian2
import numpy as np

from spore_kit import backend
from spore_kit.buffers import SharedArrays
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
    device: str = "runtime"  # runtime (Cython, in process) or standalone (a C++ binary, faster)
    target: str = "cython"  # runtime code generation target: cython, or numpy to debug
    cache_dir: str | None = None  # compiled code (None: Brian2's default; standalone: ~/.cache/spore_kit)

    def check(self) -> Iterator[Violation]:
        yield from positive(self, "duration", "dt", "control_dt", "metrics_bin", "snapshot_every")
        yield from nonnegative(self, "reward_tau")
        if self.target not in ("cython", "numpy"):
            yield choice_error("target", self.target, ("cython", "numpy"))
        if self.device not in backend.DEVICES:
            yield choice_error("device", self.device, backend.DEVICES)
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


def _export_every_ms(run: Run) -> float:
    """Synapse state is exported at every bin end and snapshot: their common divisor."""
    steps = [round(v * 1e3 / run.control_dt) for v in (run.metrics_bin, run.snapshot_every)]
    return math.gcd(*steps) * run.control_dt


@contextlib.contextmanager
def _standalone_directory(run: Run, groups: dict) -> Iterator[str]:
    """A build directory for this model, locked for the run; unchanged code is not rebuilt.

    Keyed by the model's configuration (not the seed or duration, so that a sweep over seeds
    recompiles only main.cpp); a parallel job with the same model takes the next free slot.
    """
    root = Path(run.cache_dir or Path.home() / ".cache" / "spore_kit") / "standalone"
    model = {k: dataclasses.asdict(v) for k, v in groups.items()}
    model["run"] = {k: v for k, v in dataclasses.asdict(run).items() if k not in ("seed", "duration", "progress")}
    key = hashlib.sha1(json.dumps(model, sort_keys=True, default=str).encode()).hexdigest()[:16]
    for slot in itertools.count():
        directory = root / f"{key}-{slot}"
        directory.mkdir(parents=True, exist_ok=True)
        lock = open(directory / ".lock", "w")
        try:
            fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            lock.close()
            continue
        try:
            yield str(directory)
        finally:
            lock.close()
        return


def run_experiment(
    run: Run, *, task, sensor, encoder, decoder, network: FeedforwardNetwork, synapse: SporeRule, out_dir: str | Path
) -> dict[str, Path]:
    """Simulate one closed-loop run and write its tables and figure into `out_dir`."""
    bad = check_compatible(run, task, encoder, synapse)
    if bad:
        raise ConfigError(bad)
    out = Path(out_dir)
    backend.configure(run.target, None if run.device == "standalone" else run.cache_dir, run.seed)
    groups = dict(task=task, sensor=sensor, encoder=encoder, decoder=decoder, network=network, synapse=synapse)
    task_seed = np.random.SeedSequence(run.seed)
    shared = SharedArrays()
    with contextlib.ExitStack() as stack:
        stack.callback(shared.close)
        directory = stack.enter_context(_standalone_directory(run, groups)) if run.device == "standalone" else None
        stack.enter_context(backend.use_device(run.device, directory))
        brian2.seed(run.seed)  # again: the standalone device records its own seed
        env = task.build()
        stack.callback(env.close)
        coder = encoder.build(env.frame_shape)
        slots = int(round(run.control_dt / run.dt))
        net = SporeNetwork(coder.n_neurons, network, synapse, run.dt, slots, shared, _export_every_ms(run),
                           visual_inputs=getattr(coder, "pixel_neurons", None))  # fmt: skip
        paths = {"metrics": out / "metrics.parquet", "synapses": out / "synapses.parquet"}

        def save(metrics, synapses):  # atomically, at every bin end: a killed run keeps its bins
            write_table(metrics, paths["metrics"])
            write_table(synapses, paths["synapses"])

        loop = ClosedLoop(
            env, sensor.build(), coder, decoder.build(network.n_motor, run.dt * 1e-3, slots), net,
            np.random.default_rng(task_seed), dt_ms=run.dt, control_dt_ms=run.control_dt,
            reward_tau_s=run.reward_tau, bin_s=run.metrics_bin, snapshot_every_s=run.snapshot_every,
            extra_metrics=lambda t_s: {"learning_rate": float(synapse.beta_at(t_s)), **env.bin_metrics()},
            save=save,
        )  # fmt: skip
        result = loop.run(run.duration, progress=run.progress, device=run.device)
    paths["summary"] = summary_figure(result.metrics, result.synapses, out / "summary.png", env.count_names[0])
    (out / "timing.json").write_text(json.dumps(result.timing, indent=2))
    logger.info("simulated %.1f s at %.1fx real time", run.duration, result.timing["rtf"])
    return paths
