# SPDX-License-Identifier: MIT
"""A build directory read as `robobench run` reads it: each figure once, from the machine-readable reports
(yosys' stat JSON, nextpnr's report JSON and routed netlist, the launcher's stage times), with the tool named as a
run names it (nextpnr-ecp5, nextpnr-ice40) and its version from the build's robobench_tools.json (written by
the run that built it) or, failing that, from the routed netlist. The text logs beside them (yosys.log,
next.log) hold the same figures again, so a directory read skips them; named on their own, they are read."""

from __future__ import annotations

import json
from collections.abc import Mapping
from dataclasses import replace
from pathlib import Path

from robobench.parsers import nextpnr, yosys
from robobench.parsers.stages import parse_stages
from robobench.records import Record
from robobench.toolchain.launcher import NEXTPNR_REPORT, NEXTPNR_ROUTED, STAGES
from robobench.toolchain.yosys import STAT_JSON

TOOLS_FILE = "robobench_tools.json"  # the versions of the tools that built it, as a run records them
VERDICT_FILE = "robobench_does_not_fit.txt"  # a build that ran out of a resource: the run's verdict, kept
SHADOWED = {"yosys.log": STAT_JSON, "next.log": NEXTPNR_REPORT}  # text log -> the JSON that holds its figures
NEXTPNR_OF_FAMILY = {"ECP5": "nextpnr-ecp5", "iCE40": "nextpnr-ice40", "Gowin": "nextpnr-himbaechel-gowin",
                     "Nexus": "nextpnr-nexus", "GateMate": "nextpnr-himbaechel-gatemate"}
ROUTED_SUFFIX = ".routed.json"  # edalize's routed netlist of the Gowin flow


def is_build_directory(directory: Path) -> bool:
    return any((directory / name).is_file() for name in (STAT_JSON, NEXTPNR_REPORT))


def shadowed(path: Path) -> bool:
    """A text log whose figures the machine-readable report beside it holds."""
    twin = SHADOWED.get(path.name)
    return twin is not None and (path.parent / twin).is_file()


def verdict(directory: Path) -> str | None:
    """What a build that did not fit needed ("needs 57 of 46 BSRAM; fits at SCALE=4, 160x120"), or None."""
    path = directory / VERDICT_FILE
    return path.read_text().strip() if path.is_file() else None


def handled(path: Path) -> bool:
    """A file read_build_directory reads (so a directory walk does not read it again), or one of a build that
    did not fit, whose verdict stands for it (its place and route log stops at the error)."""
    return (path.name in (STAT_JSON, NEXTPNR_REPORT, NEXTPNR_ROUTED, STAGES) or path.name.endswith(ROUTED_SUFFIX)
            or shadowed(path) or (path.parent / VERDICT_FILE).is_file())


def recorded_versions(directory: Path) -> dict[str, str]:
    path = directory / TOOLS_FILE
    try:
        versions = json.loads(path.read_text()) if path.is_file() else {}
    except json.JSONDecodeError:
        return {}
    return {str(k): str(v) for k, v in versions.items()} if isinstance(versions, dict) else {}


def read_build_directory(directory: Path, device: str | None = None, family: str | None = None,
                         versions: Mapping[str, str] | None = None, nextpnr_tool: str | None = None) -> list[Record]:
    """The records of the machine-readable reports in ``directory``; ``versions`` (tool -> version) wins over
    what the directory recorded; ``nextpnr_tool`` names nextpnr when the caller knows the flow."""
    versions = {**recorded_versions(directory), **(versions or {})}
    records: list[Record] = []
    stat = directory / STAT_JSON
    if stat.is_file():
        records += yosys.parse_stat_json(stat.read_text(), str(stat), device=device)
    report, routed = directory / NEXTPNR_REPORT, routed_netlist(directory)
    if report.is_file():
        found = nextpnr.parse_report_json(report.read_text(), str(report), device=device)
        tool = nextpnr_tool or NEXTPNR_OF_FAMILY.get(str(found[0].family) if found else "", "nextpnr")
        packed: list[Record] = []
        if routed:  # read once, for the packed SLICEs (ECP5) and for where each clock comes from
            netlist, top = nextpnr.load_routed_netlist(routed.read_text(), str(routed))
            packed = nextpnr.packed_slices(netlist, top, str(routed), tool=tool, device=device)
            found = _clocks_named_by_source(found, top)
        version = versions.get(tool) or next((r.tool_version for r in packed if r.tool_version), None)
        records += [_named(r, tool, version) for r in [*found, *packed]]
    stages = directory / STAGES
    if stages.is_file():
        records += parse_stages(stages.read_text(), str(stages), device, family)
    return records


def routed_netlist(directory: Path) -> Path | None:
    """The routed netlist a build left: the adapter's nextpnr_routed.json, or the Gowin flow's <name>.routed.json."""
    found = [directory / NEXTPNR_ROUTED] if (directory / NEXTPNR_ROUTED).is_file() else \
        sorted(directory.glob(f"*{ROUTED_SUFFIX}"))
    return found[0] if found else None


def _clocks_named_by_source(records: list[Record], top: dict) -> list[Record]:
    """Fmax records renamed to where their clock comes from in the routed netlist (nextpnr.clock_sources)."""
    named = nextpnr.clock_sources(top, [r.native_name for r in records if r.resource == "fmax_mhz"])
    return [replace(r, clock=named[r.native_name]) if r.native_name in named else r for r in records]


def _named(record: Record, tool: str, version: str | None) -> Record:
    return replace(record, tool=tool, tool_version=version)
