"""One closed-loop run from typed configs to result tables: the library's entry point.

`Run` (`spore_kit.run`) holds the top-level keys (duration, seed, time steps, sampling, back end);
`run_experiment` takes it with the built config groups and writes, into an output directory,
`metrics.parquet` (t_s, metric, value), `synapses.parquet` (t_s, pre, post, k, theta, w; a
directory of part files, one per bin, that `pd.read_parquet` reads as one table), `task.json`
(the task's declaration for readers), `timing.json` and, with `video`, `run.mp4`
(`spore_kit.results` names the files). Usable from Python without Hydra; the CLI only
composes, and draws `summary.png` from the tables (`plots.summary_of`).
"""

from __future__ import annotations

import contextlib
import dataclasses
import hashlib
import json
import logging
import os
from pathlib import Path

import brian2
import numpy as np

from spore_kit.agent_run import run_agent
from spore_kit.runtime import backend
from spore_kit.runtime.buffers import SharedArrays
from spore_kit.runtime.cache import cache_root
from spore_kit.runtime.checkpoint import Checkpoint, CheckpointError, Resume
from spore_kit.runtime.dir_lock import hold
from spore_kit.closed_loop import ClosedLoop
from spore_kit.errors import ConfigError, NumericalError, Violation
from spore_kit.network import FeedforwardNetwork, PlasticNetwork
from spore_kit.policies.base import Policy, PolicyContext
from spore_kit.policies.learn import Learn
from spore_kit.results.files import TASK
from spore_kit.rules.base import Rule
from spore_kit.run import Run, check_compatible, export_every_ms, keys_that
from spore_kit.schema import is_multiple
from spore_kit.runtime.tables import PartedTable, clear_interrupted_writes, write_table, write_text
from spore_kit.sensors.event_files import EventWriter
from spore_kit.video import VideoRecorder

__all__ = ["Run", "run_experiment"]

logger = logging.getLogger(__name__)


def video_windows(run: Run) -> list[tuple[float, float]]:
    """The filmed windows: from each of `video_starts`, or the first and the last `video_window`."""
    starts = run.video_starts if run.video_starts is not None else [0.0, max(0.0, run.duration - run.video_window)]
    return sorted({(float(s), min(run.duration, float(s) + run.video_window)) for s in starts})


def _config_key(run: Run, groups: dict, ignore: tuple[str, ...] = keys_that("how", "nothing")) -> str:
    """A hash of the configuration without the top-level keys in `ignore` (by default those that
    change neither the model nor its trajectory nor what is recorded up to a given time)."""
    config = {k: dataclasses.asdict(v) for k, v in groups.items()}
    config["run"] = {k: v for k, v in dataclasses.asdict(run).items() if k not in ignore}
    return hashlib.sha1(json.dumps(config, sort_keys=True, default=str).encode()).hexdigest()[:16]


def _resume_state(run: Run, checkpoint: Checkpoint | None) -> Resume | None:
    """The checkpoint to continue from, if `resume` is set and there is one."""
    if not (run.resume and checkpoint.exists()):
        return None
    state = checkpoint.load()
    if state.t_s > run.duration + 1e-9:
        raise ConfigError([Violation("duration", run.duration, f"is before the checkpoint's t = {state.t_s:g} s")])
    if not state.t_s > 0 or not is_multiple(state.t_s, run.checkpoint_every):
        raise CheckpointError(f"checkpoint {state.path}: its time t = {state.t_s:g} s is not on the run's checkpoint "
                              f"grid (checkpoint_every={run.checkpoint_every:g}); delete it to start the run over")
    logger.info("resuming from the checkpoint at t = %g s", state.t_s)
    return state


def run_experiment(
    run: Run, *, task, sensor, encoder, decoder, network: FeedforwardNetwork, synapse: Rule,
    policy: Policy = Learn(), out_dir: str | Path,
) -> dict[str, Path]:
    """Simulate one closed-loop run and write its tables into `out_dir`.

    `policy` sets the initial theta and whether the synapses learn (a frozen policy runs the
    rule with beta = 0); an agent policy trains in the network's place (`agent_run`).
    """
    bad = check_compatible(run, task, sensor, encoder, synapse, decoder, network, policy)
    if bad:
        raise ConfigError(bad)
    if run.duration < run.metrics_bin:
        logger.warning("duration=%g s is shorter than metrics_bin=%g s: the tables get one partial bin "
                       "(set metrics_bin=%g or less for a curve)", run.duration, run.metrics_bin, run.duration / 4)  # fmt: skip
    Path(out_dir).mkdir(parents=True, exist_ok=True)
    write_text(Path(out_dir) / TASK, json.dumps(type(task).declaration(), indent=2))  # for the results' readers
    if policy.agent:
        return run_agent(run, task=task, sensor=sensor, decoder=decoder, policy=policy, out_dir=out_dir)
    if not policy.learns:
        synapse = synapse.frozen()
    out = Path(out_dir).resolve()  # the standalone library runs with its project as the cwd
    groups = dict(task=task, sensor=sensor, encoder=encoder, decoder=decoder, network=network, synapse=synapse,
                  policy=policy)  # fmt: skip
    checkpoint = Checkpoint(out / "checkpoint.npz", _config_key(run, groups)) if run.checkpoint_every else None
    if checkpoint is None and "SLURM_JOB_ID" in os.environ:
        logger.warning("a Slurm job without checkpoint_every: a time limit or preemption loses its work "
                       "(docs/clusters.md)")  # fmt: skip
    task_seed = np.random.SeedSequence(run.seed)
    shared = SharedArrays()
    with contextlib.ExitStack() as stack:
        stack.enter_context(hold(out))  # one writer per output directory, for the run's whole life
        resume_from = _resume_state(run, checkpoint)  # before anything is built: a bad file fails fast
        stack.callback(shared.close)
        cache = cache_root(run.cache_dir)
        if run.device == "standalone":
            # every run of the same generated code builds in a project slot that holds it
            # (`backend.code_key`): seeds, durations, snapshots and rule parameters (run values)
            # never change the compiled code
            backend.configure(run.target, None, run.seed)
            stack.enter_context(backend.use_device(run.device, cache=backend.for_this_machine(cache / "standalone")))
        else:
            # one Cython cache for all jobs: Brian2 compiles each module under a file lock
            # (codegen.runtime.cython.multiprocess_safe), so parallel jobs compile it once
            backend.configure(run.target, str(backend.for_this_machine(cache / "cython")), run.seed)
            stack.enter_context(backend.use_device(run.device))
        brian2.seed(run.seed)  # again: the standalone device records its own seed
        env = task.build()
        stack.callback(env.close)
        coder = encoder.build(env.frame_shape)
        slots = int(round(run.control_dt / run.dt))
        motor_decoder = decoder.build(network.n_motor, run.dt_s, slots)
        theta = policy.theta(PolicyContext(env, coder, motor_decoder, network))
        net = PlasticNetwork(coder.n_neurons, network, synapse, run.dt, slots, shared, export_every_ms(run),
                           visual_inputs=coder.pixel_neurons, theta=theta)  # fmt: skip
        paths = {"metrics": out / "metrics.parquet", "synapses": out / "synapses.parquet"}
        snapshots = PartedTable(paths["synapses"])
        clear_interrupted_writes(out)  # what a kill left half-written (metrics, checkpoint)
        snapshots.keep(below=resume_from.tree["loop"]["saved"] if resume_from else 0)  # no stale parts

        def save(metrics, new_snapshots, first):  # atomically, at every bin end: a killed run keeps its bins
            write_table(metrics, paths["metrics"])
            if new_snapshots is not None:
                snapshots.append(new_snapshots, first)

        recorders = []
        if run.video:
            recorders.append(VideoRecorder(out / "run.mp4", video_windows(run), run.control_s, network.n_motor,
                                           env.frame_shape, run.video_fps))  # fmt: skip
        if sensor.record:
            recorders.append(EventWriter(out / "events", env.frame_shape, run.dt_s, run.control_s,
                                         int(round(run.metrics_bin / run.control_s))))  # fmt: skip
        for recorder in recorders:
            stack.callback(recorder.close)  # also when the run fails: what was recorded is kept
        loop = ClosedLoop(
            env, sensor.build(), coder, motor_decoder, net,
            np.random.default_rng(task_seed), dt_ms=run.dt, control_dt_ms=run.control_dt,
            reward_tau_s=run.reward_tau, reward_norm_tau_s=run.reward_norm_tau, bin_s=run.metrics_bin,
            snapshot_every_s=run.snapshot_every,
            extra_metrics=lambda t_s: {"learning_rate": float(synapse.learning_rate(t_s)), **env.bin_metrics()},
            save=save, recorders=recorders,
        )  # fmt: skip
        try:
            timing = loop.run(run.duration, progress=run.progress, device=run.device, checkpoint=checkpoint,
                              checkpoint_every_s=run.checkpoint_every, resume_from=resume_from)  # fmt: skip
        except NumericalError as err:
            if checkpoint is not None and checkpoint.exists():
                raise NumericalError(f"{err}; the last checkpoint before it is kept: {checkpoint.path}") from err
            raise
    write_text(out / "timing.json", json.dumps(timing, indent=2))
    logger.info("simulated %.1f s at %.1fx real time", run.duration, timing["rtf"])
    return paths
