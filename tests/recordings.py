"""A small labelled recording for the tests: two classes of Poisson events on an 8 x 8 sensor."""

from __future__ import annotations

import functools
import json
import tempfile
from pathlib import Path

import numpy as np

from spore_kit.sensors.event_files import EVENTS_DTYPE

SIZE = 8


def labelled_recording(directory: Path, seconds: int = 20, rate_hz: float = 30.0, seed: int = 0) -> Path:
    """`rec.npy` and `rec.json` in `directory`: 1 s of label 0 (events on the left half, both
    polarities, `rate_hz` per pixel), 0.5 s unlabelled and silent, 1 s of label 1 (the right
    half), ...; returns the .npy's path."""
    rng = np.random.default_rng(seed)
    parts, labels, t_us, label = [], [], 0, 0
    while t_us < seconds * 1_000_000:
        x, y = np.meshgrid(np.arange(SIZE // 2) + label * SIZE // 2, np.arange(SIZE))
        n = rng.poisson(rate_hz, x.size)  # per pixel in the labelled second
        part = np.zeros(n.sum(), EVENTS_DTYPE)
        part["x"], part["y"] = np.repeat(x.ravel(), n), np.repeat(y.ravel(), n)
        part["t"], part["p"] = t_us + rng.integers(0, 1_000_000, n.sum()), rng.random(n.sum()) < 0.5
        parts.append(np.sort(part, order="t"))
        labels.append([t_us, t_us + 1_000_000, label])
        t_us, label = t_us + 1_500_000, 1 - label
    path = Path(directory) / "rec.npy"
    np.save(path, np.concatenate(parts))
    path.with_suffix(".json").write_text(json.dumps({"sensor_size": [SIZE, SIZE, 2], "labels": labels}))
    return path


@functools.cache
def sample() -> Path:
    """One labelled recording per test process (a temporary directory)."""
    return labelled_recording(Path(tempfile.mkdtemp(prefix="sk_recording_")))


def inputs(option: str) -> list[str]:
    """The overrides an option needs that has no default: a recording to replay."""
    return [f"sensor.path={sample()}"] if option in ("labelled_recording", "recorded") else []
