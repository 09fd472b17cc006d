# SPDX-License-Identifier: MIT
"""``robobench sim``: scenes in, a line per scene and a summary out, the trajectory plot written."""

from __future__ import annotations

import argparse
import itertools
import json
import math
import sys
import time
from dataclasses import asdict, fields

import pandas as pd

from robobench.errors import RobobenchError
from robobench.fileio import write_atomically
from robobench.project import shown
from robobench.sim import balance, loop, plots
from robobench.sim.loop import SceneResult, Summary
from robobench.sim.rtl import app_config
from robobench.sim.world import DriveModel


def parse_parameters(settings: list[str]) -> dict[str, int]:
    parameters = {}
    for setting in settings:
        name, equals, value = setting.partition("=")
        try:
            if not equals or not name:
                raise ValueError
            parameters[name.strip()] = int(value, 0)
        except ValueError:
            raise RobobenchError(f"--param {setting!r}: expected NAME=VALUE with an integer value, "
                                 "e.g. --param K_STEER=40") from None
    return parameters


def world_model(model_class: type, settings: list[str]):
    """The robot model with ``--world NAME=VALUE`` settings applied to its fields."""
    known = {f.name: f.type for f in fields(model_class)}
    values = {}
    for setting in settings:
        name, equals, value = setting.partition("=")
        if not equals or name not in known:
            raise RobobenchError(f"--world {setting!r}: expected NAME=VALUE, NAME one of {', '.join(known)}")
        try:
            values[name] = int(value) if known[name] == "int" else float(value)
        except ValueError:
            raise RobobenchError(f"--world {setting!r}: {value!r} is not a number") from None
    return model_class(**values)


def scene_line(result: SceneResult) -> str:
    outcome = (f"reached in {result.time_to_reach_s:.2f} s" if result.reached
               else f"ran into the ball at {result.simulated_s:.2f} s" if result.collided
               else f"not reached, {result.final_distance_m:.2f} m away at {result.final_bearing_deg:+.1f} deg")
    rear = (f", rear bearing error {result.rear_bearing_error_deg:.1f} deg"
            if result.rear_bearing_error_deg is not None else "")
    return (f"scene {result.index:3d} ({result.kind}): {outcome}; {result.frames} frames, "
            f"{result.simulated_s:.2f} simulated s, {result.wall_s:.2f} wall s{rear}")


def summary_lines(app: str, summary: Summary, band: loop.StopBand, jobs: int) -> list[str]:
    median = f"{summary.median_time_to_reach_s:.2f} s" if summary.median_time_to_reach_s is not None else "none"
    lines = [f"{app}: reached {summary.reached} of {summary.scenes} scenes ({100 * summary.success_rate:.0f} %): at "
             f"rest {band.near_m:.2f} to {band.far_m:.2f} m from the ball, facing it within "
             f"{math.degrees(band.facing_rad):.1f} deg; median time to reach {median}",
             f"{summary.frames} camera frames through the RTL in {summary.wall_s:.1f} s: "
             f"{summary.frames_per_second:.1f} frames/s per loop (median of the scenes), "
             f"{summary.frames / max(summary.wall_s, 1e-9):.1f} frames/s in all with {jobs} in parallel"]
    if summary.rear_bearing_error_deg is not None:
        lines.append(f"rear camera: mean absolute bearing error {summary.rear_bearing_error_deg:.1f} deg")
    return lines


def run_self_balancing(args: argparse.Namespace) -> int:
    parameters = balance.app_parameters(parse_parameters(args.param))
    model = world_model(balance.BalanceModel, args.world)
    tilts = balance.start_tilts(args.scenes, args.seed)

    def report(result: balance.BalanceResult) -> None:
        if args.json:
            print(json.dumps({"scene": result.summary()}), flush=True)
            return
        outcome = "stayed up" if result.stayed_up else f"fell at {result.fell_at_s:.2f} s"
        print(f"scene {result.index:3d} (tilt {result.start_tilt_deg:+.1f} deg): {outcome}, largest lean "
              f"{result.max_tilt_deg:.1f} deg, travelled {result.travel_m:+.2f} m; {result.simulated_s:.1f} "
              f"simulated s, {result.wall_s:.1f} wall s", flush=True)

    start = time.perf_counter()
    seconds = args.time_limit or balance.RUN_SECONDS
    results = balance.run_balances(parameters, tilts, args.seed, args.jobs, report, model, seconds)
    wall = time.perf_counter() - start
    written = plots.tilts(results, args.out, "self_balancing_tilt")
    up = sum(r.stayed_up for r in results)
    if args.json:
        print(json.dumps({"summary": {"scenes": len(results), "stayed_up": up, "success_rate": up / len(results),
                                      "wall_s": wall}, "plots": [shown(p) for p in written]}))
    else:
        print(f"self_balancing: stayed up {up} of {len(results)} runs ({100 * up / len(results):.0f} %) for "
              f"{seconds:g} s; {sum(r.simulated_s for r in results):.1f} simulated s in {wall:.1f} s")
        print(f"wrote {', '.join(shown(p) for p in written)}")
    return 0


def parse_sweep(settings: list[str]) -> dict[str, list[int]]:
    axes: dict[str, list[int]] = {}
    for setting in settings:
        name, equals, values = setting.partition("=")
        try:
            if not equals or not name:
                raise ValueError
            axes[name.strip()] = [int(v, 0) for v in values.split(",")]
        except ValueError:
            raise RobobenchError(f"--sweep {setting!r}: expected NAME=V1,V2,... with integer values, "
                                 "e.g. --sweep K_STEER=15,25,40") from None
    if not 1 <= len(axes) <= 2:
        raise RobobenchError(f"--sweep: one or two parameters (a line or a heat map), not {len(axes)}")
    return axes


def run_sweep(args: argparse.Namespace) -> int:
    """Every point of the grid: the same seeded scenes, its success rate and median time to reach."""
    axes = parse_sweep(args.sweep)
    base = parse_parameters(args.param)
    both = sorted(set(axes) & set(base))
    if both:
        raise RobobenchError(f"--sweep and --param both set {', '.join(both)}: a swept parameter takes each of its "
                             "--sweep values, so --param cannot set it too")
    drive = world_model(DriveModel, args.world)
    rows = []
    for point in itertools.product(*axes.values()):
        setting = dict(zip(axes, point, strict=True))
        # a profile-guided build pays for its second compile in about ten scenes' frames
        config = app_config(args.app, {**base, **setting}, profiled=args.scenes >= 10)
        start = time.perf_counter()
        scenes = loop.scenes_of(config, args.scenes, args.seed, args.kind, drive, args.lighting, args.time_limit)
        results = loop.run_scenes(config, scenes, args.jobs)
        summary = loop.summarize(results, time.perf_counter() - start)
        rows.append({**setting, "scenes": summary.scenes, "reached": summary.reached,
                     "success_rate": summary.success_rate, "median_time_to_reach_s": summary.median_time_to_reach_s})
        if args.json:
            print(json.dumps({"point": rows[-1]}), flush=True)
        else:
            median = summary.median_time_to_reach_s
            median_text = f"{median:.2f} s" if median is not None else "none"
            print(f"{', '.join(f'{k}={v}' for k, v in setting.items())}: reached {summary.reached} of "
                  f"{summary.scenes}, median {median_text}", flush=True)
    name = f"{args.app}_{args.kind}_sweep_{'_'.join(axes)}"
    table = pd.DataFrame(rows)
    csv = args.out / f"{name}.csv"
    write_atomically(csv, table.to_csv(index=False))
    written = [csv, *plots.sweep(args.app, table, list(axes), args.out, name)]
    names = [shown(p) for p in written]
    print(json.dumps({"plots": names}) if args.json else f"wrote {', '.join(names)}")
    return 0


def run(args: argparse.Namespace) -> int:
    if args.app == balance.APP:
        unused = [option for option, given in (("--sweep", args.sweep), ("--kind", args.kind != "mixed"),
                                               ("--lighting", args.lighting is not None), ("--video", args.video))
                  if given]
        if unused:
            raise RobobenchError(f"{', '.join(unused)}: the followers' options; self_balancing has no camera, ball or "
                                 "sweep")
        return run_self_balancing(args)
    if args.sweep:
        return run_sweep(args)
    if args.kind not in loop.KINDS:
        raise RobobenchError(f"--kind {args.kind!r}: one of {', '.join(loop.KINDS)}")
    if args.scenes < 1:
        raise RobobenchError("--scenes: at least 1")
    config = app_config(args.app, parse_parameters(args.param))
    scenes = loop.scenes_of(config, args.scenes, args.seed, args.kind, world_model(DriveModel, args.world),
                            args.lighting, args.time_limit)

    def report(result: SceneResult) -> None:
        print(json.dumps({"scene": result.summary()}) if args.json else scene_line(result), flush=True)

    start = time.perf_counter()
    results = loop.run_scenes(config, scenes, args.jobs, report, record_pictures_of=(0,) if args.video else ())
    summary = loop.summarize(results, time.perf_counter() - start)
    written = plots.trajectories(config, results, args.out, f"{args.app}_{args.kind}_trajectories")
    if args.video:
        written.append(plots.animation(config, results[0], args.video))
    if args.json:
        print(json.dumps({"summary": asdict(summary), "band": asdict(loop.stop_band(config)),
                          "plots": [shown(p) for p in written]}))
    else:
        for line in summary_lines(args.app, summary, loop.stop_band(config), args.jobs):
            print(line)
        print(f"wrote {', '.join(shown(p) for p in written)}", file=sys.stdout)
    return 0
