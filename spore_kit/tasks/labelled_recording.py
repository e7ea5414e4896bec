"""Learning from a labelled recording, open loop: pattern matching (`task=pattern_matching`'s
readout and reward) on recorded address events, e.g. a gesture or an object seen by a real
event camera. No robot: the input is the recording (`sensor=recorded`), the task only reads the
labels of its metadata.

## Input
The recording's events (`sensor=recorded`, the same `path`); the task's frame is blank, of the
recording's sensor size.

## Labels
`labels` in the recording's metadata (`meta.json` of an `events/` directory, `<name>.json` of
a tonic `.npy`): [[t_start_us, t_end_us, label], ...], sorted and apart, label an integer from
0; time outside every interval is unlabelled.

## Action and reward
Spike counts of the readout groups (`decoder=groups`, one group per label); during label k:
sigmoid(reward_scale*(carry - reward_threshold_hz)) if group k's rate over the last `window_s`
leads with carry = its rate minus the second highest (`pattern_matching.pattern_reward`); 0
otherwise and when unlabelled. The window is cleared when the label changes.

## Version history
- v0: first version.
"""

from __future__ import annotations

import collections
import dataclasses
from collections.abc import Iterator
from typing import ClassVar

import numpy as np

from spore_kit.errors import Violation
from spore_kit.registry import register
from spore_kit.schema import Schema, nonnegative, positive
from spore_kit.sensors.event_files import RecordingError, read_events
from spore_kit.tasks.base import StepResult, Task, TaskConfig
from spore_kit.tasks.pattern_matching import GroupWindow, pattern_reward

__all__ = ["LabelledRecording", "LabelledRecordingTask"]


@register("task", "labelled_recording")
@dataclasses.dataclass(frozen=True)
class LabelledRecording(Schema, TaskConfig):
    """Configuration of the labelled-recording task (times in s, rates in Hz)."""

    performance: ClassVar[str] = "reward_mean"  # the raw task reward, mean per bin
    action: ClassVar[str] = "group_counts"
    hand_wired: ClassVar[bool] = False  # no map from pixels to labels is known before learning

    path: str = ""  # the recording, the sensor's (conf: ${sensor.path}), whose metadata holds the labels
    window_s: float = 0.5  # s, window of the group rates the reward reads
    reward_scale: float = 0.2  # 1/Hz
    reward_threshold_hz: float = 25.0  # Hz, carry at which the reward is one half

    def check(self) -> Iterator[Violation]:
        yield from positive(self, "window_s")
        yield from nonnegative(self, "reward_scale")
        if not self.path:
            yield Violation("path", self.path, "is required: a recording with labels in its metadata")
            return
        try:
            labels = read_events(self.path).labels
        except RecordingError as err:
            yield Violation("path", self.path, str(err))
            return
        if not labels:
            yield Violation("path", self.path, "has no labels in its metadata ([[t_start_us, t_end_us, label], ...])")
        end = 0
        for i, label in enumerate(labels):
            if not (len(label) == 3 and all(isinstance(v, int) and v >= 0 for v in label) and label[0] < label[1]):
                yield Violation("path", self.path, f"label {i} {list(label)} is not [t_start_us < t_end_us, label >= 0] "
                                                   "in whole numbers")  # fmt: skip
                return
            if label[0] < end:
                yield Violation("path", self.path, f"label {i} {list(label)} starts before label {i - 1} ends")
                return
            end = label[1]

    @property
    def frame_shape(self) -> tuple[int, int]:
        recording = read_events(self.path)
        return (recording.height, recording.width)

    @property
    def n_classes(self) -> int:
        """Readout groups the reward tells apart (decoder=groups needs as many)."""
        return 1 + max(label for _, _, label in read_events(self.path).labels)

    def build(self) -> "LabelledRecordingTask":
        return LabelledRecordingTask(self)


class LabelledRecordingTask(Task):
    """Steps through the labels' intervals; reward from the readout groups' rates."""

    count_names = ("labelled",)  # labelled intervals begun in the bin

    def __init__(self, cfg: LabelledRecording):
        self.cfg = cfg
        self.frame_shape = cfg.frame_shape
        self.labels = np.array(read_events(cfg.path).labels, np.int64).reshape(-1, 3)
        self.n_groups = cfg.n_classes

    def _label(self) -> int | None:
        """The label at the present time (the interval [t_start, t_end) holding it), or None."""
        t_us = round(self.t_s * 1e6)
        i = int(np.searchsorted(self.labels[:, 0], t_us, side="right")) - 1
        return int(self.labels[i, 2]) if i >= 0 and t_us < self.labels[i, 1] else None

    def reset(self, rng: np.random.Generator) -> np.ndarray:
        self.t_s, self.target = 0.0, None
        self.window = GroupWindow(self.n_groups, self.cfg.window_s)
        self.labelled_intervals = self.correct_intervals = 0
        return np.zeros(self.frame_shape)

    def step(self, action: np.ndarray, duration_s: float) -> StepResult:
        cfg = self.cfg
        self.window.add(action, duration_s)
        label, began = self._label(), 0
        if label != self.target:
            self.window.clear()
            self.target, began = label, int(label is not None)
        rates = self.window.rates()
        reward = pattern_reward(rates, self.target, cfg.reward_scale, cfg.reward_threshold_hz)
        if self.target is not None:
            self.labelled_intervals += 1
            self.correct_intervals += int(reward > 0)
        self.t_s += duration_s
        info = {"target": -1.0 if self.target is None else float(self.target), **{f"rate_{g}_hz": float(r) for g, r in enumerate(rates)}}
        return StepResult(np.zeros(self.frame_shape), reward, {"labelled": began}, info)

    def bin_metrics(self) -> dict[str, float]:
        """correct_fraction: the share of labelled control steps in which the label's group led
        with a positive carry."""
        value = self.correct_intervals / self.labelled_intervals if self.labelled_intervals else 0.0
        self.labelled_intervals = self.correct_intervals = 0
        return {"correct_fraction": value}

    def state(self) -> dict:
        return {"t_s": self.t_s, "target": self.target, "window": [w.copy() for w in self.window.counts],
                "labelled_intervals": self.labelled_intervals, "correct_intervals": self.correct_intervals}  # fmt: skip

    def restore(self, state: dict) -> None:
        self.t_s, self.target = state["t_s"], state["target"]
        self.window.counts = collections.deque(w.copy() for w in state["window"])
        self.labelled_intervals, self.correct_intervals = state["labelled_intervals"], state["correct_intervals"]

    def close(self) -> None:
        """Nothing to release: no simulator."""
