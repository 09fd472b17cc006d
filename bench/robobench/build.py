# SPDX-License-Identifier: MIT
"""One open-flow build: run fusesoc for a core's target, then read the reports it left."""

from __future__ import annotations

import json
import subprocess
import sys
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path

from fusesoc.vlnv import Vlnv

from robobench import flows, interrupt
from robobench.cores import get_core, target_flow, target_options, target_parameters
from robobench.errors import ParseError, RobobenchError
from robobench.fileio import write_atomically
from robobench.parsers import nextpnr
from robobench.parsers.builddir import TOOLS_FILE, VERDICT_FILE, read_build_directory
from robobench.parsers.detect import parse_file, report_files
from robobench.project import current
from robobench.records import Record
from robobench.toolchain.environment import nextpnr_version
from robobench.toolchain.launcher import STAGES, STAGES_VARIABLE


@dataclass(frozen=True)
class BuildSpec:
    """A core and one of its targets, as fusesoc sees them."""

    vlnv: Vlnv  # fpga-robotics:demo:pwm_leds:1.0.0
    target: str
    flow: str  # robobench's flow name (robobench.flows), or edalize's for lint and sim targets
    part: str | None
    family: str | None = None
    build_root: Path = Path("build")  # relative to the project's root: YoWASP tools cannot see /tmp
    seed: str = "default"  # the placer's --seed, as the target sets it; "default" is the tool's own
    overrides: tuple[tuple[str, int], ...] = ()  # parameters set on fusesoc's command line (a smaller frame)
    root: Path = field(default_factory=lambda: current().root, repr=False, compare=False)  # fusesoc runs here

    @property
    def design(self) -> str:
        return self.vlnv.name

    @property
    def work_root(self) -> Path:
        # fusesoc's own default layout, so a build by hand and one by robobench share a directory: <target>, or
        # <target>-<tool> for a target of edalize's older tool API (crosslink_nx_evn-oxide, ulx3s_diamond-diamond).
        flow = flows.BY_NAME.get(self.flow)
        tool = f"-{flow.edalize_name}" if flow and flow.tool_api else ""
        return self.build_root / self.vlnv.sanitized_name / (self.target + tool + "".join(
            f"_{name}{value}" for name, value in self.overrides))

    @property
    def directory(self) -> Path:
        """The work root where it is on disk."""
        return self.root / self.work_root


@dataclass
class BuildOutcome:
    spec: BuildSpec
    returncode: int
    seconds: float
    log: Path
    records: list[Record] = field(default_factory=list)
    bitstream: Path | None = None
    cached: bool = False  # reused from an earlier build with the same inputs (robobench.cache)
    does_not_fit: str | None = None  # a place and route that ran out of a resource: what it needed, a result
    unfinished: str | None = None  # why a build whose fusesoc said 0 is not a finished one (see unfinished)

    @property
    def status(self) -> str:
        """built, reused, failed, or "does not fit" (the part is too small: a result, not a failure)."""
        if self.returncode:
            return "does not fit" if self.does_not_fit else "failed"
        if self.unfinished:
            return "failed"
        return "reused" if self.cached else "built"

    @property
    def reason(self) -> str | None:
        """Why it gave no numbers: what did not fit, what did not finish, or the exit status."""
        return self.does_not_fit or self.unfinished or (f"exit {self.returncode}" if self.returncode else None)


def load_spec(vlnv: Vlnv | str, target: str, build_root: Path = Path("build")) -> BuildSpec:
    """Read a core's target through fusesoc's own API."""
    core = get_core(vlnv)
    try:
        core.get_flags(target)
    except RuntimeError as error:
        raise RobobenchError(str(error)) from None
    flow = target_flow(core, target)
    flow_options = target_options(core, target)
    known = flows.flow_of(flow, flow_options)  # None for lint and sim targets: they target no part
    part = known.part(flow_options) if known else None
    family = flows.family_of_build(part, flow_options)
    options = [str(o) for o in flow_options.get("nextpnr_options", []) or []]
    seed = options[options.index("--seed") + 1] if "--seed" in options[:-1] else "default"
    # The spec names robobench's flow (yosys-xc7, ...); a target robobench does not measure keeps edalize's.
    return BuildSpec(core.name, target, known.name if known else str(flow), part, family, build_root, seed)


def read_reports(spec: BuildSpec) -> list[Record]:
    """The records of every report the build left; a missing report is simply absent."""
    flow = flows.BY_NAME.get(spec.flow)  # None for lint and sim: no reports to read
    tool = flow.nextpnr if flow else None
    records = read_build_directory(spec.directory, spec.part, spec.family,
                                   {tool: nextpnr_version(tool)} if tool else None, tool)
    if flow and flow.reads_vendor_reports:  # the vendor's own reports, by name, through the same parsers as `parse`
        for path in report_files([spec.directory]):
            try:
                records += parse_file(path)
            except ParseError:
                continue  # a file named like a report that is not one of the readable kinds
    return records


def unfinished(spec: BuildSpec) -> str | None:
    """Why a build whose fusesoc exited 0 is not a finished one, or None: a stage of its flow the launcher did not
    record (``stages.jsonl``), or one that exited otherwise than 0, or no bitstream where its flow makes one.
    fusesoc exits 0 when it is interrupted, and a build cut short leaves a directory that looks whole enough."""
    flow = flows.BY_NAME.get(spec.flow)
    if flow is None:
        return None
    path = spec.directory / STAGES
    exits: dict[str, int] = {}
    lines = path.read_text(errors="replace").splitlines() if path.is_file() else []
    for number, line in enumerate(lines, start=1):
        try:
            stage = json.loads(line)
            exits[str(stage["stage"])] = int(stage["exit"])
        except (ValueError, KeyError, TypeError):
            return f"{STAGES} line {number} is not a whole stage record"
    for stage in flow.stages:
        if stage not in exits:
            return f"its {stage} stage did not run"
        if exits[stage] != 0:
            return f"its {stage} stage exited {exits[stage]}"
    if flow.bitstream and not any(spec.directory.glob(f"*{flow.bitstream}")):
        return f"it left no {flow.bitstream} bitstream"
    return None


def outcome_of(spec: BuildSpec, returncode: int, seconds: float, log: Path, cached: bool = False,
               read: Callable[[BuildSpec], list[Record]] | None = None) -> BuildOutcome:
    """The outcome of a build that ran (or ran before): its records (``read``, read_reports unless given) and
    bitstream when it succeeded; a build that ran now is checked to have finished (:func:`unfinished`), and a
    finished build's reports must read and hold figures."""
    outcome = BuildOutcome(spec, returncode, seconds, log, cached=cached)
    verdict, place_and_route = spec.directory / VERDICT_FILE, spec.directory / "next.log"
    if returncode != 0 and verdict.is_file():
        outcome.does_not_fit = verdict.read_text().strip()
    elif returncode != 0 and place_and_route.is_file():
        outcome.does_not_fit = nextpnr.does_not_fit(place_and_route.read_text(errors="replace"))
    if returncode == 0:
        outcome.unfinished = None if cached else unfinished(spec)
        if outcome.unfinished:
            return outcome
        try:
            outcome.records = (read or read_reports)(spec)
        except ParseError as error:
            outcome.unfinished = f"a report does not read: {error}"
        if not outcome.records and not outcome.unfinished:
            outcome.unfinished = "its reports hold no figures"
        flow = flows.BY_NAME.get(spec.flow)
        suffix = flow.bitstream if flow else None
        bitstreams = sorted(spec.directory.glob(f"*{suffix}")) if suffix else []
        outcome.bitstream = bitstreams[0] if bitstreams else None
    return outcome


def run_build(spec: BuildSpec, env: Mapping[str, str]) -> BuildOutcome:
    """Run ``fusesoc run`` for the spec; its whole output goes to ``<work_root>.log``."""
    work_root = spec.directory
    log = work_root.with_name(work_root.name + ".log")
    log.parent.mkdir(parents=True, exist_ok=True)
    flow = flows.BY_NAME.get(spec.flow)
    stages = ["--setup", "--build"] if flow and flow.programs else []  # fusesoc run: all stages unless named
    command = [sys.executable, "-m", "fusesoc.main", "run", "--clean", *stages, "--target", spec.target,
               "--work-root", str(spec.work_root), str(spec.vlnv),
               *(f"--{name}={value}" for name, value in spec.overrides)]
    tool = flow.nextpnr if flow else None
    version = nextpnr_version(tool) if tool else None  # asked before: a stop during it is seen by the call below
    start = time.monotonic()
    with log.open("w") as stream:  # a stop ends fusesoc and its tools, and raises interrupt.Stopped here
        returncode = interrupt.call(command, env={**env, STAGES_VARIABLE: str(work_root / STAGES)}, stdout=stream,
                                    stderr=subprocess.STDOUT, cwd=spec.root)
    if returncode == 0 and tool:  # so an import of this directory names the tools as this run does
        write_atomically(work_root / TOOLS_FILE, json.dumps({tool: version}, indent=1) + "\n")
    return outcome_of(spec, returncode, time.monotonic() - start, log)


FRAME_SIZES = {2: "320x240", 4: "160x120", 8: "80x60"}  # SCALE, the apps' frame size divider from 640x480


def keep_verdict(outcome: BuildOutcome) -> None:
    """A build's does-not-fit verdict, kept in its directory, where outcome_of and the build-tree reader find it."""
    write_atomically(outcome.spec.directory / VERDICT_FILE, f"{outcome.does_not_fit}\n")


def largest_frame_that_fits(spec: BuildSpec, env: Mapping[str, str]) -> str | None:
    """For a build that does not fit, of a target that sets the frame divider SCALE: the largest frame size that
    does ("fits at SCALE=4, 160x120"), each smaller one built as the same target with SCALE overridden, in its
    own directory; None when none fits or the target has no SCALE."""
    scale = target_parameters(spec.vlnv, spec.target).get("SCALE", {}).get("default")
    for larger in [s for s in FRAME_SIZES if scale is not None and s > int(scale)]:
        trial = run_build(replace(spec, overrides=(("SCALE", larger),)), env)
        if trial.returncode == 0:
            return f"fits at SCALE={larger}, {FRAME_SIZES[larger]}"
        if not trial.does_not_fit:
            return None  # it failed for another reason: no size is known to fit
        keep_verdict(trial)  # so that reading the build tree later says so of this directory too
    return None


def build_and_judge(spec: BuildSpec, env: Mapping[str, str]) -> BuildOutcome:
    """run_build, and for a build that does not fit, the largest frame that does, kept with the verdict."""
    outcome = run_build(spec, env)
    if outcome.does_not_fit:
        smaller = largest_frame_that_fits(spec, env)
        outcome.does_not_fit += f"; {smaller}" if smaller else ""
        keep_verdict(outcome)
    return outcome
