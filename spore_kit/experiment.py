"""One closed-loop run from typed configs to result tables: the library's entry point.

`Run` holds the top-level keys (duration, seed, time steps, sampling, back end);
`run_experiment` takes it with the built config groups and writes, into an output directory,
`metrics.parquet` (t_s, metric, value), `synapses.parquet` (t_s, pre, post, k, theta, w; a
directory of part files, one per bin, that `pd.read_parquet` reads as one table),
`summary.png`, `timing.json` and, with `video`, `run.mp4`. Usable from Python without Hydra; the CLI only composes.
"""

from __future__ import annotations

import contextlib
import dataclasses
import hashlib
import json
import logging
import math
from collections.abc import Iterator
from pathlib import Path

import brian2
import numpy as np

from spore_kit.agent_run import run_agent
from spore_kit.runtime import backend
from spore_kit.registry import name_of
from spore_kit.runtime.buffers import SharedArrays
from spore_kit.runtime.cache import cache_root
from spore_kit.runtime.checkpoint import Checkpoint, Resume
from spore_kit.runtime.dir_lock import hold
from spore_kit.closed_loop import ClosedLoop
from spore_kit.errors import ConfigError, NumericalError, Violation, choice_error
from spore_kit.network import FeedforwardNetwork, PlasticNetwork
from spore_kit.plots import summary_figure
from spore_kit.policies.base import Policy, PolicyContext
from spore_kit.policies.learn import Learn
from spore_kit.rules.base import Rule
from spore_kit.schema import Schema, is_multiple, nonnegative, positive
from spore_kit.runtime.tables import PartedTable, clear_interrupted_writes, write_table, write_text
from spore_kit.sensors.event_files import EventWriter
from spore_kit.video import VideoRecorder

__all__ = ["Run", "run_experiment"]

logger = logging.getLogger(__name__)


@dataclasses.dataclass(frozen=True)
class Run(Schema):
    """Top-level keys of a run (times in s unless the name says ms)."""

    duration: float = 500.0  # simulated seconds
    seed: int = 0  # seeds Brian2, numpy, the network's initial state and the task
    dt: float = 1.0  # network time step h, ms
    control_dt: float = 10.0  # ms between control steps (frames, actions, reward): 100 Hz
    reward_tau: float = 1.0  # s, smoothing of the reward delivered to the synapses (0: none)
    reward_norm_tau: float = 0.0  # s, normalise by the running mean over this time (0: off; examples: 750)
    metrics_bin: float = 250.0  # s per metrics bin (the paper's 250 s)
    snapshot_every: float = 250.0  # s between synapse snapshots (t = 0 and the end included)
    progress: bool = True  # progress bar: simulated time, real-time factor, recent reward
    device: str = "standalone"  # standalone (the whole loop in compiled C++, fast) or runtime (Cython, to debug)
    target: str = "cython"  # runtime code generation target: cython, or numpy to debug
    cache_dir: str | None = None  # compiled code, one locked slot per running job (None: ~/.cache/spore_kit)
    video: bool = False  # write run.mp4: scene, camera, DVS events, motor activity
    video_window: float = 30.0  # s filmed at the start and at the end of the run
    video_starts: list[float] | None = None  # or: the start times (s) of the filmed windows
    video_fps: int = 25  # video frames per simulated second
    checkpoint_every: float | None = None  # s between checkpoints; None: none
    resume: bool = False  # continue from the output directory's checkpoint, if there is one

    def check(self) -> Iterator[Violation]:
        yield from positive(self, "duration", "dt", "control_dt", "metrics_bin", "snapshot_every")
        if isinstance(self.seed, bool) or not isinstance(self.seed, int) or not 0 <= self.seed < 2**32:
            yield Violation("seed", self.seed, "must be an integer in [0, 2**32)")
        yield from nonnegative(self, "reward_tau", "reward_norm_tau")
        yield from positive(self, "video_window", "video_fps")
        for start in self.video_starts or ():
            if not (isinstance(start, (int, float)) and 0 <= start < self.duration):
                yield Violation("video_starts", self.video_starts, f"must be times in [0, duration={self.duration}) s")
                break
        if self.target not in ("cython", "numpy"):
            yield choice_error("target", self.target, ("cython", "numpy"))
        if self.device not in backend.DEVICES:
            yield choice_error("device", self.device, backend.DEVICES)
        if self.dt > 0 and self.control_dt > 0 and not is_multiple(self.control_dt, self.dt):
            yield Violation("control_dt", self.control_dt, f"must be a multiple of dt={self.dt} ms")
        elif self.device == "standalone" and self.dt > 0 and self.control_dt > 0 and self.duration > 0:
            late = first_late_tick(self.control_dt, self.dt, self.duration)
            if late is not None:
                yield Violation("control_dt", self.control_dt, f"falls off the {self.dt:g} ms step grid of Brian2's standalone "
                                f"clocks at t = {late:g} s (docs/troubleshooting.md); 10 or 20 ms do not, nor device=runtime")  # fmt: skip
        if self.checkpoint_every is not None:
            yield from positive(self, "checkpoint_every")
        if self.resume and self.checkpoint_every is None:
            yield Violation("resume", self.resume, "needs checkpoint_every (the interval the run was checkpointed at)")
        for key in ("duration", "metrics_bin", "snapshot_every", "checkpoint_every"):
            value = getattr(self, key)
            if value is None:
                continue
            if value > 0 and self.control_dt > 0 and not is_multiple(value * 1e3, self.control_dt):
                yield Violation(key, value, f"must be a multiple of control_dt={self.control_dt} ms")
            elif key == "checkpoint_every" and value > 0 and self.device == "standalone" and self._exports():
                export = _export_every_ms(self) * 1e-3
                if not is_multiple(value, export):  # the library saves where every clock is due
                    yield Violation(key, value, f"must be a multiple of {export:g} s on the standalone device (the "
                                    "synapse export interval, the common divisor of metrics_bin and snapshot_every)")  # fmt: skip

    def _exports(self) -> bool:
        """The synapse export interval is defined: bins and snapshots are whole control intervals."""
        return self.control_dt > 0 and all(v > 0 and is_multiple(v * 1e3, self.control_dt) for v in (self.metrics_bin, self.snapshot_every))


LATE_TICKS_SCANNED = 1 << 25  # 0.2 s of scanning: 93 h at 10 ms, 466 h at 50 ms


def first_late_tick(interval_ms: float, dt_ms: float, duration_s: float) -> float | None:
    """The first time (s) at which a Brian2 standalone clock of `interval_ms` runs after the
    network step of `dt_ms` it belongs to, or None within `duration_s` (its first
    `LATE_TICKS_SCANNED` ticks). Its C++ loop takes two clocks as simultaneous only within
    1e-14 s: n*interval and (n*k)*dt, computed in floating point, part by more than that at
    large t for some intervals (50 ms from 64.1 s on)."""
    k = round(interval_ms / dt_ms)
    if k == 1 or not math.isfinite(duration_s):
        return None  # the same product; an infinite duration is refused on its own
    ticks_total, chunk = int(min(duration_s * 1e3 / interval_ms + 1e-9, LATE_TICKS_SCANNED)), 1 << 20
    for first in range(1, ticks_total + 1, chunk):
        n = np.arange(first, min(first + chunk, ticks_total + 1), dtype=np.float64)
        ticks, steps = n * (interval_ms * 1e-3), (n * k) * (dt_ms * 1e-3)
        late = np.flatnonzero((ticks > steps) & (ticks - steps > 1e-14))
        if late.size:
            return float(ticks[late[0]])
    return None


def video_windows(run: Run) -> list[tuple[float, float]]:
    """The filmed windows: from each of `video_starts`, or the first and the last `video_window`."""
    starts = run.video_starts if run.video_starts is not None else [0.0, max(0.0, run.duration - run.video_window)]
    return sorted({(float(s), min(run.duration, float(s) + run.video_window)) for s in starts})


def check_compatible(run: Run, task, sensor, encoder, synapse: Rule, decoder, network, policy: Policy) -> list[Violation]:
    """Rules across groups: control interval vs physics step, rule updates vs dt, sensor vs
    encoder, the decoder's action kind vs the task's and its motor count, the policy vs the
    task, checkpoints and videos vs what the task and sensor can give."""
    gives, reads = getattr(sensor, "gives", "events"), getattr(encoder, "reads", "events")
    if gives != reads:
        return [Violation("encoder", name_of("encoder", encoder),
                          f"reads {reads}; sensor={name_of('sensor', sensor)} gives {gives}")]  # fmt: skip
    bad = list(getattr(encoder, "check_frame", lambda shape: ())(task.frame_shape))
    bad += getattr(sensor, "check_frame", lambda shape: ())(task.frame_shape)
    bad += decoder.check_motors(network.n_motor)
    bad += policy.check_task(task)
    if decoder.action != task.action:
        bad.append(Violation("decoder", name_of("decoder", decoder),
                             f"gives {decoder.action} actions; the task {name_of('task', task)} takes {task.action}"))  # fmt: skip
    else:
        bad += decoder.check_task(task)
    if policy.agent:
        bad += [Violation(key, getattr(run, key), f"is not kept by policy={name_of('policy', policy)}, which trains in one piece")
                for key in ("checkpoint_every", "video") if getattr(run, key)]  # fmt: skip
    if run.checkpoint_every is not None and not task.resumable:
        bad.append(Violation("checkpoint_every", run.checkpoint_every,
                             f"needs a task that can save its state; task={name_of('task', task)} cannot"))  # fmt: skip
    if getattr(sensor, "record", False) and run.checkpoint_every is not None:
        bad.append(Violation("sensor.record", True, "cannot resume a recording: drop checkpoint_every, or record a "
                                                    "run without checkpoints"))  # fmt: skip
    if run.video and gives != "events":
        bad.append(Violation("video", run.video, f"films address events; sensor={name_of('sensor', sensor)} gives {gives}"))
    physics = getattr(task, "physics_dt", None)
    if physics and not is_multiple(run.control_dt * 1e-3, physics):
        bad.append(Violation("task.physics_dt", physics, f"must divide control_dt={run.control_dt} ms"))
    bad += synapse.check_timing(run.dt, run.checkpoint_every, run.device == "standalone")
    return bad


def _export_every_ms(run: Run) -> float:
    """Synapse state is exported at every bin end and snapshot: their common divisor."""
    steps = [round(v * 1e3 / run.control_dt) for v in (run.metrics_bin, run.snapshot_every)]
    return math.gcd(*steps) * run.control_dt


# top-level keys that change neither the model nor its trajectory up to a given time
_NOT_DYNAMICS = ("duration", "progress", "cache_dir", "resume", "checkpoint_every", "video", "video_window",
                 "video_starts", "video_fps")  # fmt: skip


def _config_key(run: Run, groups: dict, ignore: tuple[str, ...] = _NOT_DYNAMICS) -> str:
    """A hash of the configuration without the top-level keys in `ignore`."""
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
    logger.info("resuming from the checkpoint at t = %g s", state.t_s)
    return state


def run_experiment(
    run: Run, *, task, sensor, encoder, decoder, network: FeedforwardNetwork, synapse: Rule,
    policy: Policy = Learn(), out_dir: str | Path,
) -> dict[str, Path]:
    """Simulate one closed-loop run and write its tables and figure into `out_dir`.

    `policy` sets the initial theta and whether the synapses learn (a frozen policy runs the
    rule with beta = 0); an agent policy trains in the network's place (`agent_run`).
    """
    bad = check_compatible(run, task, sensor, encoder, synapse, decoder, network, policy)
    if bad:
        raise ConfigError(bad)
    if run.duration < run.metrics_bin:
        logger.warning("duration=%g s is shorter than metrics_bin=%g s: the tables get one partial bin "
                       "(set metrics_bin=%g or less for a curve)", run.duration, run.metrics_bin, run.duration / 4)  # fmt: skip
    if policy.agent:
        return run_agent(run, task=task, sensor=sensor, decoder=decoder, policy=policy, out_dir=out_dir)
    if not policy.learns:
        synapse = synapse.frozen()
    out = Path(out_dir).resolve()  # the standalone library runs with its project as the cwd
    groups = dict(task=task, sensor=sensor, encoder=encoder, decoder=decoder, network=network, synapse=synapse,
                  policy=policy)  # fmt: skip
    checkpoint = Checkpoint(out / "checkpoint.npz", _config_key(run, groups)) if run.checkpoint_every else None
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
            stack.enter_context(backend.use_device(run.device, cache=cache / "standalone"))
        else:
            # one Cython cache for all jobs: Brian2 compiles each module under a file lock
            # (codegen.runtime.cython.multiprocess_safe), so parallel jobs compile it once
            backend.configure(run.target, str(cache / "cython"), run.seed)
            stack.enter_context(backend.use_device(run.device))
        brian2.seed(run.seed)  # again: the standalone device records its own seed
        env = task.build()
        stack.callback(env.close)
        coder = encoder.build(env.frame_shape)
        slots = int(round(run.control_dt / run.dt))
        motor_decoder = decoder.build(network.n_motor, run.dt * 1e-3, slots)
        theta = policy.theta(PolicyContext(env, coder, motor_decoder, network))
        net = PlasticNetwork(coder.n_neurons, network, synapse, run.dt, slots, shared, _export_every_ms(run),
                           visual_inputs=getattr(coder, "pixel_neurons", None), theta=theta)  # fmt: skip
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
            recorders.append(VideoRecorder(out / "run.mp4", video_windows(run), run.control_dt * 1e-3, network.n_motor,
                                           env.frame_shape, run.video_fps))  # fmt: skip
        if getattr(sensor, "record", False):
            recorders.append(EventWriter(out / "events", env.frame_shape, run.dt * 1e-3, run.control_dt * 1e-3,
                                         int(round(run.metrics_bin / run.control_dt * 1e3))))  # fmt: skip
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
            result = loop.run(run.duration, progress=run.progress, device=run.device, checkpoint=checkpoint,
                              checkpoint_every_s=run.checkpoint_every, resume_from=resume_from)  # fmt: skip
        except NumericalError as err:
            if checkpoint is not None and checkpoint.exists():
                raise NumericalError(f"{err}; the last checkpoint before it is kept: {checkpoint.path}") from err
            raise
    paths["summary"] = summary_figure(result.metrics, result.synapses, out / "summary.png", task.performance,
                                      run.metrics_bin, run.control_dt)  # fmt: skip
    write_text(out / "timing.json", json.dumps(result.timing, indent=2))
    logger.info("simulated %.1f s at %.1fx real time", run.duration, result.timing["rtf"])
    return paths
