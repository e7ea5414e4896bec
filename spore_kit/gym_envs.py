"""spore-kit's robot tasks as gymnasium environments, for deep RL and other agents.

`gymnasium.make("spore_kit/Reaching-v0")` and `"spore_kit/LaneFollowing-v0"` (registered when
`spore_kit` is imported; `gymnasium.make("spore_kit:spore_kit/Reaching-v0")` imports it
first). Each is the task with its paper settings (`overrides` changes any key, as on the
command line), one step per control interval:
- observation: the DVS events of the interval as counts per pixel, (2, height, width) uint8,
  ON then OFF;
- action: in [-1, 1] per dimension (the scale deep-RL libraries expect), times the task's range:
  reaching, the ball's velocity (vx, vy) in units of max_speed_mps (6 m/s); lane following,
  the steering angle in units of the decoder's largest command (30 deg, positive turns left);
- reward: the paper's raw reward r(t) of the interval (spore-kit's rules get it smoothed);
- info: the task's ground truth, its event counts (reaches, resets) and the interval's DVS
  event count (`events`).
The tasks never end; an episode is truncated after `episode_s` of simulated time (the paper's
250 s metrics bin by default).
"""

from __future__ import annotations

import gymnasium
import numpy as np

from spore_kit.sensors.base import Events

__all__ = ["TaskEnv", "event_image"]


def event_image(events: Events, shape: tuple[int, int]) -> np.ndarray:
    """(2, height, width) uint8 counts of ON (channel 0) and OFF (channel 1) events, saturating at 255."""
    image = np.zeros((2, *shape), np.int64)
    np.add.at(image, ((np.asarray(events.polarity) < 0).astype(np.intp), np.asarray(events.y), np.asarray(events.x)), 1)
    return np.minimum(image, 255).astype(np.uint8)


class TaskEnv(gymnasium.Env):
    """A spore-kit task with its sensor, one control interval per step."""

    metadata = {"render_modes": ["rgb_array"]}

    def __init__(self, task, sensor, decoder, interval_s: float, episode_s: float = 250.0,
                 render_mode: str | None = None):  # fmt: skip
        """The environment of composed configs (task, sensor, decoder); by name and overrides, as
        `gymnasium.make` builds it: `spore_kit.compose.task_env`."""
        self.cfg, self.sensor_cfg = task, sensor
        self.interval_s = interval_s
        self.steps_per_episode = int(round(episode_s / self.interval_s))
        self.metadata = {**self.metadata, "render_fps": int(round(1 / self.interval_s))}
        self.render_mode = render_mode
        self.task = self.cfg.build()
        self.sensor = self.sensor_cfg.build()
        shape = self.task.frame_shape
        self.observation_space = gymnasium.spaces.Box(0, 255, (2, *shape), np.uint8)
        if not self.cfg.agent_dims:  # the task declares its agent action (TaskConfig.agent_dims)
            raise ValueError(f"a task of {self.cfg.action} actions declares no agent action (agent_dims = 0)")
        self.scale = self.cfg.agent_scale(decoder)
        self.action_space = gymnasium.spaces.Box(-1.0, 1.0, (self.cfg.agent_dims,), np.float32)
        self.frame = np.zeros(shape, np.float32)
        self.n = 0

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        self.frame = self.task.reset(self.np_random)
        self.sensor.reset(self.frame, self.np_random.spawn(1)[0])
        self.n = 0
        return np.zeros(self.observation_space.shape, np.uint8), {}

    def step(self, action):
        action = self.scale * np.clip(np.asarray(action, np.float64).reshape(self.action_space.shape), -1.0, 1.0)
        t0 = self.n * self.interval_s
        result = self.task.step(action, self.interval_s)
        self.frame = result.frame
        events = self.sensor.events(result.frame, t0, t0 + self.interval_s)
        self.n += 1
        info = {**result.info, **result.counts, "events": len(events)}
        return event_image(events, self.task.frame_shape), float(result.reward), False, self.n >= self.steps_per_episode, info

    def render(self):
        """The scene from above if the task draws one, else the camera frame, as RGB uint8."""
        scene = self.task.scene(128)
        if scene is not None:
            return scene
        gray = np.clip(self.frame, 0, 255).astype(np.uint8)
        return np.repeat(gray[:, :, None], 3, axis=2)

    def close(self):
        self.task.close()
