# SPDX-License-Identifier: MIT
"""The robot's cameras: pinhole models at the mount points, rendering what they see at the app's resolution.

The lens is the common OV7670 module's, a 3.6 mm focal length over the sensor's 640 x 3.6 um wide array:
2 atan(1.152 / 3.6) = 35.5 degrees across, 27.0 up and down, the same at every resolution (the capture keeps
every SCALE-th pixel). Mounts, after the paper's robots: the front camera 9 cm ahead of the wheel axle and
10 cm up, looking straight ahead; two front cameras side by side 4 cm apart, each turned out by half the field
of view so their views meet at the middle and do not overlap (camera 0 the left one, as the merge expects); the
rear camera 8 cm behind the axle and 12 cm up, looking back, on the pan servo.

A picture: a wall above the horizon and the floor below it, greys with per-pixel sensor noise, and each ball as a
shaded disc, the nearest painted last; the lighting scales it all, and the sensor's automatic exposure, which the
cores' OV7670 table turns on (COM8: AEC and AGC), scales it back: each frame's gain brings the mean level toward
AEC_TARGET, from the last frame's mean, within the gain range (the camera has run before a scene starts: its first
frame is exposed for the scene's light).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from robobench.sim.world import Ball, Robot, World

HFOV = 2 * math.atan(640 * 3.6e-6 / 2 / 3.6e-3)
WALL_GREY, FLOOR_GREY, NOISE = 135, 105, 18
AEC_TARGET = (WALL_GREY + FLOOR_GREY) / 2  # the mean level automatic exposure holds: the room's at lighting 1
AEC_GAIN = (0.25, 4.0)  # exposure and gain together, as far as the scenes' lighting asks


@dataclass(frozen=True)
class Mount:
    forward_m: float
    left_m: float
    height_m: float
    yaw: float  # relative to the robot's heading, counter-clockwise
    on_servo: bool = False


FRONT = Mount(0.09, 0.0, 0.10, 0.0)  # the one front camera; also where the robot's front is measured from


def mounts(front: int, rear: int) -> list[Mount]:
    """The cameras of an app, in the order of its camera ports."""
    if front == 1:
        cameras = [FRONT]
    else:
        cameras = [Mount(FRONT.forward_m, 0.02, FRONT.height_m, HFOV / 2),
                   Mount(FRONT.forward_m, -0.02, FRONT.height_m, -HFOV / 2)]
    if rear:
        cameras.append(Mount(-0.08, 0.0, 0.12, math.pi, on_servo=True))
    return cameras


def pose(robot: Robot, mount: Mount) -> tuple[float, float, float]:
    """The camera's (x, y, yaw) in the world; the servo turns a positive pan toward the camera's right."""
    cos, sin = math.cos(robot.heading), math.sin(robot.heading)
    x = robot.x + mount.forward_m * cos - mount.left_m * sin
    y = robot.y + mount.forward_m * sin + mount.left_m * cos
    return x, y, robot.heading + mount.yaw - (robot.pan if mount.on_servo else 0.0)


def bearing(robot: Robot, mount: Mount, ball: Ball) -> float:
    """The ball's angle from the camera's axis, positive to the camera's right, in radians."""
    x, y, yaw = pose(robot, mount)
    angle = math.atan2(ball.y - y, ball.x - x) - yaw
    return -math.atan2(math.sin(angle), math.cos(angle))


def focal_pixels(width: int) -> float:
    return width / 2 / math.tan(HFOV / 2)


def render(world: World, mount: Mount, width: int, height: int) -> np.ndarray:
    """(height, width, 3) 8-bit RGB: what the camera at ``mount`` sees now."""
    rng = world.rng
    f = focal_pixels(width)
    image = np.empty((height, width, 3), dtype=np.float32)
    image[: height // 2] = WALL_GREY
    image[height // 2:] = FLOOR_GREY
    cx, cy, yaw = pose(world.robot, mount)
    forward, right = np.array([math.cos(yaw), math.sin(yaw)]), np.array([math.sin(yaw), -math.cos(yaw)])
    seen = []
    for ball in world.balls:
        offset = np.array([ball.x - cx, ball.y - cy])
        depth = float(offset @ forward)
        if depth > 0.05:
            seen.append((depth, float(offset @ right), ball))
    ys, xs = np.ogrid[0:height, 0:width]
    for depth, across, ball in sorted(seen, key=lambda s: -s[0]):
        u = width / 2 + f * across / depth
        v = height / 2 + f * (mount.height_m - ball.radius) / depth
        r = f * ball.radius / depth
        if u + r < 0 or u - r >= width or v + r < 0 or v - r >= height:
            continue
        inside = (xs - u) ** 2 + (ys - v) ** 2
        disc = inside <= r * r
        shade = 1.0 - 0.2 * inside[disc] / max(r * r, 1e-6)  # a little darker toward the rim
        image[disc] = np.array(ball.rgb, dtype=np.float32) * shade[:, None]
    image += rng.normal(0, NOISE, size=(height, width, 1)).astype(np.float32)
    lit = image * world.lighting
    gain = world.exposure.get(mount)
    if gain is None:  # exposed for the light already
        gain = _within(AEC_TARGET / max(float(lit.mean()), 1.0))
    picture = np.clip(lit * gain, 0, 255)
    world.exposure[mount] = _within(gain * (AEC_TARGET / max(float(picture.mean()), 1.0)) ** 0.5)
    return picture.astype(np.uint8)


def _within(gain: float) -> float:
    return min(max(gain, AEC_GAIN[0]), AEC_GAIN[1])
