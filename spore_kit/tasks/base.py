"""The contract every task fulfils, so that the closed-loop runner never knows which it drives.

Like Gymnasium's `Env`, but in continuous simulated time: `step(action, duration_s)` holds
the action for `duration_s`, then returns the camera frame at the end of the interval, the
task's raw reward for the interval and counts of task events (reaches, resets, ...).
Randomness comes only from the generator passed to `reset`.
"""

from __future__ import annotations

import abc
import dataclasses
from typing import ClassVar

import numpy as np
from spore_kit.tasks.bullet import pybullet

from spore_kit.registry import contract
from spore_kit.runtime.checkpoint import bytes_of, from_bytes

__all__ = ["StepResult", "Task", "TaskConfig", "bullet_state", "restore_bullet"]


def bullet_state(client: int) -> bytes:
    """The pybullet world's full dynamic state (a .bullet file's bytes), for checkpoints."""
    return bytes_of(lambda path: pybullet.saveBullet(path, physicsClientId=client))


def restore_bullet(client: int, blob: bytes) -> None:
    """Restore `bullet_state` into a world built the same way (restoreState: exact)."""
    from_bytes(blob, lambda path: pybullet.restoreState(fileName=path, physicsClientId=client))


@dataclasses.dataclass(frozen=True)
class StepResult:
    """What one control interval of a task gives back."""

    frame: np.ndarray  # (height, width) floats at the end of the interval, for the sensor: a camera's gray
    # levels 0..255 (float32), the input rates in Hz that sensor=poisson draws from, or the
    # observation (1 x D) that sensor=observation reads
    reward: float  # the task's raw reward r(t) for the interval
    counts: dict[str, int]  # task events in the interval, e.g. {"reaches": 1}
    info: dict[str, float]  # ground truth for analysis (positions, errors), not seen by the agent


@contract("task")
class TaskConfig(abc.ABC):
    """A task's configuration (a `Schema` registered with `@register("task", name)`)."""

    performance: ClassVar[str]  # the metric its learning curves show (a metrics.parquet metric)
    action: ClassVar[str]  # the kind of action `step` takes (decoders.base lists the kinds)
    # metrics that are means over the episodes ended in a bin, each with the count metric of those
    # episodes: a window's mean weights its bins by that count, each episode once (results.job_means)
    per_episode: ClassVar[dict[str, str]] = {}
    # (level, window_s): the run has learned at the end of the first window of window_s (0: one
    # bin) whose mean `performance` reaches level (spore_kit.learning_speed); None: no criterion
    criterion: ClassVar[tuple[float, float] | None] = None
    physics_dt: ClassVar[float | None] = None  # s per physics step, which must divide the control interval (a field where a task has one)
    hand_wired: ClassVar[bool] = True  # its task has a hand-wired map (`desired_action`) for policy=ideal
    resumable: ClassVar[bool] = True  # its task's `state` continues it exactly (checkpoints)
    agent_dims: ClassVar[int] = 0  # dimensions of an agent's action, a gymnasium Box in [-1, 1] (gym_envs); 0: none

    @classmethod
    def declaration(cls) -> dict:
        """What a reader of its results needs (`results.files.TaskDeclaration`), as plain data: a run
        writes it to `task.json`, so that reports need neither the plugin nor Brian2."""
        return {"performance": cls.performance, "per_episode": dict(cls.per_episode),
                "criterion": list(cls.criterion) if cls.criterion is not None else None}

    def agent_scale(self, decoder) -> float:
        """The task's action (its units) of an agent's action 1 (`agent_dims` > 0): the Box times this."""
        return 1.0

    @abc.abstractmethod
    def build(self) -> "Task":
        """The task, ready for `reset`."""


class Task(abc.ABC):
    """A simulated robot with a camera. Subclasses set `frame_shape` and `count_names`."""

    frame_shape: tuple[int, int]
    count_names: tuple[str, ...]

    @abc.abstractmethod
    def reset(self, rng: np.random.Generator) -> np.ndarray:
        """Put the robot at its start, keep `rng` for all later randomness; return the frame."""

    @abc.abstractmethod
    def step(self, action: np.ndarray, duration_s: float) -> StepResult:
        """Hold `action` for `duration_s` of simulated time."""

    def scene(self, size: int) -> np.ndarray | None:
        """An RGB uint8 overview of the scene (size x size) for videos; None if the task has none."""
        return None

    @abc.abstractmethod
    def state(self) -> dict:
        """Everything needed to continue exactly (simulator state, generator), as plain data:
        arrays, scalars, strings, bytes, numpy generators, lists and dicts (`runtime.plain_state`)."""

    @abc.abstractmethod
    def restore(self, state: dict) -> None:
        """Continue from `state()` of a task built with the same configuration."""

    def bin_metrics(self) -> dict[str, float]:
        """Task metrics of the metrics bin ending now (and start the next bin)."""
        return {}

    @abc.abstractmethod
    def close(self) -> None:
        """Release the simulator."""
