"""A task: a beacon lights the left or the right half of the inputs; the readout group of
the lit side should fire more. Open loop, no simulator: the frame holds rates in Hz."""

import dataclasses
from typing import ClassVar

import numpy as np

from spore_kit.registry import register
from spore_kit.schema import Schema
from spore_kit.tasks.base import StepResult, Task, TaskConfig


@register("task", "beacon")
@dataclasses.dataclass(frozen=True)
class Beacon(Schema, TaskConfig):
    performance: ClassVar[str] = "reward_mean"  # the metric its learning curves show
    action: ClassVar[str] = "group_counts"  # spikes per readout group (decoder=groups)

    n_inputs: int = 20  # input neurons, half per side
    rate_hz: float = 50.0  # Hz, the lit side's inputs (the other side: 0)
    phase_s: float = 1.0  # s, how long the beacon stays on one side

    @property
    def frame_shape(self) -> tuple[int, int]:
        return (1, self.n_inputs)

    def build(self) -> Task:
        return BeaconTask(self)


class BeaconTask(Task):
    count_names = ("switches",)

    def __init__(self, cfg: Beacon):
        self.cfg, self.frame_shape = cfg, cfg.frame_shape

    def _frame(self) -> np.ndarray:
        frame = np.zeros(self.frame_shape)
        half = self.cfg.n_inputs // 2
        frame[0, half * self.side:half * (self.side + 1)] = self.cfg.rate_hz
        return frame

    def reset(self, rng: np.random.Generator) -> np.ndarray:
        self.rng, self.side, self.t_s = rng, int(rng.integers(2)), 0.0
        return self._frame()

    def step(self, action: np.ndarray, duration_s: float) -> StepResult:
        lit, dark = action[self.side], action[1 - self.side]
        reward = 1.0 if lit > dark else 0.0
        self.t_s += duration_s
        switched = self.t_s % self.cfg.phase_s < duration_s - 1e-9
        if switched:
            self.side = int(self.rng.integers(2))
        return StepResult(self._frame(), reward, {"switches": int(switched)}, {"side": float(self.side)})

    def state(self) -> dict:
        return {"rng": self.rng, "side": self.side, "t_s": self.t_s}

    def restore(self, state: dict) -> None:
        self.rng, self.side, self.t_s = state["rng"], state["side"], state["t_s"]

    def close(self) -> None:
        pass
