"""Address events in the field's file formats: written as tonic's structured arrays, read from
those or from AEDAT4 (iniVation's format, through the `aedat` decoder).

A run with `sensor.record=true` writes `events/` in its output directory: part files
`part-<first control step>.npy`, one per metrics bin, each a structured array of tonic's dtype
(x, y int16; t int64 in microseconds; p bool, True = ON), and `meta.json` (`sensor_size`
[width, height, 2] as tonic's transforms take it, `dt_us`, the network step). `np.load` reads a
part, `read_events` the whole recording.

Time stamps in microseconds keep each event in the network step the live encoder put it in:
t_us is the event's time rounded to 1 us, kept at least 1 us inside its step's bounds, so that a
replay (`sensor=recorded`), or tonic's `ToFrame(time_window=dt_us, start_time=0)`, bins it
exactly as the run did.
"""

from __future__ import annotations

import dataclasses
import functools
import json
import os
from pathlib import Path

import numpy as np

from spore_kit.encoders.binning import event_steps
from spore_kit.runtime.tables import PartedTable, replacing, write_text
from spore_kit.sensors.base import NO_EVENTS, Events

__all__ = ["EVENTS_DTYPE", "EventWriter", "Recording", "RecordingError", "read_events"]

EVENTS_DTYPE = np.dtype([("x", np.int16), ("y", np.int16), ("t", np.int64), ("p", bool)])  # tonic's events_struct
META = "meta.json"


class RecordingError(ValueError):
    """A recording cannot be replayed: one line naming the file and the problem."""

    def __init__(self, file: str | os.PathLike, problem: str):
        self.file, self.problem = Path(file), problem
        super().__init__(f"{file}: {problem}")


class EventWriter:
    """Records every control interval's events into `directory` (a loop recorder, as
    `video.VideoRecorder`): one part file per `every` control intervals, written atomically."""

    def __init__(self, directory: str | Path, frame_shape: tuple[int, int], dt_s: float, interval_s: float,
                 every: int):  # fmt: skip
        self.directory = Path(directory)
        self.dt_us, self.interval_us = round(dt_s * 1e6), round(interval_s * 1e6)
        if abs(self.dt_us - dt_s * 1e6) > 1e-6 or self.interval_us % self.dt_us:
            raise ValueError(f"recording events needs a network step of whole microseconds (dt={dt_s * 1e3:g} ms)")
        self.dt_s, self.steps, self.every = dt_s, self.interval_us // self.dt_us, every
        self.height, self.width = frame_shape
        self.parts: list[np.ndarray] = []
        self.first = 0  # the control step of the part being collected
        self.n = 0
        self.files = PartedTable(self.directory, ".npy")
        self.files.keep(below=0)  # a new run replaces an old recording whole
        write_text(self.directory / META, json.dumps({"format": "tonic", "sensor_size": [self.width, self.height, 2],
                                                      "t_unit": "us", "dt_us": self.dt_us}, indent=2) + "\n")  # fmt: skip

    def add(self, t_s: float, task, frame: np.ndarray, events: Events, motor_spikes: np.ndarray) -> None:
        """The events of the control interval starting at t_s, stamped in microseconds."""
        if len(events):
            t_s_events = np.asarray(events.t_s, np.float64)
            step = event_steps(t_s_events, t_s, self.dt_s, self.steps)  # the encoder's binning, exactly
            start_us = self.n * self.interval_us + step * self.dt_us
            t_us = np.clip(np.rint(t_s_events * 1e6).astype(np.int64), start_us + 1, start_us + self.dt_us - 1)
            part = np.empty(len(events), EVENTS_DTYPE)
            part["x"], part["y"], part["t"], part["p"] = events.x, events.y, t_us, np.asarray(events.polarity) > 0
            self.parts.append(part[np.argsort(t_us, kind="stable")])
        self.n += 1
        if self.n - self.first == self.every:
            self.flush()

    def flush(self) -> None:
        """Write the events collected since the last part (a part with none is not written)."""
        if self.parts:
            with replacing(self.files.part(self.first)) as tmp, open(tmp, "wb") as f:
                np.save(f, np.concatenate(self.parts))  # to the handle: np.save would append .npy to tmp's name
        self.parts, self.first = [], self.n

    def close(self) -> None:
        self.flush()


@dataclasses.dataclass(frozen=True)
class Recording:
    """A checked recording: events sorted by time, inside the sensor; `labels` from its metadata."""

    events: np.ndarray  # EVENTS_DTYPE
    width: int
    height: int
    labels: tuple = ()

    def between(self, t0_us: int, t1_us: int) -> Events:
        """The events with t0_us <= t < t1_us, with times in s."""
        lo, hi = np.searchsorted(self.events["t"], [t0_us, t1_us])
        if lo == hi:
            return NO_EVENTS
        part = self.events[lo:hi]
        return Events(part["x"].astype(np.int64), part["y"].astype(np.int64), np.where(part["p"], 1, -1).astype(np.int8),
                      part["t"] * 1e-6)  # fmt: skip


def read_events(path: str | os.PathLike) -> Recording:
    """A recording: an `events/` directory of part files (with `meta.json`), one tonic `.npy`
    (with `<name>.json` beside it holding `sensor_size`), or an `.aedat4` file (its first
    event stream; `<name>.json` beside it is optional). The metadata may hold `labels`
    (`task=labelled_recording`). Checked: the dtype, addresses inside the sensor, times sorted
    and >= 0.

    Raises:
        RecordingError: one line naming the file and what is wrong with it.
    """
    path = Path(path)
    if not path.exists():
        raise RecordingError(path, "no such file or directory")
    path = path.resolve()
    files = [path, *(sorted(path.iterdir()) if path.is_dir() else [path.with_suffix(".json")])]
    return _read(path, tuple((f.name, f.stat().st_mtime_ns, f.stat().st_size) for f in files if f.exists()))


@functools.lru_cache(maxsize=4)
def _read(path: Path, version: tuple) -> Recording:
    """Read once per version of the files (a schema's check and its build both read them)."""
    if path.suffix == ".aedat4":  # labels, if any, in <name>.json beside it
        labels_path = path.with_suffix(".json")
        events, (width, height) = _read_aedat4(path), _aedat4_size(path)
        meta = _read_meta(labels_path, path) if labels_path.exists() else {}
    else:
        meta_path = path / META if path.is_dir() else path.with_suffix(".json")
        meta = _read_meta(meta_path, path)
        files = sorted(path.glob("part-*.npy")) if path.is_dir() else [path]
        parts = [_read_npy(f) for f in files]
        events = np.concatenate(parts) if parts else np.empty(0, EVENTS_DTYPE)
        size_ = meta.get("sensor_size")
        if not (isinstance(size_, list) and len(size_) in (2, 3) and all(isinstance(v, int) and v > 0 for v in size_)):
            raise RecordingError(meta_path, f"sensor_size must be [width, height, 2] (positive integers), not {size_!r}")
        width, height = size_[:2]
    _check(events, width, height, path)
    return Recording(events, int(width), int(height), tuple(tuple(label) for label in meta.get("labels", ())))


def _read_meta(meta_path: Path, path: Path) -> dict:
    if not meta_path.exists():
        raise RecordingError(path, f"no {meta_path.name} beside it, which gives the sensor's size "
                             f"({{\"sensor_size\": [width, height, 2]}})")  # fmt: skip
    try:
        meta = json.loads(meta_path.read_text())
    except (OSError, ValueError) as err:
        raise RecordingError(meta_path, f"not readable JSON ({str(err).splitlines()[0]})") from err
    if not isinstance(meta, dict):
        raise RecordingError(meta_path, f"must hold a JSON object, not {type(meta).__name__}")
    return meta


def _read_npy(path: Path) -> np.ndarray:
    """One tonic .npy: a structured array with x, y, t (integers, us) and p (bool or 0/1)."""
    try:
        events = np.load(path, allow_pickle=False)
    except (OSError, ValueError, EOFError) as err:
        raise RecordingError(path, f"not a numpy .npy file ({str(err).splitlines()[0]})") from err
    names = events.dtype.names or ()
    if set(names) != set(EVENTS_DTYPE.names) or events.ndim != 1:
        raise RecordingError(path, f"dtype {events.dtype} is not tonic's events (a 1-d structured array with fields "
                             f"x, y, t, p)")  # fmt: skip
    if not all(np.issubdtype(events.dtype[n], np.integer) or events.dtype[n] == bool for n in names):
        raise RecordingError(path, f"dtype {events.dtype}: x, y, t and p must be integers (t in us; p bool or 0/1)")
    if events.dtype["p"] != bool and events.size and not np.isin(events["p"], (0, 1)).all():
        raise RecordingError(path, f"polarity p must be 0 (OFF) or 1 (ON); it holds {np.unique(events['p'])[:5]}")
    out = np.empty(events.size, EVENTS_DTYPE)
    for name in EVENTS_DTYPE.names:
        out[name] = events[name]
    return out


def _read_aedat4(path: Path) -> np.ndarray:
    import aedat  # the `events` extra

    try:
        packets = [p["events"] for p in aedat.Decoder(str(path)) if "events" in p and p["stream_id"] == 0]
    except (OSError, RuntimeError, ValueError) as err:
        raise RecordingError(path, f"not a readable AEDAT4 file ({str(err).splitlines()[0]})") from err
    out = np.empty(sum(p.size for p in packets), EVENTS_DTYPE)
    at = 0
    for p in packets:
        part = out[at : at + p.size]
        part["x"], part["y"], part["t"], part["p"] = p["x"], p["y"], p["t"].astype(np.int64), p["on"]
        at += p.size
    return out


def _aedat4_size(path: Path) -> tuple[int, int]:
    import aedat

    streams = aedat.Decoder(str(path)).id_to_stream()
    stream = streams.get(0)
    if stream is None or stream.get("type") != "events":
        raise RecordingError(path, f"its stream 0 is not an event stream ({stream!r})")
    return int(stream["width"]), int(stream["height"])


def _check(events: np.ndarray, width: int, height: int, path: Path) -> None:
    """Addresses inside the sensor, times >= 0 and sorted: the first offender named."""
    for name, size in (("x", width), ("y", height)):
        bad = np.flatnonzero((events[name] < 0) | (events[name] >= size))
        if bad.size:
            i = int(bad[0])
            raise RecordingError(path, f"event {i} has {name}={events[name][i]}, outside the {width} x {height} sensor")
    if events.size and events["t"][0] < 0:
        raise RecordingError(path, f"event 0 has t={events['t'][0]} us, before 0")
    back = np.flatnonzero(np.diff(events["t"]) < 0)
    if back.size:
        i = int(back[0]) + 1
        raise RecordingError(path, f"times are not sorted: event {i} at t={events['t'][i]} us comes after "
                             f"t={events['t'][i - 1]} us")  # fmt: skip
