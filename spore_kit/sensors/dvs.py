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

The log model's per-frame work is compiled (`log_crossings.pyx`). Polarity is +1 (ON,
brighter) or -1 (OFF). The first frame only sets the reference; a still scene gives no events.

`noise` (log model) adds a real camera's imperfections after v2e's model (Hu et al. 2021), all
off by default: per-pixel threshold mismatch, background shot noise, leak events, a refractory
period and the photoreceptor's low-pass. Per frame: low-pass, leak, crossings, shot noise, then
the refractory period over all of them. Where v2e differs: its low-pass is two stages whose
bandwidth grows with intensity; here it is one stage at `cutoff_hz`, L_f += (1 - exp(-dt/tau))
* (L - L_f), tau = 1/(2 pi cutoff_hz), whose step response has a closed form (the tests).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterator
from typing import Literal

import numpy as np

from spore_kit.errors import Violation
from spore_kit.registry import register
from spore_kit.schema import Schema, nonnegative, positive
from spore_kit.sensors.base import NO_EVENTS, Events, Sensor, SensorConfig
from spore_kit.sensors.log_crossings import level_events, log_events, refractory_keep

__all__ = ["DVS", "DVSNoise", "EventCamera"]



@dataclasses.dataclass(frozen=True)
class DVSNoise(Schema):
    """A real event camera's imperfections (v2e's model); zero everywhere: the ideal DVS."""

    threshold_sigma: float = 0.0  # s.d. of each pixel's ON and OFF thresholds around C (ln units), drawn once per run, at least 0.01
    shot_rate_hz: float = 0.0  # background events per pixel and s, half ON, half OFF (Poisson); each resets its pixel's reference
    leak_rate_hz: float = 0.0  # ON events per pixel and s on a still scene: the reference leaks down by its ON threshold times this per s
    refractory_s: float = 0.0  # s after an event in which its pixel emits none (its reference still moves)
    cutoff_hz: float = 0.0  # photoreceptor bandwidth: a first-order low-pass of the log intensity at this corner frequency; 0: none

    def check(self) -> Iterator[Violation]:
        yield from nonnegative(self, "threshold_sigma", "shot_rate_hz", "leak_rate_hz", "refractory_s", "cutoff_hz")

    @property
    def on(self) -> bool:
        return any(v > 0 for v in dataclasses.astuple(self))


@register("sensor", "dvs")
@dataclasses.dataclass(frozen=True)
class DVS(Schema, SensorConfig):
    """Configuration of the emulated event camera."""

    model: Literal["log", "gazebo_plugin"] = "log"  # log: events at log-intensity crossings of C; gazebo_plugin: the paper-era plugin's gray-level differences
    contrast_threshold: float = 0.2  # log model: C, in units of ln intensity
    log_eps: float = 1.0  # log model: L = ln(I + log_eps)
    intensity_threshold: int = 10  # gazebo_plugin model: gray levels (the plugin README's 10)
    noise: DVSNoise = dataclasses.field(default_factory=DVSNoise)  # log model: a real camera's imperfections, off by default
    record: bool = False  # write the run's events to events/ in tonic's format (sensors/event_files.py)

    def check(self) -> Iterator[Violation]:
        if self.noise.on and self.model != "log":
            yield Violation("noise", "on", f"is a log model's; model={self.model!r} has none")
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
        if self.cfg.model == "log":  # the C library's log, the kernel's (numpy's SIMD log differs by ulps on some CPUs)
            shifted = (np.asarray(frame, np.float64) + self.cfg.log_eps).reshape(-1)
            return np.fromiter(map(math.log, shifted.tolist()), np.float64, shifted.size).reshape(np.shape(frame))
        return np.clip(np.rint(frame), 0, 255).astype(np.int16)  # uint8 image, signed to subtract

    def reset(self, frame: np.ndarray, rng: np.random.Generator | None = None) -> None:
        """The first frame only initialises the per-pixel reference; with noise, `rng` draws
        the pixels' thresholds now and the noise events later (the ideal DVS draws nothing)."""
        self.reference = self._level(frame)
        self.previous = self.reference.copy()  # the log model's levels of the last frame, and its gray levels
        self.previous_gray = np.array(frame, np.float64).reshape(-1)
        noise, c, n = self.cfg.noise, self.cfg.contrast_threshold, self.reference.size
        self.rng = rng
        if noise.on and rng is None:
            raise ValueError("a noisy DVS needs its generator: reset(frame, rng)")
        if noise.threshold_sigma > 0:  # v2e: N(C, sigma), clipped at 0.01
            self.c_on, self.c_off = (np.maximum(0.01, c + noise.threshold_sigma * rng.standard_normal(n)) for _ in "on")
        else:
            self.c_on = self.c_off = np.full(n, c)
        if noise.leak_rate_hz > 0:  # the pixels' leak phases, uniform: no synchronous leak events
            self.reference -= rng.uniform(0.0, 1.0, self.reference.shape) * self.c_on.reshape(self.reference.shape)
        self.last_event_s = np.full(n, -np.inf)  # each pixel's last emitted event, for the refractory period

    def events(self, frame: np.ndarray, t0_s: float, t1_s: float) -> Events:
        """Events between the previous frame (time t0_s) and `frame` (time t1_s)."""
        if self.reference is None:
            raise RuntimeError("EventCamera.events called before reset(frame)")
        if self.cfg.model == "log":
            return self._log_events(frame, t0_s, t1_s)
        return self._gazebo_events(self._level(frame), t1_s)

    def _log_events(self, frame: np.ndarray, t0_s: float, t1_s: float) -> Events:
        """Compiled (`log_crossings`, which also updates `reference` and `previous`): numpy's
        per-call overhead on 4096 pixels and ~600 events per frame was most of lane
        following's sensor time."""
        gray = np.ascontiguousarray(frame if frame.dtype in (np.float32, np.float64) else frame.astype(np.float64))
        noise, ref, prev, width = self.cfg.noise, self.reference.reshape(-1), self.previous.reshape(-1), frame.shape[1]
        if noise.leak_rate_hz > 0:
            ref -= self.c_on * (noise.leak_rate_hz * (t1_s - t0_s))
        if noise.cutoff_hz > 0:  # prev holds the low-passed levels
            gain = -math.expm1(-(t1_s - t0_s) * 2 * math.pi * noise.cutoff_hz)
            level = prev + gain * (self._level(gray).reshape(-1) - prev)
            events = level_events(level, ref, prev, self.c_on, self.c_off, width, t0_s, t1_s)
        else:
            events = log_events(gray.reshape(-1), ref, prev, self.previous_gray, self.cfg.log_eps, self.c_on,
                                self.c_off, width, t0_s, t1_s)  # fmt: skip
        if noise.shot_rate_hz > 0:
            events = self._shot_noise(events, width, t0_s, t1_s)
        if noise.refractory_s > 0:
            x, y, _, t_s = events
            pixel = y * width + x
            keep = refractory_keep(pixel, t_s, np.argsort(t_s, kind="stable"), self.last_event_s, noise.refractory_s)
            events = tuple(a[keep] for a in events)
        return Events(*events) if events[0].size else NO_EVENTS

    def _shot_noise(self, events, width: int, t0_s: float, t1_s: float):
        """Poisson background events of `shot_rate_hz` per pixel, half ON, at uniform times in
        the interval, appended to `events`; a pixel that fires one takes its present level as
        its reference (v2e)."""
        rng, ref = self.rng, self.reference.reshape(-1)
        per_pixel = rng.poisson(self.cfg.noise.shot_rate_hz * (t1_s - t0_s), ref.size)
        pixels = np.repeat(np.arange(ref.size), per_pixel)
        ref[pixels] = self.previous.reshape(-1)[pixels]
        polarity = np.where(rng.random(pixels.size) < 0.5, 1, -1).astype(np.int8)
        times = t0_s + rng.random(pixels.size) * (t1_s - t0_s)
        shot = (pixels % width, pixels // width, polarity, times)
        return tuple(np.concatenate([a, b]) for a, b in zip(events, shot))

    def _gazebo_events(self, level: np.ndarray, t1_s: float) -> Events:
        thr = self.cfg.intensity_threshold
        diff = level - self.reference  # the plugin's saturating uint8 differences, signed
        on, off = diff > thr, -diff > thr
        self.reference[on | off] = level[on | off]  # ref += pos where fired, ref -= neg where fired
        ys, xs = np.nonzero(on | off)
        pol = np.where(on[ys, xs], 1, -1).astype(np.int8)
        return Events(xs, ys, pol, np.full(xs.size, t1_s))
