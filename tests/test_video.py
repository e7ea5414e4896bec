"""`video=true`: run.mp4 of the chosen windows, with the four panels, for both tasks."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from spore_kit.errors import ConfigError
from spore_kit.experiment import run_experiment, video_windows
from spore_kit.video import KEY, PANEL


def _frames(path) -> list[np.ndarray]:
    cap = cv2.VideoCapture(str(path))
    frames = []
    while True:
        ok, frame = cap.read()
        if not ok:
            return frames
        frames.append(frame)


@pytest.mark.parametrize("task", [pytest.param("reaching", marks=pytest.mark.slow), "lane_following"])
def test_video_films_the_first_and_last_window(tmp_path, compose_config, task):
    run, groups = compose_config([f"task={task}", "duration=2", "metrics_bin=1", "snapshot_every=1", "progress=false",
                                  "device=standalone", "video=true", "video_window=0.4"])  # fmt: skip
    assert video_windows(run) == [(0.0, 0.4), (1.6, 2.0)]
    run_experiment(run, out_dir=tmp_path, **groups)
    frames = _frames(tmp_path / "run.mp4")
    assert len(frames) == 2 * 0.4 * run.video_fps  # one video frame per 1/fps s inside the windows
    assert frames[0].shape == (24 + PANEL + KEY, 4 * PANEL, 3)
    scene, camera = frames[-1][24 : 24 + PANEL, :PANEL], frames[-1][24 : 24 + PANEL, PANEL : 2 * PANEL]
    assert scene.std() > 5 and camera.std() > 5  # rendered pictures, not blank panels
    assert not list(tmp_path.glob(".run.mp4*"))  # the temp file was renamed into place


def test_video_starts_outside_the_run_are_refused(compose_config):
    with pytest.raises(ConfigError, match="video_starts"):
        compose_config(["duration=10", "video_starts=[0,12]"])
