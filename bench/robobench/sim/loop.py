# SPDX-License-Identifier: MIT
"""Scenes and the closed loop that plays them: render every camera, run the RTL for a frame, apply its GoPiGo3
messages at the moments it sent them, move the world a frame period, again.

A scene is seeded: the robot starts at the origin facing +x, the ball (the app's front colour, 15 cm across)
anywhere in view from 0.4 m (nearer than the motor law stops: the robot must back off) out to where the detector
still sees it, a few balls of other colours about, near colours among them, the lighting 0.6 to 1.3. ``kind``:
``still``, ``line`` (the ball rolls across and slows to a stop), ``random`` (it wanders, then stops), ``mixed``
(each scene one of those three) or ``behind`` (the ball is behind the robot, which must not chase it). Apps with a
rear camera get a second ball of the rear colour behind the robot, rolling across, and are scored on its bearing.

Reached means what the app is for (StopBand): the robot has come to rest (no wheel faster than REST_DPS for REST_S)
by a ball at rest, facing it (the ball's centre within FACING_SHARE of its own angular radius of the front's
axis: the detector's centred rule holds a tenth), at a distance inside the band the app's own proximity
thresholds give (from where the ball fills PROX_T6 of a frame to where it fills PROX_T5, each widened by
BAND_MARGIN), and never nearer than the ball's radius and half the robot's length (a collision ends the scene).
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
from robobench.sim.world import Ball, DriveModel, Faults, Robot, World

KINDS = ("still", "line", "random", "mixed", "behind")
BALL_RADIUS_M = 0.075
ROBOT_HALF_LENGTH_M = 0.115  # the GoPiGo3's body is about 23 cm long: its axle to its front bumper
FRONT_RGB, REAR_RGB = (230, 30, 20), (25, 220, 30)  # follower's FRONT_COLOR red and REAR_COLOR green
# Distractors: other colours, and colours near the front one's (orange, pink, a deep magenta, brown-red with too
# much green) that its colour rule must refuse.
DISTRACTOR_RGB = ((20, 40, 230), (230, 220, 30), (30, 210, 220), (220, 30, 220), (235, 130, 30), (230, 110, 150),
                  (200, 100, 60))
TIME_LIMIT_S = 25.0  # from the farthest start the motor law's last proximity steps are slow: about 16 s
SETTLE_S = 1.0  # the rear bearing is scored after this, once the servo has had time to find the ball
REST_DPS, REST_S = 10.0, 0.5  # at rest: no wheel faster than 10 degrees a second (0.6 cm/s), for half a second
# Settled elsewhere this long (out of the band, or not facing it), by a ball at rest: in place, within SETTLED_M and
# SETTLED_RAD, at rest or dithering: the RTL sees much the same picture frame after frame, so it stays; the scene
# ends, not reached.
SETTLED_S, SETTLED_M, SETTLED_RAD = 1.0, 0.01, math.radians(3.0)
HOLD_S = 0.5  # once reached, the scene runs on this long: the robot must stay where it came to rest
# The detector counts the pixels its colour rule passes, fewer than the whole disc (its rim is shaded, the sensor
# noisy), so it sees the ball a little farther than it is; and the wheels lag: the band's edges, 20 % wider.
BAND_MARGIN = 0.2
FACING_SHARE = 0.25  # of the ball's angular radius
NEAREST_START_M = 0.4  # nearer than the stop band: the robot must reverse
FARTHEST_SHARE = 0.95  # of the distance where the ball fills PROX_T1 (beyond it the detector sees nothing)
START_BEARING = 0.95  # of the front view's half angle, either way


def proximity_distance(config: RtlConfig, level: int, radius: float = BALL_RADIUS_M) -> float:
    """Front camera to ball centre where a ball in view, whole, covers the app's proximity threshold ``level``
    (PROX_Tk = 2**(k-1) x WIDTH x HEIGHT / 150 pixels, camera_line's default)."""
    disc = math.sqrt(2 ** (level - 1) * config.width * config.height / 150 / math.pi)
    return camera.focal_pixels(config.width) * radius / disc


@dataclass(frozen=True)
class StopBand:
    """Where a robot that reached the ball rests: the front-to-ball distances between proximity 6 (nearer: it
    backs off) and 5 (farther: it comes on), each widened by BAND_MARGIN; the bearing within which it faces it;
    how near its axle may come."""

    near_m: float
    far_m: float
    facing_rad: float
    closest_m: float = BALL_RADIUS_M + ROBOT_HALF_LENGTH_M

    def holds(self, distance: float, bearing: float) -> bool:
        return self.near_m <= distance <= self.far_m and abs(bearing) <= self.facing_rad


def stop_band(config: RtlConfig) -> StopBand:
    near, far = proximity_distance(config, 6), proximity_distance(config, 5)
    stop = (near + far) / 2
    return StopBand((1 - BAND_MARGIN) * near, (1 + BAND_MARGIN) * far,
                    FACING_SHARE * math.atan(BALL_RADIUS_M / stop))


def start_distances(config: RtlConfig) -> tuple[float, float]:
    """Where a scene's ball starts: from nearer than the app stops to where its detector still sees the ball."""
    return NEAREST_START_M, FARTHEST_SHARE * proximity_distance(config, 1)


@dataclass
class Scene:
    index: int
    seed: int
    kind: str
    world: World
    time_limit_s: float = TIME_LIMIT_S


def make_scene(config: RtlConfig, seed: int, index: int, kind: str = "mixed",
               drive: DriveModel | None = None, lighting: float | None = None,
               start: tuple[float, float] | None = None, faults: Faults | None = None,
               distances: tuple[float, float] | None = None) -> Scene:
    """Scene ``index`` of ``seed``; ``start`` (distance in m, bearing as a fraction of the half view) places the
    ball instead of the draw, everything else drawn as ever; ``faults`` wires the robot wrong (tests only);
    ``distances`` draws the start between those instead of start_distances."""
    if kind not in KINDS:
        raise ValueError(f"scene kind {kind!r}: one of {', '.join(KINDS)}")
    rng = np.random.default_rng([seed, index])
    front = config.parameters["FRONT"]
    half_view = camera.HFOV / 2 * front
    distance = rng.uniform(*(distances or start_distances(config)))
    angle = math.pi + rng.uniform(-0.6, 0.6) if kind == "behind" else rng.uniform(-1, 1) * START_BEARING * half_view
    if start is not None:
        distance, angle = start[0], start[1] * half_view
    ball = Ball(camera.FRONT.forward_m + distance * math.cos(angle), distance * math.sin(angle), BALL_RADIUS_M,
                FRONT_RGB)
    across = rng.choice([-1.0, 1.0])
    motion = str(rng.choice(["still", "still", "line", "random"])) if kind == "mixed" else kind
    speed = float(rng.uniform(0.06, 0.15))
    if motion == "line":  # rolls across the robot's view and slows to a stop in 1.5 to 4 s
        ball.motion, ball.deceleration = "line", 0.04
        ball.vx, ball.vy = -speed * across * math.sin(angle), speed * across * math.cos(angle)
    elif motion == "random":
        ball.motion, ball.speed, ball.stops_after_s = "random", 0.10, float(rng.uniform(2.0, 5.0))
    balls = [ball]
    if config.parameters.get("REAR", 0):
        rear_angle = math.pi + rng.uniform(-0.6, 0.6) * camera.HFOV / 2  # in the rear camera's view
        rear = Ball(-0.08 + 1.2 * math.cos(rear_angle), 1.2 * math.sin(rear_angle), BALL_RADIUS_M, REAR_RGB, "line")
        rear.vx, rear.vy = 0.0, 0.12 * across
        balls.append(rear)
    for _ in range(rng.integers(0, 4)):
        where, far = rng.uniform(-math.pi, math.pi), rng.uniform(1.2, 3.0)
        if abs(math.remainder(where - angle, 2 * math.pi)) < 0.3:
            continue  # not in front of the target
        rgb = DISTRACTOR_RGB[rng.integers(len(DISTRACTOR_RGB))]
        balls.append(Ball(far * math.cos(where), far * math.sin(where), BALL_RADIUS_M, rgb))
    drawn = float(rng.uniform(0.6, 1.3))
    robot = Robot(drive=drive or DriveModel(), faults=faults or Faults())
    world = World(robot, balls, drawn if lighting is None else lighting, np.random.default_rng([seed, index, 1]))
    return Scene(index, seed, kind, world)


@dataclass
class SceneResult:
    index: int
    seed: int
    kind: str
    reached: bool
    time_to_reach_s: float | None  # when it had been at rest in the band, facing the ball, for REST_S
    frames: int
    simulated_s: float
    wall_s: float
    final_distance_m: float  # front camera to ball centre, at the end
    final_bearing_deg: float  # the ball from the robot's axis, at the end
    closest_m: float  # the axle's nearest to the ball's centre
    collided: bool  # nearer than StopBand.closest_m: it ran into the ball
    stayed: bool | None  # once reached, it stayed at rest in the band, facing the ball, for HOLD_S (None: not reached)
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
    band = stop_band(config)
    path, balls, pictures, rear_errors, in_view, pans = [], [[] for _ in world.balls], [], [], [], []
    half_view = camera.HFOV / 2 * config.parameters["FRONT"]
    reached_at: float | None = None
    stayed: bool | None = None
    resting_since: float | None = None
    closest = math.inf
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
            closest = min(closest, math.hypot(target.x - robot.x, target.y - robot.y))
            if closest < band.closest_m:
                break  # it ran into the ball
            at_rest = robot.wheel_speed_dps() < REST_DPS and not target.moving
            resting_since = (resting_since if resting_since is not None else now) if at_rest else None
            rested = now - resting_since if resting_since is not None else 0.0
            in_band = band.holds(front_distance(robot, target), camera.bearing(robot, camera.FRONT, target))
            if reached_at is not None and stayed is not None:
                stayed = stayed and at_rest and in_band
                if stop_when_reached and now >= reached_at + HOLD_S:
                    break
            if reached_at is None and rested >= REST_S and in_band:
                reached_at, stayed = now, True
            if stop_when_reached and not in_band and _settled(path, target.moving):
                break  # settled elsewhere
    travelled = sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in pairwise(path))
    collided = closest < band.closest_m
    return SceneResult(scene.index, scene.seed, scene.kind, reached_at is not None and not collided, reached_at,
                       frames, now, time.perf_counter() - start, front_distance(robot, target),
                       math.degrees(camera.bearing(robot, camera.FRONT, target)), closest, collided, stayed,
                       travelled,
                       statistics.fmean(rear_errors) if rear_errors else None,
                       statistics.fmean(in_view) if in_view else 1.0, path, balls, pictures, pans,
                       [ball.rgb for ball in world.balls])


def _settled(path: Sequence[tuple[float, float, float]], ball_moving: bool) -> bool:
    """Whether the robot stayed in place over the last SETTLED_S (its path, a pose a frame) by a ball at rest."""
    frames = math.ceil(SETTLED_S / FRAME_SECONDS)
    if ball_moving or len(path) <= frames:
        return False
    x, y, heading = path[-1]
    return all(math.hypot(px - x, py - y) <= SETTLED_M and abs(math.remainder(ph - heading, 2 * math.pi)) <= SETTLED_RAD
               for px, py, ph in path[-frames - 1:])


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


def scenes_of(config: RtlConfig, count: int, seed: int, kind: str = "mixed", drive: DriveModel | None = None,
              lighting: float | None = None, time_limit_s: float | None = None,
              faults: Faults | None = None, distances: tuple[float, float] | None = None) -> list[Scene]:
    scenes = [make_scene(config, seed, index, kind, drive, lighting, faults=faults, distances=distances)
              for index in range(count)]
    for scene in scenes:
        scene.time_limit_s = time_limit_s or scene.time_limit_s
    return scenes
