# SPDX-License-Identifier: MIT
"""Measure how fast the closed loop runs: whole camera frames through the RTL per wall-clock second.

    python -m robobench.sim.measure_fps [--scenes 6] [--seed 0]

For each app, the same seeded still-ball scenes run one loop at a time (the figure that says whether a loop
keeps up with the real robot's 30 fps camera), then two at a time (this machine's throughput). The model is built
before timing starts. Prints the figures and writes reports/sim/fps.md with the machine and the tool versions.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from robobench.fileio import write_atomically
from robobench.machine import describe
from robobench.project import current
from robobench.sim import loop
from robobench.sim.rtl import APPS, DROPPED_LINE_BYTES, TIMING, app_config, build_model
from robobench.toolchain.environment import verilator_version

OUT = Path("sim") / "fps.md"  # in the project's reports directory
REAL_TIME_FPS = 30


def measure(app: str, scenes: int, seed: int, jobs: int) -> tuple[int, float]:
    config = app_config(app)
    build_model(config)
    start = time.perf_counter()
    results = loop.run_scenes(config, loop.scenes_of(config, scenes, seed, "still"), jobs=jobs)
    return sum(r.frames for r in results), time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scenes", type=int, default=6)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    rows = []
    for app in APPS:
        config = app_config(app)
        one_frames, one_wall = measure(app, args.scenes, args.seed, 1)
        two_frames, two_wall = measure(app, args.scenes, args.seed, 2)
        rows.append((app, f"{config.width}x{config.height}", config.cameras, one_frames, one_frames / one_wall,
                     two_frames / two_wall))
        print(f"{app}: {one_frames / one_wall:.1f} frames/s, one loop; {two_frames / two_wall:.1f} frames/s, two "
              f"loops at once ({one_frames} frames)", flush=True)
    t = TIMING
    lines = [
        "# Closed loop: camera frames through the RTL per wall-clock second",
        "",
        f"Measured by `python -m robobench.sim.measure_fps` on {describe()}, {time.strftime('%Y-%m-%d')}, "
        f"Verilator {verilator_version()}, "
        f"{args.scenes} still-ball scenes (seed {args.seed}) per app. A frame is a whole 640x480 sensor frame for "
        f"every camera of the app with the loop's compressed timing (blanking {t.h_blank} pixel times, "
        f"{t.vsync_lines}/{t.back_porch_lines}/{t.front_porch_lines} lines; dropped lines {DROPPED_LINE_BYTES} "
        "bytes; see `robobench.sim.rtl`), and the world's step; the model is gcc's profile-guided build.",
        "",
        f"| app | frame | cameras | frames | one loop (frames/s) | two loops at once (frames/s) | "
        f"one loop at {REAL_TIME_FPS} fps or faster |",
        "|---|---|---|---|---|---|---|",
        *(f"| {app} | {size} | {cameras} | {frames} | {one:.1f} | {two:.1f} | "
          f"{'yes' if one >= REAL_TIME_FPS else 'no'} |" for app, size, cameras, frames, one, two in rows),
        "",
        "What limits it: Verilator's evaluation of the design, about 100 ns a clock edge, twice a cycle; the source "
        "lines the capture keeps must still be clocked byte by byte (2 x 640 PCLKs each), so follower_1cam "
        "(320x240, every second line kept) needs about twice the cycles of a 160x120 app per frame.",
        "",
    ]
    write_atomically(current().own_reports / OUT, "\n".join(lines))
    print(f"wrote {current().own_reports / OUT}")


if __name__ == "__main__":
    main()
