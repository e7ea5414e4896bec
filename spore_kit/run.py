"""The schema of one run: its top-level keys, their checks, and the checks across groups.

`Run` holds the keys that are not any group's (duration, seed, time steps, sampling, back end);
each declares in its field metadata what it changes (`ROLES`), which every place that must
know reads (`keys_that`): the checkpoint's config key, the job identity of a sweep, the
titles of figures. `check_compatible` is the one place that checks the built groups against
each other and the run before anything is simulated.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterator
from typing import TYPE_CHECKING, Literal

import numpy as np

from spore_kit.errors import Violation
from spore_kit.registry import name_of
from spore_kit.runtime.devices import Device
from spore_kit.schema import Schema, is_multiple, nonnegative, positive

if TYPE_CHECKING:
    from spore_kit.decoders.base import DecoderConfig
    from spore_kit.encoders.base import EncoderConfig
    from spore_kit.policies.base import Policy
    from spore_kit.rules.base import Rule
    from spore_kit.sensors.base import SensorConfig
    from spore_kit.tasks.base import TaskConfig

__all__ = ["Run", "ROLES", "Role", "keys_that", "first_late_tick", "export_every_ms", "check_compatible"]

Role = Literal["dynamics", "record", "how", "nothing"]
ROLES: dict[str, str] = {
    "dynamics": "changes the model or its trajectory (the default)",
    "record": "changes what the run writes, not its trajectory: snapshots",
    "how": "changes neither the trajectory nor what is recorded up to a given time: how long, "
           "where, what is filmed, checkpoints",
    "nothing": "makes no other job: the progress bar, resuming",
}


def _key(default, role: Role):
    """A `Run` field with its `role` (`ROLES`) in its metadata."""
    return dataclasses.field(default=default, metadata={"role": role})


def keys_that(*roles: Role) -> tuple[str, ...]:
    """The `Run` keys of the given roles, in field order."""
    return tuple(f.name for f in dataclasses.fields(Run) if f.metadata.get("role", "dynamics") in roles)


@dataclasses.dataclass(frozen=True)
class Run(Schema):
    """Top-level keys of a run (times in s unless the name says ms)."""

    duration: float = _key(500.0, "how")  # simulated seconds
    seed: int = 0  # seeds Brian2, numpy, the network's initial state and the task
    dt: float = 1.0  # network time step h, ms
    control_dt: float = 10.0  # ms between control steps (frames, actions, reward): 100 Hz
    reward_tau: float = 1.0  # s, smoothing of the reward delivered to the synapses (0: none)
    reward_norm_tau: float = 0.0  # s, normalise by the running mean over this time (0: off; examples: 750)
    metrics_bin: float = 250.0  # s per metrics bin (the paper's 250 s)
    snapshot_every: float = _key(250.0, "record")  # s between synapse snapshots (t = 0 and the end included)
    progress: bool = _key(True, "nothing")  # progress bar: simulated time, real-time factor, recent reward (in a file: every 5 s)
    device: Device = "standalone"  # standalone (the whole loop in compiled C++, fast) or runtime (Cython, to debug)
    target: Literal["cython", "numpy"] = "cython"  # runtime code generation target: cython, or numpy to debug
    cache_dir: str | None = _key(None, "how")  # compiled code, one locked slot per running job (None: ~/.cache/spore_kit)
    video: bool = _key(False, "how")  # write run.mp4: scene, camera, DVS events, motor activity
    video_window: float = _key(30.0, "how")  # s filmed at the start and at the end of the run
    video_starts: list[float] | None = _key(None, "how")  # or: the start times (s) of the filmed windows
    video_fps: int = _key(25, "how")  # video frames per simulated second
    checkpoint_every: float | None = _key(None, "how")  # s between checkpoints; None: none
    resume: bool = _key(False, "nothing")  # continue from the output directory's checkpoint, if there is one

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
                export = export_every_ms(self) * 1e-3
                if not is_multiple(value, export):  # the library saves where every clock is due
                    yield Violation(key, value, f"must be a multiple of {export:g} s on the standalone device (the "
                                    "synapse export interval, the common divisor of metrics_bin and snapshot_every)")  # fmt: skip

    @property
    def dt_s(self) -> float:
        """The network step h in s. dt and control_dt are set in ms (Brian2's and the paper's unit
        for them), every other time in s; the parts get them in s from here."""
        return self.dt * 1e-3

    @property
    def control_s(self) -> float:
        """The control interval T_c in s (`dt_s`)."""
        return self.control_dt * 1e-3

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


def export_every_ms(run: Run) -> float:
    """Synapse state is exported at every bin end and snapshot: their common divisor."""
    steps = [round(v * 1e3 / run.control_dt) for v in (run.metrics_bin, run.snapshot_every)]
    return math.gcd(*steps) * run.control_dt


def check_compatible(run: Run, task: TaskConfig, sensor: SensorConfig, encoder: EncoderConfig, synapse: Rule,
                     decoder: DecoderConfig, network, policy: Policy) -> list[Violation]:  # fmt: skip
    """Rules across groups, from what each declares in its group's contract (its `base.py`):
    control interval vs physics step, rule updates vs dt, sensor vs encoder, the decoder's
    action kind vs the task's and its motor count, the policy vs the task, checkpoints and
    videos vs what the task and sensor can give."""
    if sensor.gives != encoder.reads:
        return [Violation("encoder", name_of("encoder", encoder),
                          f"reads {encoder.reads}; sensor={name_of('sensor', sensor)} gives {sensor.gives}")]  # fmt: skip
    bad = list(encoder.check_frame(task.frame_shape))
    bad += sensor.check_frame(task.frame_shape)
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
    if sensor.record and run.checkpoint_every is not None:
        bad.append(Violation("sensor.record", True, "cannot resume a recording: drop checkpoint_every, or record a "
                                                    "run without checkpoints"))  # fmt: skip
    if run.video and sensor.gives != "events":
        bad.append(Violation("video", run.video, f"films address events; sensor={name_of('sensor', sensor)} gives {sensor.gives}"))
    if task.physics_dt and not is_multiple(run.control_s, task.physics_dt):
        bad.append(Violation("task.physics_dt", task.physics_dt, f"must divide control_dt={run.control_dt} ms"))
    bad += synapse.check_timing(run.dt, run.checkpoint_every, run.device == "standalone")
    return bad
