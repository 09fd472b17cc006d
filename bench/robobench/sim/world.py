# SPDX-License-Identifier: MIT
"""The closed loop's world: a floor, a GoPiGo3 differential drive and balls, in plain kinematics.

Plain kinematics, not a physics engine (pymunk): nothing here collides or slips. The robot is a unicycle
whose two wheels follow their commanded speeds through a first-order lag, which is what a GoPiGo3's speed
controller looks like from outside; the balls move on their own paths and the robot never touches them (a
scene ends when it is within reach). That keeps a step exact, deterministic and cheap, and adds no dependency.

Frame of reference: x forward of the robot's start, y to its left, heading counter-clockwise from x, metres,
radians, seconds. Wheel speeds are in the driver's degrees per second of wheel rotation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from robobench.sim import gopigo3
from robobench.sim.gopigo3 import Command

SERVO_CENTER_US, SERVO_RANGE_US = 1500, 500  # servo_pan's CENTER_US and RANGE_US: +-90 degrees


@dataclass(frozen=True)
class DriveModel:
    """The motors as parameters: the speed controller's time constant, the wheels' speed limit and the servo's
    slew rate (an SG90 turns 60 degrees in 0.1 s)."""

    time_constant_s: float = 0.1
    limit_dps: float = 1000.0
    servo_dps: float = 600.0


@dataclass(frozen=True)
class Faults:
    """Robots wired wrong, for the tests that a wrong robot fails the loop (not a --world setting): the motors
    swapped left for right, both motors' polarity reversed, or a drive that cannot turn a wheel backwards (it takes
    the command's magnitude)."""

    swapped: bool = False
    reversed: bool = False
    no_reverse: bool = False


@dataclass
class Robot:
    x: float = 0.0
    y: float = 0.0
    heading: float = 0.0
    drive: DriveModel = field(default_factory=DriveModel)
    faults: Faults = field(default_factory=Faults)
    wheel_dps: list[float] = field(default_factory=lambda: [0.0, 0.0])  # left, right: what the wheels turn at
    target_dps: list[float] = field(default_factory=lambda: [0.0, 0.0])  # what the board was told
    pan: float = 0.0  # the rear servo's angle, positive toward the rear camera's right
    pan_target: float = 0.0

    def command(self, command: Command) -> None:
        """What the GoPiGo3 does with one message. A power is a fraction of the speed limit (no load)."""
        if command.kind in (gopigo3.SET_MOTOR_DPS, gopigo3.SET_MOTOR_PWM):
            value = float(command.value)  # type: ignore[arg-type]
            if command.kind == gopigo3.SET_MOTOR_PWM:
                value = 0.0 if value == -128 else value / 100 * self.drive.limit_dps
            value = -value if self.faults.reversed else value
            value = abs(value) if self.faults.no_reverse else value
            masks = (gopigo3.MOTOR_RIGHT, gopigo3.MOTOR_LEFT) if self.faults.swapped else \
                (gopigo3.MOTOR_LEFT, gopigo3.MOTOR_RIGHT)
            for wheel, mask in enumerate(masks):
                if command.port & mask:
                    self.target_dps[wheel] = max(-self.drive.limit_dps, min(self.drive.limit_dps, value))
        elif command.kind == gopigo3.SET_SERVO:
            us = float(command.value)  # type: ignore[arg-type]
            self.pan_target = (us - SERVO_CENTER_US) / SERVO_RANGE_US * math.pi / 2

    def wheel_speed_dps(self) -> float:
        """The faster wheel's speed, either way: how far the robot is from rest."""
        return max(abs(dps) for dps in self.wheel_dps)

    def advance(self, seconds: float) -> None:
        """Move for ``seconds``: the wheels' lag solved exactly, the pose integrated in small steps."""
        steps = max(1, math.ceil(seconds / 0.002))
        dt = seconds / steps
        decay = math.exp(-dt / self.drive.time_constant_s)
        metres_per_degree = math.pi * gopigo3.WHEEL_DIAMETER_M / 360
        mean_of_lag = self.drive.time_constant_s / dt * (1 - decay)  # the lag's mean over a step, exactly
        for _ in range(steps):
            mean = [0.0, 0.0]
            for wheel in (0, 1):
                target, start = self.target_dps[wheel], self.wheel_dps[wheel]
                mean[wheel] = target + (start - target) * mean_of_lag
                self.wheel_dps[wheel] = target + (start - target) * decay
            left, right = (dps * metres_per_degree for dps in mean)
            speed, turn = (left + right) / 2, (right - left) / gopigo3.WHEEL_BASE_M
            mid_heading = self.heading + turn * dt / 2
            self.x += speed * math.cos(mid_heading) * dt
            self.y += speed * math.sin(mid_heading) * dt
            self.heading += turn * dt
        slew = math.radians(self.drive.servo_dps) * seconds
        self.pan += max(-slew, min(slew, self.pan_target - self.pan))


@dataclass
class Ball:
    """A ball on the floor: a colour (8-bit RGB), a radius, and how it moves: ``still``, ``line`` (a velocity that
    rolling friction slows by ``deceleration`` m/s^2 until it stops) or ``random`` (a velocity that wanders, at most
    ``speed``, until ``stops_after_s``)."""

    x: float
    y: float
    radius: float
    rgb: tuple[int, int, int]
    motion: str = "still"
    vx: float = 0.0
    vy: float = 0.0
    speed: float = 0.0
    deceleration: float = 0.0
    stops_after_s: float = math.inf
    age_s: float = 0.0

    def advance(self, seconds: float, rng: np.random.Generator) -> None:
        self.age_s += seconds
        if self.motion == "random":
            if self.age_s >= self.stops_after_s:
                self.vx = self.vy = 0.0
            else:
                self.vx += rng.normal(0, self.speed) * seconds * 2
                self.vy += rng.normal(0, self.speed) * seconds * 2
                norm = math.hypot(self.vx, self.vy)
                if norm > self.speed:
                    self.vx, self.vy = self.vx * self.speed / norm, self.vy * self.speed / norm
        elif self.motion == "line" and self.deceleration:
            norm = math.hypot(self.vx, self.vy)
            if norm > 0:
                slower = max(0.0, norm - self.deceleration * seconds) / norm
                self.vx, self.vy = self.vx * slower, self.vy * slower
        if self.motion != "still":
            self.x += self.vx * seconds
            self.y += self.vy * seconds

    @property
    def moving(self) -> bool:
        return self.motion != "still" and (self.vx != 0.0 or self.vy != 0.0)


@dataclass
class World:
    robot: Robot
    balls: list[Ball]
    lighting: float = 1.0  # scales every colour the cameras see
    rng: np.random.Generator = field(default_factory=lambda: np.random.default_rng(0))
    exposure: dict = field(default_factory=dict)  # each camera's (its mount's) automatic exposure gain, camera.py

    def advance(self, seconds: float) -> None:
        self.robot.advance(seconds)
        for ball in self.balls:
            ball.advance(seconds, self.rng)
