# SPDX-License-Identifier: MIT
"""Measure how much of a build's place-and-route figures is its placement seed.

    robobench measure seeds [--seeds 1 2 3 4] [--jobs 2] [DESIGN:TARGET ...]

Default: the three camera apps on the ULX3S VGA target, the builds the logic and Fmax goals read. Each build must
have been made (`robobench run`). Its place and route runs again on its own netlist with its own command line (the
recipe edalize wrote into its Makefile) and ``--seed N`` added, no bitstream, in build/measure_seeds/; each run is
read as `robobench run` reads a build (robobench.parsers.builddir): every clock's Fmax, named by its source, and
the packed SLICEs. Prints the figures beside the build's own (nextpnr's default seed) and writes
reports/placement_seeds.{md,csv} with the tool versions.
"""

from __future__ import annotations

import argparse
import shlex
import shutil
import statistics
import subprocess
import warnings
from collections.abc import Sequence
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from robobench.build import BuildSpec, load_spec
from robobench.errors import RobobenchError
from robobench.fileio import write_atomically
from robobench.goals import FMAX_MARGIN
from robobench.machine import describe
from robobench.parsers.builddir import read_build_directory
from robobench.parsers.common import ReportNote
from robobench.project import current
from robobench.records import Record
from robobench.toolchain import tool_environment
from robobench.toolchain.environment import nextpnr_version
from robobench.toolchain.launcher import NEXTPNR_REPORT, NEXTPNR_ROUTED, command_for

DEFAULT_BUILDS = tuple(f"fpga-robotics:apps:{app}:ulx3s_vga" for app in ("follower_1cam", "follower_2cam",
                                                                         "tracker_3cam"))
LAUNCHER = "$(EDALIZE_LAUNCHER) "
DROPPED = {"-l", "--log", "--textcfg", "--fasm", "--report", "--write", "--seed"}  # each run sets its own
WORK = Path("measure_seeds")  # in the project's build tree
OUT = Path("placement_seeds")  # in the project's reports directory


def place_and_route_command(makefile: str, path: str) -> tuple[str, list[str]]:
    """The nextpnr tool and arguments of the Makefile's batch place-and-route recipe (not build-gui's)."""
    for line in makefile.splitlines():
        words = line.strip().removeprefix(LAUNCHER)
        if line.startswith("\t" + LAUNCHER) and words.startswith("nextpnr-") and "--gui" not in words.split():
            tool, *args = shlex.split(words)
            return tool, args
    raise RobobenchError(f"{path}: expected a recipe that runs $(EDALIZE_LAUNCHER) nextpnr-..., found none")


def seeded_arguments(args: Sequence[str], seed: int) -> list[str]:
    """The arguments with their outputs removed and a seed, a log and the reports robobench reads added; an input
    file is named by its file name (the run copies it beside itself)."""
    kept: list[str] = []
    words = iter(args)
    for word in words:
        if word in DROPPED:
            next(words, None)
        else:
            kept.append(Path(word).name if "/" in word and not word.startswith("-") else word)
    return [*kept, "--seed", str(seed), "-l", "next.log", "--report", NEXTPNR_REPORT, "--write", NEXTPNR_ROUTED]


def input_files(args: Sequence[str], work_root: Path) -> list[Path]:
    """The files of the build's work root that its arguments name (netlist, constraints)."""
    return [work_root / word for word in args if not word.startswith("-") and (work_root / word).is_file()]


def place(spec: BuildSpec, seed: int, into: Path | None = None) -> list[Record]:
    """The records of the build's place and route run again with ``--seed seed``, in its own directory (under
    ``into``, the project's build/measure_seeds/ by default)."""
    into = into or current().build / WORK
    work_root = spec.directory
    makefile = work_root / "Makefile"
    if not makefile.is_file():
        raise RobobenchError(f"{spec.design} for {spec.target}: no build in {work_root} (make it with robobench run)")
    tool, args = place_and_route_command(makefile.read_text(), str(makefile))
    run = into / spec.design / spec.target / f"seed{seed}"
    shutil.rmtree(run, ignore_errors=True)
    run.mkdir(parents=True)
    for source in input_files(args, work_root):
        shutil.copy(source, run / source.name)
    done = subprocess.run(command_for(tool, seeded_arguments(args, seed), run), cwd=run, env=tool_environment(),
                          stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    if done.returncode != 0:
        raise RobobenchError(f"{tool} --seed {seed} for {spec.design} on {spec.target} failed (exit "
                             f"{done.returncode}): see {run / 'next.log'}")
    return read_build_directory(run, spec.part, spec.family, nextpnr_tool=tool)


def _fmax_name(record: Record) -> str:
    return f"Fmax {record.clock or record.native_name}"


def figures(records: list[Record]) -> dict[str, float]:
    """"Fmax <clock>" (MHz) and "SLICE, packed" of a place and route's records."""
    found = {_fmax_name(r): float(r.fmax_mhz) for r in records if r.resource == "fmax_mhz" and r.fmax_mhz is not None}
    slices = [float(r.used) for r in records if r.native_name == "SLICE" and r.tool.startswith("nextpnr")
              and r.used is not None]
    return {**found, "SLICE, packed": slices[0]} if slices else found


def fmax_goals(records: list[Record]) -> dict[str, float]:
    """Fmax goal per clock, as reports/goals.md sets it (FMAX_MARGIN x the clock's constraint)."""
    return {_fmax_name(r): FMAX_MARGIN * float(r.constraint_mhz) for r in records
            if r.resource == "fmax_mhz" and r.constraint_mhz}


def measure(args: argparse.Namespace, reports: Path) -> int:
    args.builds = args.builds or list(DEFAULT_BUILDS)
    warnings.simplefilter("ignore", ReportNote)  # the parsers' notes on capacities: the same for every seed

    specs = []
    for build in args.builds:
        design, _, target = build.rpartition(":")
        if not design:
            raise RobobenchError(f"{build!r}: expected DESIGN:TARGET (a core's name, then its target)")
        specs.append(load_spec(design, target))
    default = {spec: read_build_directory(spec.directory, spec.part, spec.family) for spec in specs}
    with ThreadPoolExecutor(args.jobs) as pool:
        seeded = {(spec, seed): pool.submit(place, spec, seed) for spec in specs for seed in args.seeds}
        runs = {key: figures(future.result()) for key, future in seeded.items()}

    tools = sorted({r.tool for records in default.values() for r in records if r.tool.startswith("nextpnr-")})
    header = ["design", "target", "figure", "goal", "default seed", *(f"seed {s}" for s in args.seeds),
              "min", "median"]
    rows = [",".join(header)]
    lines = ["# Placement seeds: how much of a build's figures is its seed", "",
             f"Each build's own netlist placed and routed again with `--seed N` (its own command line otherwise), "
             f"by {', '.join(f'{tool} {nextpnr_version(tool)}' for tool in tools)} on {describe()}. "
             "Measured by `robobench measure seeds`. The default seed is the build's as `robobench run` "
             "made it; min and median are over the seeds and it. Fmax in MHz (higher is better), its goal "
             f"{FMAX_MARGIN} x the clock's constraint; packed SLICEs as Diamond counts them (lower is better).", "",
             "| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for spec in specs:
        built, wanted = figures(default[spec]), fmax_goals(default[spec])
        for name in sorted(built):
            values = [built[name], *(runs[spec, seed].get(name, float("nan")) for seed in args.seeds)]
            cells = [spec.design, spec.target, name,
                     f">= {wanted[name]:g}" if name in wanted else "",
                     *(f"{v:g}" for v in values), f"{min(values):g}", f"{statistics.median(values):g}"]
            rows.append(",".join(cells))
            lines.append("| " + " | ".join(cells) + " |")
    write_atomically(reports / OUT.with_suffix(".csv"), "\n".join(rows) + "\n")
    write_atomically(reports / OUT.with_suffix(".md"), "\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0

