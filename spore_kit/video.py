"""`run.mp4`: what the agent does, side by side: the scene, the camera frame, the DVS events
and the motor activity, during chosen windows of simulated time (e.g. before and after learning).

A video frame every 1/fps simulated seconds shows the scene and camera frame at that moment,
the events of the frames since the last video frame (ON green, OFF red) and a raster of the
motor neurons' spike counts per control interval over the last second.
"""

from __future__ import annotations

import os
from pathlib import Path

import cv2
import numpy as np

from spore_kit.sensors.base import Events

__all__ = ["VideoRecorder"]

PANEL = 192  # pixels per panel side
KEY = 18  # pixels of the key under the panels (DVS polarity colours, the raster's rows)


def _fit(image: np.ndarray) -> np.ndarray:
    """An RGB uint8 image scaled (nearest, aspect kept) and padded into a PANEL x PANEL square."""
    h, w = image.shape[:2]
    scale = PANEL / max(h, w)
    resized = cv2.resize(image, (max(1, round(w * scale)), max(1, round(h * scale))), interpolation=cv2.INTER_NEAREST)
    panel = np.zeros((PANEL, PANEL, 3), np.uint8)
    top, left = (PANEL - resized.shape[0]) // 2, (PANEL - resized.shape[1]) // 2
    panel[top : top + resized.shape[0], left : left + resized.shape[1]] = resized
    return panel


class VideoRecorder:
    """Collects control intervals inside `windows` [(start_s, end_s), ...] and writes an MP4."""

    def __init__(self, path: str | Path, windows: list[tuple[float, float]], interval_s: float, n_motor: int,
                 frame_shape: tuple[int, int], fps: int = 25):  # fmt: skip
        self.path = Path(path)
        self.windows, self.interval_s, self.fps = windows, interval_s, fps
        self.every = max(1, round(1 / (fps * interval_s)))  # control intervals per video frame
        self.events = np.zeros((*frame_shape, 3), np.uint8)
        self.raster = np.zeros((n_motor, max(1, round(1 / interval_s))), np.float32)
        self.n = 0
        self._tmp = self.path.with_name(f".{self.path.name}.tmp.mp4")
        self.writer = None

    def _inside(self, t_s: float) -> bool:
        return any(start - 1e-9 <= t_s < end - 1e-9 for start, end in self.windows)

    def add(self, t_s: float, task, frame: np.ndarray, events: Events, motor_spikes: np.ndarray) -> None:
        """One control interval starting at t_s: its frame, its events, the motor spikes it acted on."""
        self.raster = np.roll(self.raster, -1, axis=1)
        self.raster[:, -1] = motor_spikes.sum(axis=0)
        if not self._inside(t_s):
            return
        if len(events):
            on = events.polarity > 0
            self.events[events.y[on], events.x[on], 1] = 255
            self.events[events.y[~on], events.x[~on], 2] = 255
        self.n += 1
        if self.n % self.every == 0:
            self._write(t_s + self.interval_s, task, frame)
            self.events[:] = 0

    def _write(self, t_s: float, task, frame: np.ndarray) -> None:
        scene = task.scene(PANEL)
        gray = np.clip(frame, 0, 255).astype(np.uint8)
        peak = max(float(self.raster.max()), 1.0)
        raster = (255 * self.raster / peak).astype(np.uint8)
        panels = [
            _fit(scene[:, :, ::-1]) if scene is not None else np.zeros((PANEL, PANEL, 3), np.uint8),
            _fit(cv2.cvtColor(gray, cv2.COLOR_GRAY2BGR)),
            _fit(self.events),
            cv2.resize(cv2.applyColorMap(raster, cv2.COLORMAP_INFERNO), (PANEL, PANEL), interpolation=cv2.INTER_NEAREST),
        ]
        key = np.zeros((KEY, PANEL * len(panels), 3), np.uint8)
        image = np.vstack([np.zeros((24, PANEL * len(panels), 3), np.uint8), np.hstack(panels), key])
        for i, name in enumerate(("scene", "camera", "DVS events", "motor neurons, last 1 s")):
            cv2.putText(image, name, (i * PANEL + 4, 16), cv2.FONT_HERSHEY_SIMPLEX, 0.42, (255, 255, 255), 1)
        cv2.putText(image, f"t = {t_s:8.2f} s", (4, 24 + PANEL - 6), cv2.FONT_HERSHEY_SIMPLEX, 0.42, (255, 255, 0), 1)
        bottom = 24 + PANEL + KEY - 6
        for text, x, colour in (("ON (brighter)", 2 * PANEL + 4, (0, 255, 0)), ("OFF", 2 * PANEL + 112, (0, 0, 255)),
                                (f"rows: neuron 0-{self.raster.shape[0] - 1}, top down", 3 * PANEL + 4, (255, 255, 255))):
            cv2.putText(image, text, (x, bottom), cv2.FONT_HERSHEY_SIMPLEX, 0.38, colour, 1)  # fmt: skip
        if self.writer is None:
            self.writer = cv2.VideoWriter(str(self._tmp), cv2.VideoWriter_fourcc(*"mp4v"), self.fps,
                                          (image.shape[1], image.shape[0]))  # fmt: skip
        self.writer.write(image)

    def close(self) -> Path | None:
        """Finish the file (renamed into place only when complete); None if nothing was recorded."""
        if self.writer is None:
            return None
        self.writer.release()
        self.writer = None
        os.replace(self._tmp, self.path)
        return self.path
