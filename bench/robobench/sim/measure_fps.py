# SPDX-License-Identifier: MIT
"""Measure how fast the closed loop runs: whole camera frames through the RTL per wall-clock second.

    robobench measure fps [--scenes 6] [--seed 0]

For each app, the same seeded still-ball scenes run one loop at a time (the figure that says whether a loop
keeps up with the real robot's 30 fps camera), then two at a time (this machine's throughput). The model is built
before timing starts. Prints the figures and writes sim/fps.md of the reports directory with the machine and the
tool versions.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from robobench.fileio import write_atomically
from robobench.machine import describe
from robobench.project import shown
from robobench.sim import loop
from robobench.sim.rtl import APPS, TIMING, app_config, build_model
from robobench.toolchain.environment import verilator_version

OUT = Path("sim") / "fps.md"  # in the reports directory
REAL_TIME_FPS = 30  # the robot's camera: a loop slower than this cannot stand in for it in real time


def timed(app: str, scenes: int, seed: int, jobs: int) -> tuple[int, float]:
    """Frames played and wall seconds, for ``scenes`` still-ball scenes ``jobs`` at a time."""
    config = app_config(app)
    build_model(config)
    start = time.perf_counter()
    results = loop.run_scenes(config, loop.scenes_of(config, scenes, seed, "still"), jobs=jobs)
    return sum(r.frames for r in results), time.perf_counter() - start


def measure(args: argparse.Namespace, reports: Path) -> int:
    scenes, seed = args.scenes, args.seed
    rows = []
    for app in APPS:
        config = app_config(app)
        one_frames, one_wall = timed(app, scenes, seed, 1)
        two_frames, two_wall = timed(app, scenes, seed, 2)
        rows.append((app, f"{config.width}x{config.height}", config.cameras, one_frames, one_frames / one_wall,
                     two_frames / two_wall))
        print(f"{app}: {one_frames / one_wall:.1f} frames/s, one loop; {two_frames / two_wall:.1f} frames/s, two "
              f"loops at once ({one_frames} frames)", flush=True)
    t = TIMING
    lines = [
        "# Closed loop: camera frames through the RTL per wall-clock second",
        "",
        f"Measured by `robobench measure fps --scenes {scenes} --seed {seed}` on {describe()}, "
        f"{time.strftime('%Y-%m-%d')}, Verilator {verilator_version()}, {scenes} still-ball scenes per app. A frame "
        "is a whole frame for every camera of the app, the sensor giving the app's frame size (its QVGA or QQVGA "
        f"mode), with the loop's compressed blanking ({t.h_blank} pixel times, "
        f"{t.vsync_lines}/{t.back_porch_lines}/{t.front_porch_lines} lines; see `robobench.sim.rtl`), and the "
        "world's step; the model is gcc's profile-guided build.",
        "",
        f"| app | frame | cameras | frames | one loop (frames/s) | two loops at once (frames/s) | "
        f"one loop at {REAL_TIME_FPS} fps or faster |",
        "|---|---|---|---|---|---|---|",
        *(f"| {app} | {size} | {cameras} | {frames} | {one:.1f} | {two:.1f} | "
          f"{'yes' if one >= REAL_TIME_FPS else 'no'} |" for app, size, cameras, frames, one, two in rows),
        "",
        "What limits it: Verilator's evaluation of the design, twice a clock cycle, a cycle per pixel byte: a "
        "320x240 frame has four times the bytes of a 160x120 one, so follower_1cam is the slowest per frame.",
        "",
    ]
    write_atomically(reports / OUT, "\n".join(lines))
    print(f"wrote {shown(reports / OUT)}")
    return 0 if all(one >= REAL_TIME_FPS for *_, one, _ in rows) else 1
