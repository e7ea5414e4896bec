"""A recorded event stream as the sensor: `sensor=recorded sensor.path=...` replays a
recording (`event_files.read_events`: a run's `events/`, a tonic `.npy`, an AEDAT4 file) as the
network's input, open loop: each control interval gets the recording's events of that interval,
whatever the task renders. A recording of spore-kit's own DVS replayed on the run that recorded
it (same task, seed and network) gives the same input spikes, step for step.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator
from pathlib import Path

import numpy as np

from spore_kit.errors import Violation
from spore_kit.registry import register
from spore_kit.schema import Schema
from spore_kit.sensors.base import Events, Sensor, SensorConfig
from spore_kit.sensors.event_files import RecordingError, read_events

__all__ = ["Recorded", "RecordedEvents"]


@register("sensor", "recorded")
@dataclasses.dataclass(frozen=True)
class Recorded(Schema, SensorConfig):
    """Configuration of a replayed recording."""

    path: str = ""  # a run's events/ directory, a tonic .npy (sensor_size in <name>.json beside it) or an .aedat4 file

    def check(self) -> Iterator[Violation]:
        if not self.path:
            yield Violation("path", self.path, "is required: a recording (events/ of a run, a tonic .npy or an .aedat4 file)")
            return
        try:
            read_events(self.path)
        except RecordingError as err:  # the file, when it is not the one configured (a part of events/)
            same = err.file.resolve() == Path(self.path).resolve()
            yield Violation("path", self.path, err.problem if same else str(err))

    def check_frame(self, shape: tuple[int, int]) -> Iterator[Violation]:
        """The recording's sensor must be the task's camera (height, width)."""
        rec = read_events(self.path)
        if (rec.height, rec.width) != tuple(shape):
            yield Violation("sensor.path", self.path, f"was recorded by a {rec.width} x {rec.height} sensor; the task's "
                                               f"camera is {shape[1]} x {shape[0]}")  # fmt: skip

    def build(self) -> "RecordedEvents":
        return RecordedEvents(self.path)


class RecordedEvents(Sensor):
    """Hands out the recording's events interval by interval (times in us, as recorded); a
    checkpoint keeps its path, not its events."""

    def __init__(self, path: str):
        self.path, self.recording = path, read_events(path)

    def __getstate__(self) -> dict:
        return {"path": self.path}

    def __setstate__(self, state: dict) -> None:
        self.__init__(state["path"])

    def reset(self, frame: np.ndarray, rng: np.random.Generator | None = None) -> None:
        """Nothing to start: the recording holds every event."""

    def events(self, frame: np.ndarray, t0_s: float, t1_s: float) -> Events:
        """The recorded events with t0 <= t < t1 (in whole us)."""
        return self.recording.between(round(t0_s * 1e6), round(t1_s * 1e6))
