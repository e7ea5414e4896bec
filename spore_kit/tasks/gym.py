"""Any gymnasium environment as a task: `spore-kit task=gym task.env_id=CartPole-v1`.

## Input
`observe=vector`: the frame is the environment's observation (1 x D floats), for
`sensor=observation` and `encoder=population`. `observe=render`: the frame is its `rgb_array`
render in gray levels 0..255, sampled at the pixel centres of a height x width grid, for the
DVS and the pixel encoders.

## Action
A Discrete space takes the index of `decoder=argmax`; a Box space takes `decoder=box`'s values
in [-1, 1], mapped linearly onto [low, high]. The action is held for `env_steps` environment
steps per control interval (CartPole's 20 ms step: `env_steps=1` at `control_dt=20`).

## Reward
The environment's reward summed over the interval's steps. When an episode ends (terminated or
truncated) the environment is reset at once and the network is not told, as in the paper's
tasks; `terminal_reward` is added to the reward of the step that terminated it (0: the
environment's reward unchanged; CartPole's reward is 1 at every step and carries no signal
without it).

## Version history
- v0: first version.
"""

from __future__ import annotations

import dataclasses
import functools
import json
from collections.abc import Iterator
from typing import Any, ClassVar, Literal

import numpy as np

from spore_kit.errors import Violation
from spore_kit.registry import register
from spore_kit.schema import Schema, finite, positive
from spore_kit.tasks.base import StepResult, Task, TaskConfig

__all__ = ["Gym", "GymTask", "gray"]

# Gym.resumable is False, so checkpoint_every is refused before a run: state() is never reached
NO_STATE = "gymnasium environments have no API for their full state (task=gym is not resumable)"


@functools.lru_cache(maxsize=32)
def _spaces(env_id: str, kwargs_json: str) -> tuple[str, int, tuple[int, ...], str, str]:
    """(action kind, action size, observation shape, "", and the observation space if it is no Box)
    of an environment, or ("", 0, (), why not, "")."""
    import gymnasium

    try:
        env = gymnasium.make(env_id, **json.loads(kwargs_json))
    except Exception as err:  # gymnasium raises many kinds (unknown id, missing extra, bad kwargs)
        return "", 0, (), f"cannot be made by gymnasium ({type(err).__name__}: {str(err).splitlines()[0] if str(err) else ''})", ""
    try:
        space, observation = env.action_space, env.observation_space
    finally:
        env.close()
    if isinstance(space, gymnasium.spaces.Discrete):
        kind, size = "discrete", int(space.n)
    elif isinstance(space, gymnasium.spaces.Box) and len(space.shape) == 1:
        kind, size = "box", int(space.shape[0])
    else:
        return "", 0, (), f"has a {space} action space (task=gym takes Discrete or a 1-D Box)", ""
    if not isinstance(observation, gymnasium.spaces.Box):
        return kind, size, (), "", str(observation)
    return kind, size, tuple(observation.shape or ()), "", ""


@register("task", "gym")
@dataclasses.dataclass(frozen=True)
class Gym(Schema, TaskConfig):
    """Configuration of a gymnasium environment as a task."""

    performance: ClassVar[str] = "episode_return"  # the mean return of the episodes ended in a bin
    per_episode: ClassVar[dict[str, str]] = {"episode_return": "episodes", "episode_length": "episodes"}
    hand_wired: ClassVar[bool] = False  # no hand-wired map for an arbitrary environment
    resumable: ClassVar[bool] = False  # gymnasium has no API for an environment's full state

    env_id: str = "CartPole-v1"  # a registered gymnasium id (module:Id imports the module first)
    kwargs: dict[str, Any] = dataclasses.field(default_factory=dict)  # keyword arguments of gymnasium.make
    observe: Literal["vector", "render"] = "vector"  # vector: the observation (encoder=population); render: the rgb_array render (sensor=dvs)
    env_steps: int = 1  # environment steps per control interval
    terminal_reward: float = 0.0  # added to the reward of a step that terminates an episode (not a truncation)
    height: int = 32  # render route: rows of the gray frame
    width: int = 48  # render route: columns of the gray frame

    def check(self) -> Iterator[Violation]:
        yield from positive(self, "env_steps", "height", "width")
        yield from finite(self, "terminal_reward")
        if not isinstance(self.kwargs, dict):
            yield Violation("kwargs", self.kwargs, "must be a mapping of gymnasium.make's keyword arguments")
            return
        try:
            json.dumps(self.kwargs)
        except TypeError:
            yield Violation("kwargs", self.kwargs, "must hold plain values (numbers, strings, lists, mappings)")
            return
        _, _, _, why, not_box = _spaces(self.env_id, json.dumps(self.kwargs, sort_keys=True))
        if why:
            yield Violation("env_id", self.env_id, why)
        elif not_box and self.observe == "vector":
            yield Violation("env_id", self.env_id, f"has a {not_box} observation space: task.observe=vector codes a "
                            "Box of numbers; task.observe=render sees its rgb_array render")  # fmt: skip

    @property
    def _info(self) -> tuple[str, int, tuple[int, ...], str, str]:
        return _spaces(self.env_id, json.dumps(self.kwargs, sort_keys=True))

    @property
    def action(self) -> str:  # type: ignore[override]
        """The kind of action (decoders/base.py): discrete or box."""
        return self._info[0]

    @property
    def action_size(self) -> int:
        """Actions of a Discrete space, dimensions of a Box."""
        return self._info[1]

    @property
    def frame_shape(self) -> tuple[int, int]:
        if self.observe == "render":
            return (self.height, self.width)
        return (1, int(np.prod(self._info[2])))

    def build(self) -> "GymTask":
        return GymTask(self)


def gray(rgb: np.ndarray, shape: tuple[int, int]) -> np.ndarray:
    """Gray levels (ITU-R 601 luma, 0..255) of an RGB image, sampled at the centres of a grid of `shape`."""
    rows = ((np.arange(shape[0]) + 0.5) * rgb.shape[0] / shape[0]).astype(int)
    cols = ((np.arange(shape[1]) + 0.5) * rgb.shape[1] / shape[1]).astype(int)
    picked = rgb[np.ix_(rows, cols)].astype(np.float32)
    return picked @ np.array([0.299, 0.587, 0.114], np.float32)


class GymTask(Task):
    """One gymnasium environment, reset when an episode ends."""

    count_names = ("episodes",)  # episodes ended in the interval

    def __init__(self, cfg: Gym):
        import gymnasium

        self.cfg, self.frame_shape = cfg, cfg.frame_shape
        render = {"render_mode": "rgb_array"} if cfg.observe == "render" else {}
        self.env = gymnasium.make(cfg.env_id, **render, **cfg.kwargs)
        space = self.env.action_space
        self.discrete = isinstance(space, gymnasium.spaces.Discrete)
        if not self.discrete:
            self.low, self.high = space.low.astype(np.float64), space.high.astype(np.float64)
        self.episode_return = 0.0
        self.episode_length = 0
        self.returns: list[float] = []  # episodes ended in the current metrics bin
        self.lengths: list[int] = []

    def _frame(self, observation) -> np.ndarray:
        if self.cfg.observe == "render":
            return gray(self.env.render(), self.frame_shape)
        return np.asarray(observation, np.float32).reshape(self.frame_shape)

    def reset(self, rng: np.random.Generator) -> np.ndarray:
        observation, _ = self.env.reset(seed=int(rng.integers(2**31)))  # later resets continue its stream
        return self._frame(observation)

    def _env_action(self, action: np.ndarray):
        if self.discrete:
            return int(np.asarray(action).reshape(-1)[0])
        a = np.clip(np.asarray(action, np.float64).reshape(-1), -1.0, 1.0)
        return (self.low + (a + 1.0) * 0.5 * (self.high - self.low)).astype(self.env.action_space.dtype)

    def step(self, action: np.ndarray, duration_s: float) -> StepResult:
        env_action, reward, ended = self._env_action(action), 0.0, 0
        for _ in range(self.cfg.env_steps):
            observation, r, terminated, truncated, _ = self.env.step(env_action)
            r = float(r) + (self.cfg.terminal_reward if terminated else 0.0)
            reward += r
            self.episode_return += r
            self.episode_length += 1
            if terminated or truncated:
                self.returns.append(self.episode_return)
                self.lengths.append(self.episode_length)
                self.episode_return, self.episode_length, ended = 0.0, 0, ended + 1
                observation, _ = self.env.reset()
        return StepResult(self._frame(observation), reward, {"episodes": ended}, {"episode_return": self.episode_return})

    def bin_metrics(self) -> dict[str, float]:
        """Means over the episodes that ended in the bin; if none ended, the running one's
        values so far (lower bounds): episode_return, episode_length (environment steps)."""
        returns, lengths = self.returns or [self.episode_return], self.lengths or [self.episode_length]
        self.returns, self.lengths = [], []
        return {"episode_return": float(np.mean(returns)), "episode_length": float(np.mean(lengths))}

    def state(self) -> dict:
        raise NotImplementedError(NO_STATE)

    def restore(self, state: dict) -> None:
        raise NotImplementedError(NO_STATE)

    def close(self) -> None:
        self.env.close()
