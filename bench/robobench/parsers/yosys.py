# SPDX-License-Identifier: MIT
"""Yosys statistics: the ``stat`` text of a yosys log (0.7 to 0.70) and ``stat -json``.

Two text layouts exist. Up to about 0.4x: ``Number of cells: N`` followed by ``  TYPE  COUNT`` lines.
Newer: count first (``  N cells`` then ``  COUNT   TYPE``), with lib cells listed under ``submodules``.
A log may print statistics several times (after synth, after a later pass): the last block is final, and a
log without yosys' closing "End of script." is a cut or failed run, so it is refused; so is one without its
banner that stops before the version line yosys prints after it.
In a design of several modules, the ``=== design hierarchy ===`` part holds the whole design's totals.
Every block is checked: its cell types must add up to its cell count, so a cut or garbled block is an
error, not a smaller number.
"""

from __future__ import annotations

import re

from robobench.errors import ParseError
from robobench.parsers.common import (
    Reader,
    RecordMaker,
    json_top,
    json_with,
    load_json,
    named,
    report_lines,
    require_complete,
)
from robobench.records import Record
from robobench.taxonomy import (
    GATEMATE,
    GOWIN,
    GOWIN_FLIP_FLOPS,
    NEXUS,
    NEXUS_FLIP_FLOPS,
    OPEN_FLOW,
    YOSYS_INTEL,
    YOSYS_XC7,
)

VERSION = re.compile(r"Yosys (\d+\.\d+(?:\+\d+)?)")
SECTION = re.compile(r"^\d+(?:\.\d+)*\. \S")
STATISTICS = re.compile(r"^\d+(?:\.\d+)*\. Printing statistics\.$")
BLOCK_END = re.compile(r"^(?:\d+(?:\.\d+)*\. \S|End of script\.|Warnings: \d+ unique)")
MODULE_HEADER = re.compile(r"^=== (.+) ===$")
OLD_TOTAL = re.compile(r"^\s+Number of cells:\s+(\d+)$")
OLD_CELL = re.compile(r"^\s{4,}(\S+)\s+(\d+)$")
NEW_TOTAL = re.compile(r"^\s+(\d+) (cells|submodules)$")
NO_CELLS = re.compile(r"^\s+- cells$")
NEW_CELL = re.compile(r"^\s+(\d+)\s{2,}(\S+)$")
SKIPPED_CELLS = ("$scopeinfo",)  # bookkeeping for the flattened hierarchy, not hardware


GOWIN_CELLS = ("ALU", "MUX2_LUT5", *GOWIN_FLIP_FLOPS)
NEXUS_CELLS = ("CCU2", "WIDEFN9", "DP16K", "PDPSC16K", *NEXUS_FLIP_FLOPS)
XC7_CELLS = ("FDRE", "FDSE", "FDCE", "FDPE", "CARRY4", "RAMB18E1", "RAMB36E1", "MUXF7", "DSP48E1")


def family_from_cells(cell_types: list[str]) -> str | None:
    if any(c in GOWIN_CELLS for c in cell_types):  # before ECP5: both have LUT4
        return "Gowin"
    if any(c in NEXUS_CELLS for c in cell_types):  # before ECP5 too
        return "Nexus"
    if any(c.startswith("CC_") for c in cell_types):
        return "GateMate"
    if any(c in XC7_CELLS for c in cell_types):
        return "Xilinx 7-series"
    if any(c.startswith(("cycloneive_", "dffeas")) for c in cell_types):
        return "Cyclone IV E"
    if any(c.startswith(("TRELLIS_", "CCU2C", "DP16KD", "MULT18X18D")) or c == "LUT4" for c in cell_types):
        return "ECP5"
    if any(c.startswith("SB_") for c in cell_types):
        return "iCE40"
    return None


CELL_TABLES = {"Xilinx 7-series": YOSYS_XC7, "Cyclone IV E": YOSYS_INTEL, "Gowin": GOWIN, "Nexus": NEXUS,
               "GateMate": GATEMATE}  # else ECP5, iCE40


def _records(counts: dict[str, float], path: str, version: str | None, device: str | None,
             date: str | None = None) -> list[Record]:
    family = family_from_cells(list(counts))
    maker = RecordMaker(path, "yosys", version, device, CELL_TABLES.get(family or "", OPEN_FLOW), date, family,
                        part_given=True)
    return [maker.count(cell, count) for cell, count in sorted(counts.items()) if cell not in SKIPPED_CELLS]


def _cell_counts(block: list[str], first_line: int, path: str) -> dict[str, float]:
    """Cell type -> count in a statistics block (either layout), checked against the block's total.

    yosys 0.5x and later count a module's library cells as ``N submodules`` after its ``N cells`` of internal
    ones, and print ``- cells`` (or nothing) when there are none: the total is the two together."""
    counts: dict[str, float] = {}
    total = None
    seen: set[str] = set()  # "cells" and "submodules" lines of the module being read
    in_list = False
    for line in block:
        old_total, new_total = OLD_TOTAL.match(line), NEW_TOTAL.match(line)
        kind = "cells" if old_total or NO_CELLS.match(line) else (new_total.group(2) if new_total else None)
        if kind:
            if kind in seen:
                break  # a second module's block: the first complete one was asked for
            seen.add(kind)
            total = (total or 0.0) + (float((old_total or new_total).group(1)) if old_total or new_total else 0.0)
            in_list = True
            continue
        if not in_list:
            continue
        new_cell, old_cell = NEW_CELL.match(line), OLD_CELL.match(line)
        if new_cell:
            name, count = new_cell.group(2), new_cell.group(1)
        elif old_cell:
            name, count = old_cell.group(1), old_cell.group(2)
        else:
            in_list = not line.strip()  # a blank line may sit inside the list; anything else ends it
            continue
        counts[name] = counts.get(name, 0) + float(count)
    if total is None:
        raise ParseError(path, first_line, "a cell count ('Number of cells:', 'N cells' or 'N submodules')", "none")
    if sum(counts.values()) != total:
        raise ParseError(path, first_line, f"cell types adding up to the {total:.0f} cells",
                         f"{sum(counts.values()):.0f}")
    return counts


def parse_log(text: str, path: str, device: str | None = None) -> list[Record]:
    """The final statistics block of a yosys log (or a file holding yosys' stat output)."""
    require_complete(text, path)
    lines = report_lines(text)
    closing = next((i for i in reversed(range(max(len(lines) - 10, 0), len(lines)))
                    if lines[i].startswith("End of script.")), None)
    if closing is None:
        raise ParseError(path, len(lines), "yosys' closing 'End of script.' line", "end of file")
    version = next((m.group(1) for m in map(VERSION.search, lines[:60]) if m), None)
    # without its banner, the version is the line yosys (0.7 on) prints just after "End of script.": a log that
    # ends before it was cut there
    version = version or next((m.group(1) for m in map(VERSION.match, lines[closing + 1:closing + 4]) if m), None)
    if version is None:
        raise ParseError(path, len(lines), "the 'Yosys <version>' line yosys prints after 'End of script.'",
                         "end of file")
    starts = [i for i, line in enumerate(lines) if STATISTICS.match(line)]
    if not starts:
        raise ParseError(path, 1, "a yosys 'Printing statistics.' section", "none")
    start = starts[-1] + 1
    end = next((i for i in range(start, len(lines)) if BLOCK_END.match(lines[i])), None)
    if end is None:
        raise ParseError(path, len(lines), "the end of the last statistics block", "end of file")
    block = lines[start:end]
    hierarchy = next((i for i, line in enumerate(block) if line.strip() == "=== design hierarchy ==="), None)
    modules = [i for i, line in enumerate(block) if MODULE_HEADER.match(line)]
    if hierarchy is None and len(modules) > 1:
        raise ParseError(path, start + modules[1] + 1, "one module or a design hierarchy block",
                         f"{len(modules)} modules")
    body_start = hierarchy if hierarchy is not None else (modules[0] if modules else 0)
    counts = _cell_counts(block[body_start:], start + body_start + 1, path)
    return _records(counts, path, version, device)


def parse_stat_json(text: str, path: str, device: str | None = None) -> list[Record]:
    """One record per cell type of the whole design (yosys' ``design`` totals)."""
    stat = load_json(text, path, "yosys stat JSON")
    if not isinstance(stat, dict) or not isinstance(stat.get("modules"), dict):
        raise ParseError(path, 1, 'a yosys "stat -json" object with "modules"', "other JSON")
    totals = stat.get("design")
    if totals is None:  # a single module and no hierarchy: its counts are the design's
        modules = list(stat["modules"].values())
        if len(modules) != 1:
            raise ParseError(path, 1, 'a "design" block for a design of several modules', "none")
        totals = modules[0]
    by_type = totals.get("num_cells_by_type") if isinstance(totals, dict) else None
    if not isinstance(by_type, dict) or not all(isinstance(v, int) for v in by_type.values()):
        raise ParseError(path, 1, '"num_cells_by_type" counts in the design totals', "none")
    match = VERSION.search(str(stat.get("creator", "")))
    # In a design kept hierarchical, the totals count each instance of a module of the design as a cell too
    # (beside the cells inside it): those are not hardware of their own.
    cells = {str(k): float(v) for k, v in by_type.items() if k not in stat["modules"]}
    return _records(cells, path, match.group(1) if match else None, device)


# How robobench.parsers.detect finds yosys' reports: its stat JSON (--json of stat), and its log.
READERS = (
    Reader("yosys stat JSON", lambda n, h: json_with("modules")(n, h) and '"creator": "Yosys' in h, parse_stat_json,
           ("_stat.json",), json_top),
    Reader("yosys log", lambda n, h: bool(re.search(r"^\s*\|\s+yosys -- Yosys Open SYnthesis Suite|"
                                                    r"^-- (?:Running command|Executing script)|"
                                                    r"^\d+\. Executing .* frontend|"
                                                    r"^\d+(?:\.\d+)*\. Printing statistics\.$", h, re.M)),
           parse_log, (".log", ".rpt"), named(r"^Top module:\s+\\?(\S+)")),  # Amaranth keeps it as <top>.rpt
)
