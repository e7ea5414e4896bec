"""Lane following (Kaiser et al. 2019, Sec. 3.1.2): keep a car on the right lane of a track.

## Track
A closed road of two lanes (`track`, config data: straights and arcs with a left-right
chicane), white edge lines and a dashed centre line, drawn as a procedurally generated ground
texture. Ground truth comes from the parametric centre line (`tasks/track.py`).

## Action
A front steering angle in degrees (positive = left), held for the control interval; the
speed is constant, 0.5 m/s: the paper gives none, and at 0.5 m/s from the start in the first
U-turn the frozen random weights stay on the right lane 9.8 s, as the paper's random policy
(~10 s; 0.7 m/s: 4.0 s, 0.35 m/s: 14.8 s; docs/research-notes.md, note 1).
`vehicle=bicycle` (default) is an exact kinematic bicycle; `vehicle=racecar` drives
pybullet's racecar with physics (steps of `physics_dt`).

## Sensor
A `width` x `height` (128 x 32) forward camera on the car, posed from (x, y, yaw) only, so
chassis pitch does not shake it. `renderer=tiny` renders with pybullet's
TinyRenderer; `renderer=homography` (default) warps the ground texture with the ground plane's
homography (cv2.warpPerspective): the same geometry for this flat world, ~40x cheaper.

## Reward
r = exp(-0.03*beta_err^2) * exp(-70*d_err^2), beta_err the heading error to the lane in
degrees, d_err the distance to the right lane's centre in m: it halves at about 5 deg or 0.1 m.

## Reset
Leaving the right lane (`reset_on=right_lane`, default: the car's reference point crosses the
centre line or the right edge) or the road (`reset_on=road`: |lateral offset| > lane_width_m)
puts the car back at the start (right lane centre, along the lane); the agent is not told.
With `reset_hold_s` > 0 the car first stands where it left the lane for that long, unrewarded
(reward 0, no motion, so no events), so that an episode cut short costs reward; the paper
resets at once (0, default).
`start=fixed` starts every episode at `start_s`; `start=random` at an arc length drawn uniformly
along the whole track for each episode (the task's random stream), so that learning sees every
section of the track from its first hour. The paper resets "as soon as the vehicle leaves the track" and measures how long
it "remains on the right lane until triggering a reset"; with the road reset a car can drive
on in the left lane, where the reward is ~0 (e^-70*0.25), for hours (docs/research-notes.md, note 7).
The start is the first U-turn's beginning (start_s = 6 m): from the first straight's
beginning, driving straight until the bend and restarting earned as much reward per step as
following the lane (0.865 against 0.859), from the U-turn's a quarter of it (0.221 against
0.854; `experiments/lane_reward_incentive.py`), so the reward pays for following the lane.

## Version history
- v2: reset on leaving the right lane (was: the road, now `reset_on=road`), start in the first
  U-turn (`start_s` = 6 m, was 0), speed 0.5 m/s (was 0.7), calibrated again (docs/research-notes.md, note 7).
- v1: speed 0.7 m/s (was 1 m/s), calibrated against the paper's random policy.
- v0: first version.
"""

from __future__ import annotations

import dataclasses
import math
import shutil
import tempfile
from collections.abc import Iterator
from typing import ClassVar, Literal
from pathlib import Path

import cv2
import numpy as np
from spore_kit.tasks.bullet import pybullet

from spore_kit.errors import Violation
from spore_kit.registry import register
from spore_kit.schema import Schema, nonnegative, positive, within
from spore_kit.tasks.base import StepResult, Task, TaskConfig, bullet_state, restore_bullet
from spore_kit.tasks.track import Track, TrackGeometry
from spore_kit.tasks.vehicles import Bicycle, Racecar

__all__ = ["LaneFollowing", "LaneFollowingTask", "lane_reward"]



@register("task", "lane_following")
@dataclasses.dataclass(frozen=True)
class LaneFollowing(Schema, TaskConfig):
    """Configuration of the lane-following task (m, s, degrees)."""

    performance: ClassVar[str] = "time_on_lane_s"  # the metric its learning curves show (paper figures)
    action: ClassVar[str] = "steering_deg"  # what step() takes (decoders/base.py)
    agent_dims: ClassVar[int] = 1  # an agent gives the steering angle in units of `agent_scale`
    criterion: ClassVar[tuple[float, float]] = (60.0, 0.0)  # learned: a bin's mean episode >= 60 s (paper, annealed)
    # bin_metrics' episode means; a bin that ends no episode reports the running one, so a plain
    # mean over bins would count a long episode once per bin it spans, at its length so far
    per_episode: ClassVar[dict[str, str]] = {"time_on_lane_s": "resets", "distance_on_lane_m": "resets"}

    track: Track = dataclasses.field(default_factory=Track)  # the track's geometry and markings (task.track.*)
    vehicle: Literal["bicycle", "racecar"] = "bicycle"  # bicycle: exact kinematic bicycle; racecar: pybullet's racecar with physics
    speed_mps: float = 0.5  # the paper gives none; calibrated against its random policy (~10 s)
    wheelbase_m: float = 0.325  # pybullet's racecar
    physics_dt: float = 0.002  # s per racecar physics step (the bicycle integrates exactly)
    width: int = 128  # camera pixels across (the paper's 128)
    height: int = 32  # camera pixels down (the paper's 32)
    camera_height_m: float = 0.3  # m, camera above the ground
    camera_forward_m: float = 0.1  # ahead of the pose reference point
    camera_pitch_deg: float = 20.0  # down from the horizon
    camera_fov_deg: float = 22.0  # vertical field of view
    renderer: Literal["homography", "tiny"] = "homography"  # homography: the ground texture warped (fast); tiny: pybullet's TinyRenderer
    reset_on: Literal["right_lane", "road"] = "right_lane"  # leaving the right lane (or the road) restarts (module docstring, Reset)
    start: Literal["fixed", "random"] = "fixed"  # fixed: every episode at start_s; random: a uniform arc length per episode
    start_s: float = 6.0  # arc length of the fixed start along the centre line (m): the first U-turn's beginning
    reset_hold_s: float = 0.0  # s the car waits where it left the lane, reward 0, before the reset (0: at once, the paper)

    def check(self) -> Iterator[Violation]:
        yield from positive(self, "speed_mps", "wheelbase_m", "physics_dt", "width", "height", "camera_height_m")
        yield from within(self, "camera_fov_deg", 1.0, 170.0)
        yield from nonnegative(self, "start_s", "reset_hold_s")
        if self.camera_pitch_deg - self.camera_fov_deg / 2 <= 0:
            yield Violation("camera_pitch_deg", self.camera_pitch_deg, "must exceed camera_fov_deg/2 (no sky in view)")

    @property
    def frame_shape(self) -> tuple[int, int]:
        return (self.height, self.width)

    def agent_scale(self, decoder) -> float:
        """Degrees of an agent's action 1: the decoder's largest steering command (30 deg)."""
        return max(abs(c) for c in decoder.commands_deg)

    def build(self) -> "LaneFollowingTask":
        return LaneFollowingTask(self)


def lane_reward(beta_err_deg: float, d_err_m: float) -> float:
    """The paper's lane reward exp(-0.03*beta^2) * exp(-70*d^2)."""
    return math.exp(-0.03 * beta_err_deg**2) * math.exp(-70.0 * d_err_m**2)


class LaneFollowingTask(Task):
    """The pybullet scene of the lane-following task (DIRECT mode)."""

    count_names = ("resets",)

    def __init__(self, cfg: LaneFollowing):
        self.cfg = cfg
        self.frame_shape = (cfg.height, cfg.width)
        self.geometry = TrackGeometry(cfg.track)
        self.client = pybullet.connect(pybullet.DIRECT)
        self._tmp = Path(tempfile.mkdtemp(prefix="spore_kit_track_"))
        self._ground()
        if cfg.vehicle == "racecar":
            pybullet.setGravity(0, 0, -9.81, physicsClientId=self.client)
            pybullet.setTimeStep(cfg.physics_dt, physicsClientId=self.client)
            self.vehicle = Racecar(self.client, cfg.speed_mps, cfg.wheelbase_m, cfg.physics_dt)
        else:
            self.vehicle = Bicycle(cfg.speed_mps, cfg.wheelbase_m, cfg.physics_dt)
        self.proj = pybullet.computeProjectionMatrixFOV(cfg.camera_fov_deg, cfg.width / cfg.height, 0.02, 50.0)
        # the homography renderer's corner pixels (centres) and their (tan) offsets from the axis
        cols = np.array([0, cfg.width - 1, cfg.width - 1, 0], float)
        rows = np.array([0, 0, cfg.height - 1, cfg.height - 1], float)
        tan_v = math.tan(math.radians(cfg.camera_fov_deg) / 2)
        self._corner_pixels = np.c_[cols, rows].astype(np.float32)
        ndc = np.c_[(2 * (cols + 0.5) / cfg.width - 1) * tan_v * cfg.width / cfg.height,
                    (1 - 2 * (rows + 0.5) / cfg.height) * tan_v]  # fmt: skip
        self._corner_ndc_pairs = [(float(nx), float(ny)) for nx, ny in ndc]
        self._grass = float(self.texture_gray[0, 0])
        (a, _, b), (_, c, d) = self.ground_to_texel[:2]  # axis-aligned: u = a*x + b, v = c*y + d
        self._texel_affine = (float(a), float(b), float(c), float(d))  # plain floats: numpy scalars cost more
        self.on_lane_s = 0.0  # time since the last reset
        self.episodes: list[tuple[float, float]] = []  # (time, distance) of the lane episodes ended in the bin
        self.s, self.episode_m = 0.0, 0.0  # arc length now; driven along it since the last reset
        self.hold_s = 0.0  # s left of the wait before the reset (reset_hold_s)

    def _ground(self) -> None:
        """A textured ground quad with the road drawn on it (plus a collision plane)."""
        c = self.client
        image, (x0, x1, y0, y1) = self.geometry.texture()
        self.texture_gray = image.astype(np.float32).mean(axis=2)
        texel = self.cfg.track.texel_m
        # ground (x, y, 1) -> texture pixel (u, v, 1), pixel centres at integers
        self.ground_to_texel = np.array([[1 / texel, 0, -x0 / texel - 0.5], [0, -1 / texel, y1 / texel - 0.5], [0, 0, 1]])
        path = self._tmp / "track.png"
        cv2.imwrite(str(path), image[:, :, ::-1])
        vis = pybullet.createVisualShape(
            pybullet.GEOM_MESH, vertices=[[x0, y0, 0], [x1, y0, 0], [x1, y1, 0], [x0, y1, 0]],
            indices=[0, 1, 2, 0, 2, 3], uvs=[[0, 0], [1, 0], [1, 1], [0, 1]], normals=[[0, 0, 1]] * 4,
            physicsClientId=c,
        )  # fmt: skip
        col = pybullet.createCollisionShape(pybullet.GEOM_PLANE, physicsClientId=c)
        self.texture_rgb = image
        road = np.argwhere(image[:, :, 0] != image[0, 0, 0])  # not grass: the videos' overview
        self.scene_origin = np.maximum(road.min(axis=0) - 20, 0)
        self.scene_size = road.max(axis=0) + 20 - self.scene_origin
        ground = pybullet.createMultiBody(0, col, vis, physicsClientId=c)
        texture = pybullet.loadTexture(str(path), physicsClientId=c)
        pybullet.changeVisualShape(ground, -1, textureUniqueId=texture, rgbaColor=[1, 1, 1, 1], physicsClientId=c)

    def start_pose(self) -> tuple[float, float, float]:
        """Right-lane centre at the episode's start, along the lane; start=random draws a new
        arc length from the task's stream on every call."""
        s = self.cfg.start_s if self.cfg.start == "fixed" else float(self.rng.uniform(0.0, self.geometry.length))
        x, y, h = (a[0] for a in self.geometry.centre(np.array([s])))
        off = self.cfg.track.lane_width_m / 2
        return x + off * math.sin(h), y - off * math.cos(h), h

    def errors(self) -> tuple[float, float, float]:
        """(d_err m signed, beta_err deg signed, lateral offset from the centre line m)."""
        return self._on_track()[1:]

    def _on_track(self) -> tuple[float, float, float, float]:
        """(arc length s m along the centre line, then `errors()`), of the car's pose."""
        x, y, yaw = self.vehicle.pose.tolist()
        s, lateral, heading = self.geometry.project_point(x, y)
        d_err = lateral + self.cfg.track.lane_width_m / 2  # the right lane's centre is at -w/2
        beta = math.degrees(math.remainder(yaw - heading, 2 * math.pi))
        return s, d_err, beta, lateral

    def ground_offsets(self, rows: np.ndarray, cols: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Where pixels (rows, cols) see the ground in the car's frame: (ahead m, left m)."""
        cfg = self.cfg
        pitch, tan_v = math.radians(cfg.camera_pitch_deg), math.tan(math.radians(cfg.camera_fov_deg) / 2)
        ndc_x = (2 * (cols + 0.5) / cfg.width - 1) * tan_v * cfg.width / cfg.height
        ndc_y = (1 - 2 * (rows + 0.5) / cfg.height) * tan_v
        # forward (cos p, 0, -sin p), up (sin p, 0, cos p), right (0, -1, 0) in the car's frame
        ahead = math.cos(pitch) + ndc_y * math.sin(pitch)
        down = math.sin(pitch) - ndc_y * math.cos(pitch)
        t = cfg.camera_height_m / down
        return cfg.camera_forward_m + t * ahead, -t * ndc_x

    def desired_action(self, region: np.ndarray) -> np.ndarray:
        """The steering (deg, + left) a hand-wired driver gives to events in the pixels
        `region`: away from the side they are on, the more the nearer to the lane centre
        (full turn at the centre, half at the lane's own lines, none a lane width beyond)."""
        rows, cols = np.nonzero(region)
        _, left = self.ground_offsets(rows, cols)
        lateral = float(np.mean(left))
        width = self.cfg.track.lane_width_m
        strength = max(0.0, 1.0 - abs(lateral) / width)
        return np.array([-math.copysign(30.0 * strength, lateral)])

    def _camera(self) -> tuple[tuple[float, float, float], ...]:
        """Camera position, viewing direction and up vector in the world."""
        cfg = self.cfg
        x, y, yaw = self.vehicle.pose.tolist()
        pitch = math.radians(cfg.camera_pitch_deg)
        cy, sy, cp, sp = math.cos(yaw), math.sin(yaw), math.cos(pitch), math.sin(pitch)
        eye = (x + cfg.camera_forward_m * cy, y + cfg.camera_forward_m * sy, cfg.camera_height_m)
        return eye, (cy * cp, sy * cp, -sp), (cy * sp, sy * sp, cp)

    def render(self) -> np.ndarray:
        """The camera frame: float32 gray levels 0..255 (mean of R, G, B)."""
        if self.cfg.renderer == "homography":
            return self._render_homography()
        cfg = self.cfg
        eye, forward, up = self._camera()
        target = [e + f for e, f in zip(eye, forward)]
        view = pybullet.computeViewMatrix(list(eye), target, list(up), physicsClientId=self.client)
        _, _, rgba, _, _ = pybullet.getCameraImage(
            cfg.width, cfg.height, view, self.proj, renderer=pybullet.ER_TINY_RENDERER, physicsClientId=self.client
        )
        return np.asarray(rgba, dtype=np.float32).reshape(cfg.height, cfg.width, 4)[:, :, :3].mean(axis=2)

    def _render_homography(self) -> np.ndarray:
        """Warp the ground texture: the rays through the corner pixels' centres meet the ground
        plane at four points, which fix the texture-to-image homography. Scalar math for the
        four points: numpy's per-call overhead on (4, 3) arrays cost more than the warp."""
        cfg = self.cfg
        (ex, ey, ez), (fx, fy, fz), (ux, uy, uz) = self._camera()
        rx, ry, rz = fy * uz - fz * uy, fz * ux - fx * uz, fx * uy - fy * ux  # right = forward x up
        a, b, c, d = self._texel_affine
        corners = []
        for nx, ny in self._corner_ndc_pairs:
            dx, dy, dz = fx + nx * rx + ny * ux, fy + nx * ry + ny * uy, fz + nx * rz + ny * uz
            t = -ez / dz
            corners.append(((ex + t * dx) * a + b, (ey + t * dy) * c + d))
        h = cv2.getPerspectiveTransform(np.array(corners, np.float32), self._corner_pixels)
        return cv2.warpPerspective(self.texture_gray, h, (cfg.width, cfg.height), flags=cv2.INTER_LINEAR,
                                   borderMode=cv2.BORDER_CONSTANT, borderValue=self._grass)  # fmt: skip

    def scene(self, size: int) -> np.ndarray:
        """The road from above with the car (dot) and its heading (line), for videos."""
        r0, c0 = self.scene_origin
        crop = self.texture_rgb[r0 : r0 + self.scene_size[0], c0 : c0 + self.scene_size[1]]
        scale = size / max(crop.shape[:2])
        image = cv2.resize(crop, (round(crop.shape[1] * scale), round(crop.shape[0] * scale)), interpolation=cv2.INTER_AREA)
        x, y, yaw = self.vehicle.pose
        u, v, _ = self.ground_to_texel @ np.array([x, y, 1.0])
        u, v = (u - c0) * scale, (v - r0) * scale
        tip = (u + 12 * math.cos(yaw), v - 12 * math.sin(yaw))
        cv2.line(image, (round(u), round(v)), (round(tip[0]), round(tip[1])), (255, 60, 0), 2)
        cv2.circle(image, (round(u), round(v)), 4, (255, 200, 0), -1)
        return image

    def reset(self, rng: np.random.Generator) -> np.ndarray:
        self.rng = rng  # draws the random starts (start=random)
        self._restart()
        return self.render()

    def step(self, action: np.ndarray, duration_s: float) -> StepResult:
        steer_deg = float(np.asarray(action).reshape(-1)[0])
        if self.hold_s > 0:  # off the lane, waiting for the reset (reset_hold_s): still, unrewarded
            _, d_err, beta, _ = self._on_track()
            self.hold_s -= duration_s
            if self.hold_s <= 1e-9:
                self._restart()
            return StepResult(self.render(), 0.0, {"resets": 0}, {"d_err_m": d_err, "beta_err_deg": beta, "steer_deg": steer_deg})
        self.vehicle.drive(math.radians(steer_deg), duration_s)
        self.on_lane_s += duration_s
        s, d_err, beta, lateral = self._on_track()
        in_lane = -self.cfg.track.lane_width_m <= lateral <= 0.0  # the right lane (the centre line at 0)
        if in_lane:
            self.episode_m += math.remainder(s - self.s, self.geometry.length)  # the closed track's wrap
        self.s = s
        reward = lane_reward(beta, d_err)
        off = not in_lane if self.cfg.reset_on == "right_lane" else abs(lateral) > self.cfg.track.lane_width_m
        if off:
            self.episodes.append((self.on_lane_s, self.episode_m))
            self.hold_s = self.cfg.reset_hold_s
            if self.hold_s <= 0:
                self._restart()
        info = {"d_err_m": d_err, "beta_err_deg": beta, "steer_deg": steer_deg}
        return StepResult(self.render(), reward, {"resets": int(off)}, info)

    def _restart(self) -> None:
        """The car back at the start: a new episode."""
        self.vehicle.reset(*self.start_pose())
        self.on_lane_s, self.episode_m, self.hold_s = 0.0, 0.0, 0.0
        self.s = self._on_track()[0]  # the jump back to the start is no progress

    def bin_metrics(self) -> dict[str, float]:
        """Means over the lane episodes (start to reset) that ended in the bin; if none ended,
        the running one's values so far (lower bounds):
        time_on_lane_s: the episodes' length (the paper's measure);
        distance_on_lane_m: the distance driven along the centre line in the lane's direction
            while in the right lane, per episode: staying on the road without following the
            lane cannot raise it (~0 when circling or in the left lane, < 0 when driving the
            lane backwards; about time x speed when following it)."""
        ended = np.array(self.episodes).reshape(-1, 2)
        time_s, distance_m = ended.mean(axis=0) if len(ended) else (self.on_lane_s, self.episode_m)
        self.episodes = []
        return {"time_on_lane_s": float(time_s), "distance_on_lane_m": float(distance_m)}

    def state(self) -> dict:
        # the bicycle's pose lives in Python, the racecar's in pybullet
        return {"bullet": bullet_state(self.client), "pose": np.array(self.vehicle.pose),
                "on_lane_s": self.on_lane_s, "episodes": list(self.episodes), "rng": self.rng,
                "track_s": (self.s, self.episode_m), "hold_s": self.hold_s}  # fmt: skip

    def restore(self, state: dict) -> None:
        restore_bullet(self.client, state["bullet"])
        if isinstance(self.vehicle, Bicycle):
            self.vehicle.pose = state["pose"]
        self.on_lane_s, self.episodes, self.rng = state["on_lane_s"], state["episodes"], state["rng"]
        self.s, self.episode_m = state["track_s"]
        self.hold_s = state["hold_s"]

    def close(self) -> None:
        if self.client is not None and pybullet.isConnected(self.client):
            pybullet.disconnect(self.client)
        self.client = None
        shutil.rmtree(self._tmp, ignore_errors=True)
