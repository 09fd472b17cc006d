# SPDX-License-Identifier: MIT
"""Scenes and the closed loop that plays them: render every camera, run the RTL for a frame, apply its GoPiGo3
messages at the moments it sent them, move the world a frame period, again.

A scene is seeded: the robot starts at the origin facing +x, the ball (the app's front colour, 15 cm across)
somewhere in view 1.0 to 1.6 m away, a few balls of other colours about, the lighting 0.85 to 1.1 (or as
given). ``kind``: ``still``, ``line`` (the ball rolls across at 8 cm/s), ``random`` (it wanders at up to 10 cm/s)
or ``behind`` (the ball is behind the robot, which must not chase it). Apps with a rear camera get a second ball
of the rear colour behind the robot, rolling across, and are scored on its bearing.

Reached: the ball's centre within REACH_FACTOR x the distance at which it fills the proximity-5 share of a frame
(where the motor law stops), from the robot's front, before the time limit.
"""

from __future__ import annotations

import math
import statistics
import time
from collections.abc import Callable, Collection, Sequence
from dataclasses import dataclass, field, fields
from itertools import pairwise

import numpy as np

from robobench.errors import RobobenchError
from robobench.sim import camera, gopigo3
from robobench.sim.rtl import CLK_HZ, FRAME_SECONDS, RtlConfig, RtlRobot, build_model, in_order
from robobench.sim.world import Ball, DriveModel, Robot, World

KINDS = ("still", "line", "random", "behind")
BALL_RADIUS_M = 0.075
FRONT_RGB, REAR_RGB = (230, 30, 20), (25, 220, 30)  # follower's FRONT_COLOR red and REAR_COLOR green
DISTRACTOR_RGB = ((20, 40, 230), (230, 220, 30), (30, 210, 220), (220, 30, 220))  # blue, yellow, cyan, magenta
REACH_FACTOR = 1.2
TIME_LIMIT_S = 15.0
SETTLE_S = 1.0  # the rear bearing is scored after this, once the servo has had time to find the ball


def stop_distance(width: int, height: int, radius: float = BALL_RADIUS_M) -> float:
    """Camera to ball centre where the ball covers 16/150 of the frame (proximity 5: the motor law's stop)."""
    disc = math.sqrt(16 * width * height / 150 / math.pi)
    return camera.focal_pixels(width) * radius / disc


def reach_distance(config: RtlConfig) -> float:
    return REACH_FACTOR * stop_distance(config.width, config.height)


@dataclass
class Scene:
    index: int
    seed: int
    kind: str
    world: World
    time_limit_s: float = TIME_LIMIT_S


START_DISTANCES_M = (1.0, 1.6)  # where a scene's ball starts: this far away,
START_BEARINGS = (-0.8, 0.8)  # at this fraction of the front view's half angle (behind: +-0.6 rad about the rear)


def make_scene(config: RtlConfig, seed: int, index: int, kind: str = "still",
               drive: DriveModel | None = None, lighting: float | None = None,
               start: tuple[float, float] | None = None) -> Scene:
    """Scene ``index`` of ``seed``; ``start`` (distance in m, bearing as a fraction of the half view) places the
    ball instead of the draw, everything else drawn as ever."""
    if kind not in KINDS:
        raise ValueError(f"scene kind {kind!r}: one of {', '.join(KINDS)}")
    rng = np.random.default_rng([seed, index])
    front = config.parameters["FRONT"]
    half_view = camera.HFOV / 2 * front
    distance = rng.uniform(*START_DISTANCES_M)
    angle = math.pi + rng.uniform(-0.6, 0.6) if kind == "behind" else rng.uniform(*START_BEARINGS) * half_view
    if start is not None:
        distance, angle = start[0], start[1] * half_view
    ball = Ball(camera.FRONT.forward_m + distance * math.cos(angle), distance * math.sin(angle), BALL_RADIUS_M,
                FRONT_RGB)
    across = rng.choice([-1.0, 1.0])
    if kind == "line":
        ball.motion, ball.vx, ball.vy = "line", -0.08 * across * math.sin(angle), 0.08 * across * math.cos(angle)
    elif kind == "random":
        ball.motion, ball.speed = "random", 0.10
    balls = [ball]
    if config.parameters.get("REAR", 0):
        rear_angle = math.pi + rng.uniform(-0.6, 0.6) * camera.HFOV / 2  # in the rear camera's view
        rear = Ball(-0.08 + 1.2 * math.cos(rear_angle), 1.2 * math.sin(rear_angle), BALL_RADIUS_M, REAR_RGB, "line")
        rear.vx, rear.vy = 0.0, 0.12 * across
        balls.append(rear)
    for _ in range(rng.integers(0, 3)):
        where, far = rng.uniform(-math.pi, math.pi), rng.uniform(1.5, 3.0)
        if abs(math.remainder(where - angle, 2 * math.pi)) < 0.5:
            continue  # not in front of the target
        rgb = DISTRACTOR_RGB[rng.integers(len(DISTRACTOR_RGB))]
        balls.append(Ball(far * math.cos(where), far * math.sin(where), BALL_RADIUS_M, rgb))
    drawn = float(rng.uniform(0.85, 1.1))
    world = World(Robot(drive=drive or DriveModel()), balls, drawn if lighting is None else lighting,
                  np.random.default_rng([seed, index, 1]))
    return Scene(index, seed, kind, world)


@dataclass
class SceneResult:
    index: int
    seed: int
    kind: str
    reached: bool
    time_to_reach_s: float | None
    frames: int
    simulated_s: float
    wall_s: float
    final_distance_m: float
    travelled_m: float
    rear_bearing_error_deg: float | None
    in_view_share: float  # of the frames after SETTLE_S, those with the ball inside the front cameras' view
    path: list[tuple[float, float, float]] = field(repr=False, default_factory=list)  # robot x, y, heading
    balls: list[list[tuple[float, float]]] = field(repr=False, default_factory=list)  # per ball, x, y
    pictures: list[list[np.ndarray]] = field(repr=False, default_factory=list)  # kept with record_pictures
    pans: list[float] = field(repr=False, default_factory=list)  # the rear servo's angle, per frame
    ball_rgb: list[tuple[int, int, int]] = field(repr=False, default_factory=list)

    def summary(self) -> dict[str, object]:
        """What ``--json`` prints of a scene."""
        return {f.name: getattr(self, f.name) for f in fields(self) if f.repr}  # the per-frame records are repr=False


def front_distance(robot: Robot, ball: Ball) -> float:
    x, y, _ = camera.pose(robot, camera.FRONT)
    return math.hypot(ball.x - x, ball.y - y)


def run_scene(config: RtlConfig, scene: Scene, record_pictures: bool = False,
              stop_when_reached: bool = True) -> SceneResult:
    world, robot = scene.world, scene.world.robot
    mounts = camera.mounts(config.parameters["FRONT"], config.parameters.get("REAR", 0))
    target = world.balls[0]
    rear_ball = world.balls[1] if config.parameters.get("REAR", 0) else None
    reach = reach_distance(config)
    path, balls, pictures, rear_errors, in_view, pans = [], [[] for _ in world.balls], [], [], [], []
    half_view = camera.HFOV / 2 * config.parameters["FRONT"]
    reached_at: float | None = None
    start = time.perf_counter()
    frames = 0
    now = 0.0
    with RtlRobot(config) as rtl:
        while now < scene.time_limit_s:
            images = [camera.render(world, mount, config.width, config.height) for mount in mounts]
            if record_pictures:
                pictures.append(images)
            report = rtl.frame(images)
            frame_start, moved = now, 0.0
            for cycle, message in report.messages:
                at = (cycle - report.start_cycle) / CLK_HZ
                world.advance(at - moved)
                moved = at
                try:
                    robot.command(gopigo3.decode(message))
                except gopigo3.MessageError as error:
                    raise RobobenchError(f"{config.app}, scene {scene.index}, frame {frames}: the RTL "
                                         f"sent a message the GoPiGo3 would not take: {error}") from None
            world.advance(FRAME_SECONDS - moved)
            now = frame_start + FRAME_SECONDS
            frames += 1
            path.append((robot.x, robot.y, robot.heading))
            pans.append(robot.pan)
            for track, ball in zip(balls, world.balls, strict=True):
                track.append((ball.x, ball.y))
            if now >= SETTLE_S:
                in_view.append(abs(camera.bearing(robot, camera.FRONT, target)) < half_view)
                if rear_ball is not None:
                    rear_errors.append(abs(math.degrees(camera.bearing(robot, mounts[-1], rear_ball))))
            if reached_at is None and front_distance(robot, target) <= reach:
                reached_at = now
                if stop_when_reached:
                    break
    travelled = sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in pairwise(path))
    return SceneResult(scene.index, scene.seed, scene.kind, reached_at is not None, reached_at, frames, now,
                       time.perf_counter() - start, front_distance(robot, target), travelled,
                       statistics.fmean(rear_errors) if rear_errors else None,
                       statistics.fmean(in_view) if in_view else 1.0, path, balls, pictures, pans,
                       [ball.rgb for ball in world.balls])


def run_scenes(config: RtlConfig, scenes: Sequence[Scene], jobs: int = 2,
               on_result: Callable[[SceneResult], None] = lambda _: None, stop_when_reached: bool = True,
               record_pictures_of: Collection[int] = ()) -> list[SceneResult]:
    """Every scene, ``jobs`` at a time (each its own model process), in scene order; on_result as each ends. The
    scenes whose index is in ``record_pictures_of`` keep their camera pictures (for an animation)."""
    build_model(config)  # once, before the scenes start in parallel

    def play(scene: Scene) -> SceneResult:
        return run_scene(config, scene, scene.index in record_pictures_of, stop_when_reached)

    return in_order(scenes, play, jobs, on_result)


@dataclass(frozen=True)
class Summary:
    scenes: int
    reached: int
    success_rate: float
    median_time_to_reach_s: float | None
    frames: int
    wall_s: float
    frames_per_second: float  # frames of one loop per second of its own wall time, the median over scenes
    rear_bearing_error_deg: float | None


def summarize(results: Sequence[SceneResult], wall_s: float) -> Summary:
    times = [r.time_to_reach_s for r in results if r.time_to_reach_s is not None]
    rear = [r.rear_bearing_error_deg for r in results if r.rear_bearing_error_deg is not None]
    reached = sum(r.reached for r in results)
    return Summary(len(results), reached, reached / len(results) if results else 0.0,
                   statistics.median(times) if times else None, sum(r.frames for r in results), wall_s,
                   statistics.median(r.frames / r.wall_s for r in results) if results else 0.0,
                   statistics.fmean(rear) if rear else None)


def scenes_of(config: RtlConfig, count: int, seed: int, kind: str, drive: DriveModel | None = None,
              lighting: float | None = None, time_limit_s: float | None = None) -> list[Scene]:
    scenes = [make_scene(config, seed, index, kind, drive, lighting) for index in range(count)]
    for scene in scenes:
        scene.time_limit_s = time_limit_s or scene.time_limit_s
    return scenes


def corner_scenes(config: RtlConfig, seed: int, kind: str = "still") -> list[Scene]:
    """The corners of the drawn starts and the middle of each edge: nearest and farthest, dead ahead and at either
    edge of the drawn bearings (six scenes): the extremes of the random starts, few enough for the suite."""
    starts = [(d, b) for d in START_DISTANCES_M for b in (START_BEARINGS[0], 0.0, START_BEARINGS[1])]
    return [make_scene(config, seed, index, kind, start=start) for index, start in enumerate(starts)]
