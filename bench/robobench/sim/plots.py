# SPDX-License-Identifier: MIT
"""Pictures of a scene set: the top view of every scene (the robot's path, the balls' paths, the cameras' view
cones at the start), which all start from the same pose, so they share one plot."""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.patches import Wedge

from robobench.plots import save_figure
from robobench.sim import camera
from robobench.sim.balance import FALLEN_DEG, BalanceResult
from robobench.sim.loop import SceneResult
from robobench.sim.rtl import RtlConfig
from robobench.sim.world import Robot

VIEW_CONE_M = 2.0


def trajectories(config: RtlConfig, results: Sequence[SceneResult], directory: Path, name: str) -> list[Path]:
    figure, axes = plt.subplots(figsize=(7, 6))
    mounts = camera.mounts(config.parameters["FRONT"], config.parameters.get("REAR", 0))
    _view_cones(axes, mounts, (0.0, 0.0, 0.0), alpha=0.08)  # every scene starts at the origin facing +x
    for result in results:
        xs, ys = [p[0] for p in result.path], [p[1] for p in result.path]
        colour = "tab:green" if result.reached else "tab:red"
        axes.plot(xs, ys, color=colour, linewidth=1.2)
        if xs:
            axes.plot(xs[-1], ys[-1], marker="o", markersize=3, color=colour)
        colours = ["tab:orange", *(["tab:olive"] if len(mounts) == 3 else []), *["0.6"] * len(result.balls)]
        for track, ball_colour in zip(result.balls, colours, strict=False):
            bx, by = [p[0] for p in track], [p[1] for p in track]
            axes.plot(bx, by, color=ball_colour, linewidth=0.8, linestyle=":")
            if bx:
                axes.plot(bx[-1], by[-1], marker="o", markersize=5, color=ball_colour)
    reached = sum(r.reached for r in results)
    axes.set_title(f"{config.app}: {reached} of {len(results)} scenes reached the ball\n"
                   "robot paths: green reached, red not; the ball orange, the rear ball olive, others grey; "
                   "view cones at the start", fontsize=8)
    axes.set_xlabel("x, m (forward at the start)")
    axes.set_ylabel("y, m (left at the start)")
    axes.set_aspect("equal")
    axes.grid(alpha=0.3)
    return save_figure(figure, directory, name)


def _view_cones(axes, mounts, robot_pose: tuple[float, float, float], pan: float = 0.0, alpha: float = 0.12) -> None:
    """Wedges of the cameras' fields of view from the robot's pose (x, y, heading)."""
    robot = Robot(x=robot_pose[0], y=robot_pose[1], heading=robot_pose[2], pan=pan)
    half = math.degrees(camera.HFOV / 2)
    for mount in mounts:
        x, y, yaw = camera.pose(robot, mount)
        axes.add_patch(Wedge((x, y), VIEW_CONE_M, math.degrees(yaw) - half, math.degrees(yaw) + half, alpha=alpha,
                             color="tab:blue", linewidth=0, antialiased=False))


def animation(config: RtlConfig, result: SceneResult, path: Path, every: int = 3) -> Path:
    """A GIF of one scene recorded with its pictures: the top view as it unfolds beside what each camera saw, one
    picture in ``every`` frames, at the camera's pace divided by ``every``."""
    import imageio.v3 as iio

    from robobench.sim.rtl import FRAME_SECONDS

    if not result.pictures:
        raise ValueError("the scene was run without record_pictures")
    mounts = camera.mounts(config.parameters["FRONT"], config.parameters.get("REAR", 0))
    figure = plt.figure(figsize=(4 + 2.2 * len(mounts), 4), dpi=64)
    top = figure.add_axes((0.06, 0.1, 0.4, 0.8))
    views = [figure.add_axes((0.5 + k * 0.48 / len(mounts), 0.3, 0.46 / len(mounts), 0.4)) for k in range(len(mounts))]
    xs = [p[0] for p in result.path] + [p[0] for track in result.balls for p in track]
    ys = [p[1] for p in result.path] + [p[1] for track in result.balls for p in track]
    pictures = []
    for index in range(0, len(result.pictures), every):
        top.clear()
        top.set_xlim(min(xs) - 0.5, max(xs) + 0.5)
        top.set_ylim(min(ys) - 0.5, max(ys) + 0.5)
        top.set_aspect("equal")
        top.grid(alpha=0.3)
        pose = result.path[index]
        _view_cones(top, mounts, pose, result.pans[index] if result.pans else 0.0)
        top.plot([p[0] for p in result.path[: index + 1]], [p[1] for p in result.path[: index + 1]], color="tab:green")
        top.arrow(pose[0], pose[1], 0.12 * math.cos(pose[2]), 0.12 * math.sin(pose[2]), width=0.02, color="k")
        for k, track in enumerate(result.balls):
            colour = [c / 255 for c in result.ball_rgb[k]] if result.ball_rgb else "0.5"
            top.plot(track[index][0], track[index][1], marker="o", markersize=7, color=colour)
        top.set_title(f"{config.app}, scene {result.index}: t = {(index + 1) * FRAME_SECONDS:.2f} s", fontsize=8)
        for view, image, name in zip(views, result.pictures[index], _camera_names(len(mounts)), strict=True):
            view.clear()
            view.imshow(image)
            view.set_title(name, fontsize=8)
            view.axis("off")
        figure.canvas.draw()
        pictures.append(np.asarray(figure.canvas.buffer_rgba())[..., :3].copy())
    plt.close(figure)
    path.parent.mkdir(parents=True, exist_ok=True)
    staged = path.with_name(f".{path.name}.tmp{path.suffix}")
    iio.imwrite(staged, np.stack(pictures), duration=1000 * FRAME_SECONDS * every, loop=0)
    staged.replace(path)
    return path


def tilts(results: Sequence[BalanceResult], directory: Path, name: str) -> list[Path]:
    """The self-balancing runs: the lean over time, one line per start tilt, and where a fall is."""
    figure, axes = plt.subplots(figsize=(7, 4))
    for result in results:
        axes.plot([t for t, _ in result.trace], [lean for _, lean in result.trace], linewidth=1,
                  color="tab:green" if result.stayed_up else "tab:red")
    axes.axhline(FALLEN_DEG, color="0.5", linestyle=":")
    axes.axhline(-FALLEN_DEG, color="0.5", linestyle=":")
    up = sum(r.stayed_up for r in results)
    axes.set_title(f"self_balancing: {up} of {len(results)} runs stayed up (green; red fell past "
                   f"{FALLEN_DEG:.0f} degrees)", fontsize=9)
    axes.set_xlabel("time, s")
    axes.set_ylabel("forward lean, degrees")
    axes.grid(alpha=0.3)
    return save_figure(figure, directory, name)


def sweep(app: str, table: pd.DataFrame, axes: list[str], directory: Path, name: str) -> list[Path]:
    """A sweep's success rate and median time to reach: heat maps over two parameters, lines over one."""
    figure, panels = plt.subplots(1, 2, figsize=(11, 4), layout="constrained")
    for panel, column, label in zip(panels, ("success_rate", "median_time_to_reach_s"),
                                    ("success rate", "median time to reach, s"), strict=True):
        panel.set_title(f"{app}: {label}", fontsize=9)
        if len(axes) == 1:
            panel.plot(table[axes[0]], table[column], marker="o")
            panel.set_xlabel(axes[0])
            panel.set_ylabel(label)
            panel.grid(alpha=0.3)
            continue
        grid = table.pivot(index=axes[1], columns=axes[0], values=column).astype(float)
        values = grid.to_numpy()
        rate = column == "success_rate"
        image = panel.imshow(values, origin="lower", aspect="auto", cmap="viridis" if rate else "viridis_r",
                             vmin=0.0 if rate else None, vmax=1.0 if rate else None)
        panel.set_xticks(range(len(grid.columns)), [str(c) for c in grid.columns])
        panel.set_yticks(range(len(grid.index)), [str(i) for i in grid.index])
        panel.set_xlabel(axes[0])
        panel.set_ylabel(axes[1])
        for (row, col), value in np.ndenumerate(values):
            text = "-" if np.isnan(value) else (f"{value:.0%}" if rate else f"{value:.1f}")
            light = not np.isnan(value) and image.norm(value) > 0.6 if rate else image.norm(value) < 0.4
            panel.text(col, row, text, ha="center", va="center", fontsize=9, color="k" if light else "w")
        figure.colorbar(image, ax=panel, label=label)
    return save_figure(figure, directory, name)


def _camera_names(cameras: int) -> list[str]:
    return {1: ["front"], 2: ["front left", "front right"], 3: ["front left", "front right", "rear"]}[cameras]
