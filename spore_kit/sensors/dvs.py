"""Event camera (DVS) emulated from rendered frames.

Two models, selected by `model`:

- "log" (default): per-pixel log-intensity reference, L = ln(I + log_eps) with I in gray
  levels 0..255. Each frame, a pixel whose L moved n contrast thresholds C from its reference
  emits n events of that polarity and its reference moves by n*C. Event times interpolate the
  crossings linearly between the two frames, so counts barely depend on the frame rate.
- "gazebo_plugin": the paper-era Gazebo DVS plugin (gazebo_dvs_plugin after commit 69211a8):
  8-bit linear intensity, per-pixel reference updated only where an event fired (it snaps to
  the current value), strictly-greater threshold, at most one event per pixel per frame, all
  events stamped with the frame's time.

Polarity is +1 (ON, brighter) or -1 (OFF). The first frame only sets the reference; a still
scene gives no events.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator

import numpy as np

from spore_kit.errors import Violation, choice_error
from spore_kit.registry import register
from spore_kit.schema import Schema, positive
from spore_kit.sensors.base import NO_EVENTS, Events, Sensor

__all__ = ["DVS", "EventCamera"]

MODELS = ("log", "gazebo_plugin")


@register("sensor", "dvs")
@dataclasses.dataclass(frozen=True)
class DVS(Schema):
    """Configuration of the emulated event camera."""

    model: str = "log"
    contrast_threshold: float = 0.2  # log model: C, in units of ln intensity
    log_eps: float = 1.0  # log model: L = ln(I + log_eps)
    intensity_threshold: int = 10  # gazebo_plugin model: gray levels (the plugin README's 10)

    def check(self) -> Iterator[Violation]:
        if self.model not in MODELS:
            yield choice_error("model", self.model, MODELS)
        yield from positive(self, "contrast_threshold", "log_eps")
        if not 0 <= self.intensity_threshold < 255:
            yield Violation("intensity_threshold", self.intensity_threshold, "must be in [0, 255)")

    def build(self) -> "EventCamera":
        return EventCamera(self)


class EventCamera(Sensor):
    """Stateful DVS emulator: `reset(frame)`, then `events(frame, t0, t1)` per frame."""

    def __init__(self, cfg: DVS):
        self.cfg = cfg
        self.reference: np.ndarray | None = None
        self.previous: np.ndarray | None = None

    def _level(self, frame: np.ndarray) -> np.ndarray:
        if self.cfg.model == "log":
            return np.log(frame.astype(np.float64) + self.cfg.log_eps)
        return np.clip(np.rint(frame), 0, 255).astype(np.int16)  # uint8 image, signed to subtract

    def reset(self, frame: np.ndarray, rng: np.random.Generator | None = None) -> None:
        """The first frame only initialises the per-pixel reference (no noise: `rng` unused)."""
        self.reference = self._level(frame)
        self.previous = self.reference.copy()

    def events(self, frame: np.ndarray, t0_s: float, t1_s: float) -> Events:
        """Events between the previous frame (time t0_s) and `frame` (time t1_s)."""
        if self.reference is None:
            raise RuntimeError("EventCamera.events called before reset(frame)")
        level = self._level(frame)
        if self.cfg.model == "log":
            ev = self._log_events(level, t0_s, t1_s)
        else:
            ev = self._gazebo_events(level, t1_s)
        self.previous = level
        return ev

    def _log_events(self, level: np.ndarray, t0_s: float, t1_s: float) -> Events:
        c = self.cfg.contrast_threshold
        # flat views: 1-D indexing is much cheaper than (row, column) fancy indexing
        ref, cur_all, prev_all = self.reference.reshape(-1), level.reshape(-1), self.previous.reshape(-1)
        delta = cur_all - ref
        n = (np.abs(delta) / c).astype(np.int64)  # floor: the argument is >= 0
        pixels = np.flatnonzero(n)
        if pixels.size == 0:  # the common case of a still or slow scene
            return NO_EVENTS
        counts, sign = n[pixels], np.sign(delta[pixels])
        ref0 = ref[pixels]  # the reference before this frame
        ref[pixels] = ref0 + sign * counts * c
        # the j-th event of a pixel (j = 1..n) crosses ref0 + sign*j*C; interpolate its time
        if counts.max() > 1:
            rep = np.repeat(np.arange(pixels.size), counts)
            j = np.arange(rep.size) - np.repeat(np.cumsum(counts) - counts, counts) + 1
            pixels, sign, crossing = pixels[rep], sign[rep], ref0[rep] + sign[rep] * j * c
        else:
            crossing = ref0 + sign * c
        prev, cur = prev_all[pixels], cur_all[pixels]
        span = np.where(cur != prev, cur - prev, 1.0)
        frac = np.clip((crossing - prev) / span, 0.0, 1.0)
        y, x = np.divmod(pixels, level.shape[1])
        return Events(x, y, sign.astype(np.int8), t0_s + frac * (t1_s - t0_s))

    def _gazebo_events(self, level: np.ndarray, t1_s: float) -> Events:
        thr = self.cfg.intensity_threshold
        diff = level - self.reference  # the plugin's saturating uint8 differences, signed
        on, off = diff > thr, -diff > thr
        self.reference[on | off] = level[on | off]  # ref += pos where fired, ref -= neg where fired
        ys, xs = np.nonzero(on | off)
        pol = np.where(on[ys, xs], 1, -1).astype(np.int8)
        return Events(xs, ys, pol, np.full(xs.size, t1_s))
