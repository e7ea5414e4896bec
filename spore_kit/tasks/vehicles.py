"""Vehicles of the lane-following task: an exact kinematic bicycle, or pybullet's racecar.

Both drive at a constant speed and take a front steering angle (rad, positive = left); both
report the planar pose (x, y, yaw) the camera is mounted on, so a shaking chassis does not
shake the camera.
"""

from __future__ import annotations

import math

import numpy as np
from spore_kit.tasks.bullet import pybullet
import pybullet_data

__all__ = ["Bicycle", "Racecar"]

RACECAR_WHEELBASE_M = 0.325  # pybullet_data racecar.urdf, rear axle to steering hinges
RACECAR_WHEEL_RADIUS_M = 0.05


class Bicycle:
    """Kinematic bicycle integrated exactly: a circular arc of radius L/tan(delta) per step."""

    def __init__(self, speed_mps: float, wheelbase_m: float, physics_dt: float):
        self.speed, self.wheelbase, self.dt = speed_mps, wheelbase_m, physics_dt
        self.pose = np.zeros(3)

    def reset(self, x: float, y: float, yaw: float) -> None:
        self.pose = np.array([x, y, yaw], float)

    def drive(self, steer_rad: float, duration_s: float) -> None:
        x, y, yaw = self.pose.tolist()  # plain floats: numpy scalars' arithmetic costs more
        v, t = self.speed, duration_s  # constant steering over the interval: one exact arc
        omega = v * math.tan(steer_rad) / self.wheelbase
        if abs(omega) < 1e-12:
            x, y = x + v * t * math.cos(yaw), y + v * t * math.sin(yaw)
        else:
            yaw1 = yaw + omega * t
            x += v / omega * (math.sin(yaw1) - math.sin(yaw))
            y -= v / omega * (math.cos(yaw1) - math.cos(yaw))
            yaw = yaw1
        self.pose = np.array([x, y, yaw])

    def close(self) -> None:
        pass


class Racecar:
    """pybullet_data's racecar with physics: rear wheels at the speed, steering hinges servoed."""

    def __init__(self, client: int, speed_mps: float, wheelbase_m: float, physics_dt: float):
        self.client, self.dt = client, physics_dt
        self.scale = wheelbase_m / RACECAR_WHEELBASE_M
        self.wheel_speed = speed_mps / (RACECAR_WHEEL_RADIUS_M * self.scale)
        path = pybullet_data.getDataPath() + "/racecar/racecar.urdf"
        self.car = pybullet.loadURDF(path, [0, 0, 0.05 * self.scale], globalScaling=self.scale, physicsClientId=client)
        self.wheels, self.steering = (2, 3, 5, 7), (4, 6)

    @property
    def pose(self) -> np.ndarray:
        pos, orn = pybullet.getBasePositionAndOrientation(self.car, physicsClientId=self.client)
        yaw = pybullet.getEulerFromQuaternion(orn)[2]
        return np.array([pos[0], pos[1], yaw])

    def reset(self, x: float, y: float, yaw: float) -> None:
        c = self.client
        orn = pybullet.getQuaternionFromEuler([0, 0, yaw])
        pybullet.resetBasePositionAndOrientation(self.car, [x, y, 0.05 * self.scale], orn, physicsClientId=c)
        pybullet.resetBaseVelocity(self.car, [0, 0, 0], [0, 0, 0], physicsClientId=c)
        for j in range(pybullet.getNumJoints(self.car, physicsClientId=c)):
            pybullet.resetJointState(self.car, j, 0.0, 0.0, physicsClientId=c)

    def drive(self, steer_rad: float, duration_s: float) -> None:
        c = self.client
        for j in self.wheels:
            pybullet.setJointMotorControl2(self.car, j, pybullet.VELOCITY_CONTROL, targetVelocity=self.wheel_speed,
                                           force=10 * self.scale**3, physicsClientId=c)  # fmt: skip
        for j in self.steering:
            pybullet.setJointMotorControl2(self.car, j, pybullet.POSITION_CONTROL, targetPosition=steer_rad, physicsClientId=c)
        for _ in range(int(round(duration_s / self.dt))):
            pybullet.stepSimulation(physicsClientId=c)

    def close(self) -> None:
        pass
