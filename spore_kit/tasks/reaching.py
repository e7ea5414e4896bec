"""Reaching (Kaiser et al. 2019, Sec. 3.1.1): push a ball to the centre of a walled plane.

## Arena
A 20 m x 20 m plane enclosed by 4 m walls (taller than the 2 m ball, which a planar velocity
would push over lower walls); the goal is the centre disc of radius `goal_radius_m` (2 m).

## Action
Planar velocity (vx, vy) in m/s, held for the control interval, set on the ball before every
physics step (like Gazebo's Planar Move plugin); walls stop it. A command faster than
`max_speed_mps` (6 m/s) is scaled down to it, keeping its direction: a strong policy's
motor neurons fire at up to hundreds of Hz, which unclipped would carry the ball metres per
control step (the paper gives no limit; calibration in docs/research-notes.md, note 1).

## Sensor
A camera `resolution` x `resolution` (16 x 16) high above the centre, seeing the whole plane
(a telephoto perspective: an orthographic projection renders blank in TinyRenderer). Image
row 0 is +y, column 0 is -x. `renderer=tiny` renders with pybullet's TinyRenderer;
`renderer=analytic` (default) intersects the same camera's rays with the ball (a sphere on a flat
ground: the only thing in view), sampled where TinyRenderer samples, and shades it with a
Lambert model fitted to TinyRenderer's images: the same ball outline, ~10x cheaper.

## Reward
r = 35*sqrt(r_v)*(r_beta + 1)^5, r_beta = 1 - beta_err/beta_lim_deg if beta_err < beta_lim_deg
else 0, r_v = |v| if |v| > v_lim_mps else 0; beta_err is the angle between the direction to
the goal and the direction the ball moved in the interval, v its mean velocity.

## Reset
`reach=overlap` (default): when the ball touches the goal disc (centre distance below
ball_radius_m + goal_radius_m = 4 m) it counts as a reach; `reach=centre`: when its centre is
inside the disc (2 m). The paper's "ball of 2 m radius which has to move towards the 2 m
radius center" leaves it open; a hand-set ideal policy hovers 3.6-4.5 m from the centre and
almost never gets its centre inside (docs/research-notes.md, note 1). The ball is then teleported to a
uniformly random position at least `reset_min_distance_m` (6 m) from the centre. The agent is
not told (it only sees the abrupt change in its input).

## Version history
- v1: reach by overlap (was: centre inside), reset at >= 6 m (was 4 m), speed limit 6 m/s.
- v0: first version.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterator
from typing import ClassVar, Literal

import numpy as np
from spore_kit.tasks.bullet import pybullet

from spore_kit.errors import Violation
from spore_kit.registry import register
from spore_kit.schema import Schema, nonnegative, positive
from spore_kit.tasks.ball_render import render_ball
from spore_kit.tasks.base import StepResult, Task, TaskConfig, bullet_state, restore_bullet

__all__ = ["Reaching", "ReachingTask", "reaching_reward"]

# Lambert shading fitted (least squares, 300 random ball positions) to TinyRenderer's images
# of this scene, the ball white (albedo 1): gray = AMBIENT + DIFFUSE * max(0, n . LIGHT); rms
# error 20 gray levels inside the ball (TinyRenderer shades the sphere's facets, not a smooth normal)
_AMBIENT, _DIFFUSE = 100.9, 149.8
_LIGHT = (-0.243, 0.129, 0.961)
_GROUND_GRAY = 71.0


@register("task", "reaching")
@dataclasses.dataclass(frozen=True)
class Reaching(Schema, TaskConfig):
    """Configuration of the reaching task (lengths in m, angles in degrees)."""

    performance: ClassVar[str] = "reaches"  # the metric its learning curves show (paper figures)
    action: ClassVar[str] = "velocity_xy"  # what step() takes (decoders/base.py)
    agent_dims: ClassVar[int] = 2  # an agent gives (vx, vy) in units of `agent_scale`
    criterion: ClassVar[tuple[float, float]] = (60.0, 3600.0)  # learned: an hour of >= 60 reaches per 250 s (paper, c_p = 0.25)

    arena_m: float = 20.0  # m, side of the square arena
    wall_height_m: float = 4.0  # m, height of the walls that stop the ball
    ball_radius_m: float = 2.0  # m, the paper's 2 m ball
    goal_radius_m: float = 2.0  # m, the goal disc at the centre (the paper's 2 m)
    reach: Literal["overlap", "centre"] = "overlap"  # overlap: the ball touches the goal disc; centre: its centre is inside
    reset_min_distance_m: float = 6.0  # a reset puts the ball's centre this far from the centre at least
    max_speed_mps: float = 6.0  # the ball's velocity command is clipped to this speed (0: no limit)
    resolution: int = 16  # camera pixels per side (the paper's 16 x 16 DVS)
    physics_dt: float = 0.01  # s per pybullet step; a control interval must be a multiple
    beta_lim_deg: float = 45.0  # degrees, direction error beyond which the reward is 0
    v_lim_mps: float = 0.1  # m/s, speed below which the reward is 0
    renderer: Literal["analytic", "tiny"] = "analytic"  # analytic (ray-sphere, ~7x cheaper) or tiny (pybullet's TinyRenderer)

    def check(self) -> Iterator[Violation]:
        yield from positive(self, "arena_m", "wall_height_m", "ball_radius_m", "goal_radius_m", "resolution")
        yield from positive(self, "physics_dt", "beta_lim_deg")
        yield from nonnegative(self, "v_lim_mps", "max_speed_mps")
        if self.wall_height_m <= self.ball_radius_m:
            yield Violation("wall_height_m", self.wall_height_m, "must exceed ball_radius_m (a pushed ball climbs low walls)")
        free = self.arena_m / 2 - self.ball_radius_m
        if not self.reach_distance_m < self.reset_min_distance_m <= free:
            yield Violation(
                "reset_min_distance_m", self.reset_min_distance_m,
                f"must be in (reach distance, arena_m/2 - ball_radius_m] = ({self.reach_distance_m}, {free}]",
            )  # fmt: skip

    def agent_scale(self, decoder) -> float:
        """m/s of an agent's action 1: max_speed_mps (6 m/s where it is 0, no limit)."""
        return self.max_speed_mps or 6.0

    @property
    def reach_distance_m(self) -> float:
        """A reach: the ball's centre closer than this to the goal's centre."""
        return self.goal_radius_m + (self.ball_radius_m if self.reach == "overlap" else 0.0)

    @property
    def frame_shape(self) -> tuple[int, int]:
        return (self.resolution, self.resolution)

    def build(self) -> "ReachingTask":
        return ReachingTask(self)


def reaching_reward(velocity: np.ndarray, to_goal: np.ndarray, beta_lim_deg: float, v_lim_mps: float) -> float:
    """The paper's reward for moving with `velocity` when the goal lies along `to_goal`."""
    vx, vy, gx, gy = float(velocity[0]), float(velocity[1]), float(to_goal[0]), float(to_goal[1])
    speed = math.hypot(vx, vy)
    if speed <= v_lim_mps or speed == 0:
        return 0.0
    cos = (vx * gx + vy * gy) / (speed * math.hypot(gx, gy) or 1.0)
    beta_err = math.degrees(math.acos(min(1.0, max(-1.0, cos))))
    r_beta = 1 - beta_err / beta_lim_deg if beta_err < beta_lim_deg else 0.0
    return 35.0 * math.sqrt(speed) * (r_beta + 1) ** 5


class ReachingTask(Task):
    """The pybullet scene of the reaching task (DIRECT mode, TinyRenderer)."""

    count_names = ("reaches",)

    def __init__(self, cfg: Reaching):
        self.cfg = cfg
        self.frame_shape = (cfg.resolution, cfg.resolution)
        self.rng = np.random.default_rng(0)
        self.client = pybullet.connect(pybullet.DIRECT)
        self._build_scene()

    def _body(self, mass, shape, size, rgba, pos, visual_size=None):
        c = self.client
        if shape == pybullet.GEOM_SPHERE:
            col = pybullet.createCollisionShape(shape, radius=size, physicsClientId=c)
            vis = pybullet.createVisualShape(shape, radius=size, rgbaColor=rgba, physicsClientId=c)
        else:
            col = pybullet.createCollisionShape(shape, halfExtents=size, physicsClientId=c)
            vis = pybullet.createVisualShape(shape, halfExtents=visual_size or size, rgbaColor=rgba, physicsClientId=c)
        return pybullet.createMultiBody(mass, col, vis, basePosition=pos, physicsClientId=c)

    def _build_scene(self) -> None:
        cfg, c = self.cfg, self.client
        half, h = cfg.arena_m / 2, cfg.wall_height_m / 2
        pybullet.setGravity(0, 0, -9.81, physicsClientId=c)
        pybullet.setTimeStep(cfg.physics_dt, physicsClientId=c)
        # the visual ground extends past the field of view: TinyRenderer's background is white
        self._body(0, pybullet.GEOM_BOX, [half, half, 0.5], [0.3, 0.3, 0.3, 1], [0, 0, -0.5], [4 * half, 4 * half, 0.5])
        for x, y, hx, hy in ((half + 0.25, 0, 0.25, half + 0.5), (-half - 0.25, 0, 0.25, half + 0.5),
                             (0, half + 0.25, half + 0.5, 0.25), (0, -half - 0.25, half + 0.5, 0.25)):  # fmt: skip
            self._body(0, pybullet.GEOM_BOX, [hx, hy, h], [0.15, 0.15, 0.15, 1], [x, y, h])
        self.ball = self._body(1.0, pybullet.GEOM_SPHERE, cfg.ball_radius_m, [1, 1, 1, 1], [0, 0, cfg.ball_radius_m])
        pybullet.changeDynamics(self.ball, -1, lateralFriction=0.0, physicsClientId=c)
        self._xy = self.position()
        height = 25.0 * cfg.arena_m
        self.view = pybullet.computeViewMatrix([0, 0, height], [0, 0, 0], [0, 1, 0], physicsClientId=c)
        fov = 2 * math.degrees(math.atan((half + 0.5) / (height - cfg.wall_height_m)))
        self.proj = pybullet.computeProjectionMatrixFOV(fov, 1.0, height / 2, 2 * height, physicsClientId=c)
        # the analytic renderer's rays, through the points TinyRenderer samples: pixel (row i,
        # column j) at NDC (2j/n - 1, 1 - 2(i+1)/n), i.e. its raster's integer corners
        n, tan = cfg.resolution, math.tan(math.radians(fov) / 2)
        ndc = 2 * np.arange(n) / n - 1
        rays = np.stack(np.broadcast_arrays(ndc[None, :] * tan, -(ndc[:, None] + 2 / n) * tan, -1.0), axis=-1)
        self.rays = (rays / np.linalg.norm(rays, axis=-1, keepdims=True)).reshape(-1, 3)
        self.eye_z = np.float64(height - cfg.ball_radius_m)  # the camera's height above the ball's centre
        self.ground_extent = float(tan * self.eye_z)  # half-width seen at the ball centres' height

    def desired_action(self, region: np.ndarray) -> np.ndarray:
        """The unit velocity towards the goal from the mean position of the pixels `region`
        (bool, frame-shaped) at the ball centres' height: what a hand-set policy pushes for."""
        rows, cols = np.nonzero(region)
        n = self.cfg.resolution
        x = np.mean((2 * (cols + 0.5) / n - 1) * self.ground_extent)
        y = np.mean((1 - 2 * (rows + 0.5) / n) * self.ground_extent)
        norm = math.hypot(x, y)
        return np.array([-x / norm, -y / norm]) if norm > 1e-9 else np.zeros(2)

    def position(self) -> tuple[float, float]:
        """Ball centre (x, y) in m."""
        pos, _ = pybullet.getBasePositionAndOrientation(self.ball, physicsClientId=self.client)
        return pos[0], pos[1]

    def _place(self, xy: np.ndarray) -> None:
        pybullet.resetBasePositionAndOrientation(
            self.ball, [float(xy[0]), float(xy[1]), self.cfg.ball_radius_m], [0, 0, 0, 1], physicsClientId=self.client
        )
        pybullet.resetBaseVelocity(self.ball, [0, 0, 0], [0, 0, 0], physicsClientId=self.client)
        self._xy = self.position()

    def _random_position(self) -> np.ndarray:
        free = self.cfg.arena_m / 2 - self.cfg.ball_radius_m
        while True:
            xy = self.rng.uniform(-free, free, size=2)
            if np.hypot(*xy) >= self.cfg.reset_min_distance_m:
                return xy

    def render(self, position: tuple[float, float] | None = None) -> np.ndarray:
        """The camera frame: float32 gray levels 0..255 (mean of R, G, B). `position`: the
        ball's, when the caller knows it (the analytic renderer then needs no query)."""
        if self.cfg.renderer == "analytic":
            return self._render_analytic(position)
        n = self.cfg.resolution
        _, _, rgba, _, _ = pybullet.getCameraImage(
            n, n, self.view, self.proj, renderer=pybullet.ER_TINY_RENDERER, physicsClientId=self.client
        )
        rgb = np.asarray(rgba, dtype=np.float32).reshape(n, n, 4)[:, :, :3]
        return rgb.mean(axis=2)

    def _render_analytic(self, position: tuple[float, float] | None = None) -> np.ndarray:
        """Ray-sphere intersection per pixel; Lambert-shaded ball on a uniform ground."""
        r = self.cfg.ball_radius_m
        x, y = self.position() if position is None else position
        ez = self.eye_z
        frame = np.empty(self.rays.shape[0], np.float32)
        render_ball(frame, self.rays, -x, -y, ez, x * x + y * y + ez**2 - r * r, _GROUND_GRAY, _AMBIENT,
                    _DIFFUSE / r, *_LIGHT)  # fmt: skip
        return frame.reshape(self.frame_shape)

    def scene(self, size: int) -> np.ndarray:
        """An oblique view of the arena (for videos), TinyRenderer."""
        c, half = self.client, self.cfg.arena_m / 2
        view = pybullet.computeViewMatrix([0, -3.2 * half, 3.4 * half], [0, 0, 0], [0, 0, 1], physicsClientId=c)
        proj = pybullet.computeProjectionMatrixFOV(40, 1.0, 0.5, 10 * half, physicsClientId=c)
        _, _, rgba, _, _ = pybullet.getCameraImage(size, size, view, proj, renderer=pybullet.ER_TINY_RENDERER,
                                                   physicsClientId=c)  # fmt: skip
        return np.asarray(rgba, dtype=np.uint8).reshape(size, size, 4)[:, :, :3]

    def reset(self, rng: np.random.Generator) -> np.ndarray:
        self.rng = rng
        self._place(self._random_position())
        return self.render()

    def step(self, action: np.ndarray, duration_s: float) -> StepResult:
        cfg, c = self.cfg, self.client
        n_steps = int(round(duration_s / cfg.physics_dt))
        start = self._xy  # where the last step or placement left the ball (one query fewer)
        vx, vy = float(action[0]), float(action[1])
        speed = math.hypot(vx, vy)
        if cfg.max_speed_mps > 0 and speed > cfg.max_speed_mps:
            vx, vy = vx * cfg.max_speed_mps / speed, vy * cfg.max_speed_mps / speed
        for _ in range(n_steps):
            pybullet.resetBaseVelocity(self.ball, [vx, vy, 0.0], [0, 0, 0], physicsClientId=c)
            pybullet.stepSimulation(physicsClientId=c)
        x, y = end = self._xy = self.position()
        velocity = ((x - start[0]) / duration_s, (y - start[1]) / duration_s)
        reward = reaching_reward(velocity, (-start[0], -start[1]), cfg.beta_lim_deg, cfg.v_lim_mps)
        reached = math.hypot(x, y) < cfg.reach_distance_m
        if reached:
            self._place(self._random_position())
        return StepResult(self.render(None if reached else end), reward, {"reaches": int(reached)}, {"x_m": x, "y_m": y})

    def state(self) -> dict:
        return {"bullet": bullet_state(self.client), "rng": self.rng}

    def restore(self, state: dict) -> None:
        restore_bullet(self.client, state["bullet"])
        self.rng = state["rng"]
        self._xy = self.position()

    def close(self) -> None:
        if self.client is not None and pybullet.isConnected(self.client):
            pybullet.disconnect(self.client)
        self.client = None
