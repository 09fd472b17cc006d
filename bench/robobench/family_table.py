# SPDX-License-Identifier: MIT
"""Table 5, beyond the paper: each app on each device family, measured with the open tools, in the family's own
units: logic (its LUT or logic cell), flip-flops, block RAM in blocks and in the bits those blocks hold, DSP, IO
and the slowest clock's Fmax against its constraint. One block per family (its board, part and tool), the apps as
columns, as Tables 1 to 4 are laid out; rendered by the same templates, and to CSV (the long table).

Numbers come from the builds of this run or the store (placed counts from nextpnr; for a synthesis estimate,
yosys' cells, never packed). A family without a flow here, an app without a target on the family's board, and a
build that did not fit say so in a footnote; so does every other build of the family that did not fit.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from robobench.build import FRAME_SIZES
from robobench.cores import target_parameters
from robobench.fileio import write_atomically
from robobench.flows import OPEN_TOOLCHAIN
from robobench.matrix import matrix
from robobench.paper import LIKE_FOR_LIKE_TARGET
from robobench.schema import blank, cell_text
from robobench.tables import (
    FORMATS,
    HEADINGS,
    TEMPLATES,
    UNREPORTED,
    Selector,
    build_reasons,
    count_text,
    escape,
    first_count,
    summed,
    xc7_block_ram_tiles,
)
from robobench.taxonomy import BLOCK_BITS, FAMILY_UNITS, family_of

APPS = ("follower_1cam", "follower_2cam", "tracker_3cam", "self_balancing")
NUMBER = 5
TITLE = "Each app on each device family, open tools, the family's own units (beyond the paper)"


@dataclass(frozen=True)
class Family:
    """A family's line of builds: the board it is built for, what reads its counts, and its units."""

    name: str
    board: str                  # the board and part, as the block's heading says it
    target: str                 # every app's target on that board ("" where there is no flow here)
    tool: str                   # the report tool whose counts are read: nextpnr-* (placed), or yosys (estimate)
    logic: str                  # the family's logic unit
    block: str                  # its block RAM unit
    why_not: str = ""           # why nothing is built here yet, for a family without a flow

    @property
    def block_bits(self) -> int:
        """The bits one block holds (0 for a unit the part table does not size)."""
        return BLOCK_BITS.get(self.block, 0)


FAMILIES = (
    Family("ECP5", "ULX3S, LFE5U-85F, yosys + nextpnr-ecp5 (VGA screen)", LIKE_FOR_LIKE_TARGET, "nextpnr-ecp5", "LUT4",
           "DP16KD"),
    Family("iCE40", "Alhambra II, iCE40HX4K, yosys + nextpnr-ice40 (headless)", "alhambra2", "nextpnr-ice40", "LC",
           "RAM4K"),
    Family("Gowin", "Tang Nano 20K, GW2AR-18, yosys + nextpnr-himbaechel-gowin (headless)", "tangnano20k",
           "nextpnr-himbaechel-gowin", "LUT4", "BSRAM"),
    Family("Lattice Nexus", "CrossLink-NX EVN, LIFCL-40, yosys + nextpnr-nexus + prjoxide (VGA screen; the camera apps "
           "at 25 MHz)", "crosslink_nx_evn", "nextpnr-nexus", "LUT4", "EBR"),
    Family("GateMate", "CCGM1A1, yosys + nextpnr-himbaechel-gatemate + gmpack (pins left to the placer)",
           "gatemate", "nextpnr-himbaechel-gatemate", "CPE_LT", "RAM_HALF"),
    Family("Xilinx 7-series, estimate", "Nexys4 DDR, XC7A100T, yosys synth_xilinx (synthesis only, not placed)",
           "nexys4ddr_yosys", "yosys", "LUT6", "RAMB36 tile"),
    Family("Cyclone 10 LP, estimate", "10CL080, yosys synth_intel, M9K blocks by yosys' rules (synthesis only, "
           "not placed)", "c10lp_yosys", "yosys", "LE", "M9K"),
)
ROWS = ("frame", "logic", "flip-flops", "block RAM", "block RAM bits", "DSP", "IO", "Fmax")
LEGEND = ("Counts are what the tools placed (nextpnr), or for an estimate what yosys mapped; percentages are of the "
          "part's rated capacity (bench/robobench/taxonomy.py). Block RAM bits are the capacity of the blocks used, "
          "not the bits stored.")


@dataclass(frozen=True)
class Layout:
    """What Table 5 shows: a block per family with the apps as columns. This project's is the paper's robots on
    its boards (:data:`OWN`); another project's is :func:`derived` from what it built."""

    families: tuple[Family, ...]
    apps: tuple[str, ...]
    headings: dict[str, str]
    rows: tuple[str, ...]
    legend: str
    title: str = TITLE


OWN = Layout(FAMILIES, APPS, {**HEADINGS, "self_balancing": "Self-balancing"}, ROWS,
             LEGEND + " Each family's board and frame size differ (the headless boards keep no frame buffer): compare "
             "a family's rows with each other, and across families only with its board's note in mind.")


def derived(results: pd.DataFrame, builds: pd.DataFrame | None = None) -> Layout:
    """Another project's Table 5: a block per target it built with the open tools (its part's family, the
    family's units, nextpnr's placed counts or yosys' estimate), its designs as columns (a design whose builds
    all failed too, each cell saying why)."""
    built = results[(results["toolchain"] == OPEN_TOOLCHAIN) & results["resource"].ne("seconds")]
    families = []
    for target, rows in built.groupby("target", sort=True):
        tools = sorted(set(rows["tool"].dropna()))
        tool = next((t for t in tools if t.startswith("nextpnr")), "yosys")
        parts = rows["device"].dropna()
        part = str(parts.iloc[0]) if len(parts) else None
        known = rows["family"].dropna()
        family = family_of(part) or (str(known.iloc[0]) if len(known) else None)
        # the family's own units where the part table knows them (a bram class the design leaves empty has no
        # rows to tell it); yosys' estimate counts its cells in its own logic unit
        units = FAMILY_UNITS.get(family or "", {})
        logic = _unit(rows, tool, "logic") if tool == "yosys" else units.get("logic") or _unit(rows, tool, "logic")
        block = units.get("bram") or _unit(rows, tool, "bram")
        how = "placed" if tool != "yosys" else "synthesis only, not placed"
        families.append(Family(f"{family or 'unknown family'}, {target}", f"{part or 'no part named'}, {tool} ({how})",
                               str(target), tool, logic, block))
    tried = set() if builds is None else set(builds[builds["toolchain"] == OPEN_TOOLCHAIN]["design"])
    apps = tuple(sorted(set(built["design"]) | tried))
    return Layout(tuple(families), apps, {app: "design" for app in apps}, ROWS[1:], LEGEND,
                  "Each design on each device family, open tools, the family's own units")


def _unit(rows: pd.DataFrame, tool: str, resource: str) -> str:
    """The unit most of the tool's top-level rows of a class count in (a family the part table has no units for)."""
    top = rows[(rows["tool"] == tool) & (rows["resource"] == resource) & rows["parent"].isna()]["unit"].dropna()
    return str(top.mode().iloc[0]) if len(top) else ""


def _block_ram(family: Family) -> Selector:
    if family.block == "RAMB36 tile":  # yosys' RAMB18 and RAMB36 cells as Vivado's tiles
        return xc7_block_ram_tiles
    return summed("yosys", family.block, ("bram",)) if family.tool == "yosys" else first_count(
        family.tool, "bram", family.block)


def _logic(family: Family) -> Selector:
    return summed("yosys", family.logic) if family.tool == "yosys" else first_count(family.tool, "logic",
                                                                                     family.logic)


def _flip_flops(family: Family) -> Selector:
    # nextpnr-ice40 places flip-flops inside its logic cells and reports no FF BEL: yosys' count it is.
    return summed("yosys", "FF", ("ff",)) if family.tool in ("yosys", "nextpnr-ice40") else first_count(
        family.tool, "ff", "FF")


def _io(family: Family) -> Selector:
    """Every I/O cell the tool counts (Gowin's IOB and IOBUF), as a percentage only of a rated package: a tool's
    own count is of the die's pads, not the package's pins."""
    def select(rows: pd.DataFrame) -> tuple[float, float | None] | None:
        io = rows[(rows["tool"] == family.tool) & (rows["resource"] == "io") & rows["parent"].isna()]
        if io.empty:
            return None
        used, rated = float(io["used"].sum()), io[io["capacity_source"] == "rated"]["available"].dropna()
        return used, round(100 * used / float(rated.iloc[0]), 2) if len(rated) else None
    return select


def frame_size(app: str, target: str, targets: set[tuple[str, str]]) -> str | None:
    """The frame the app's target keeps ("320x240" from its SCALE), "—" for an app without frames."""
    if (app, target) not in targets:
        return None
    scale = target_parameters(f"fpga-robotics:apps:{app}", target).get("SCALE", {}).get("default")
    return FRAME_SIZES.get(int(scale), f"SCALE={scale}") if scale is not None else "—"


def _dsp(family: Family, rows: pd.DataFrame) -> str | None:
    """Every DSP cell type used, in its own width ("2 MULT9X9"); "0" where none is."""
    dsp = rows[(rows["tool"] == family.tool) & (rows["resource"] == "dsp") & rows["parent"].isna()
               & (rows["used"] > 0)]
    return " + ".join(f"{cell_text(r.used)} {r.unit}" for r in dsp.itertuples()) or "0"


def _fmax(family: Family, rows: pd.DataFrame) -> str | None:
    """The slowest clock's Fmax against its constraint: "147.4 MHz (27 MHz asked)"; None for an estimate."""
    clocks = rows[(rows["tool"] == family.tool) & (rows["resource"] == "fmax_mhz")].sort_values("fmax_mhz")
    if clocks.empty:
        return None
    slowest = clocks.iloc[0]
    asked = "" if blank(slowest["constraint_mhz"]) else f", {cell_text(slowest['constraint_mhz'])} asked"
    return f"{round(float(slowest['fmax_mhz']), 1)} MHz ({slowest['clock']}{asked})"


def long_table(results: pd.DataFrame, builds: pd.DataFrame | None = None, layout: Layout = OWN) -> pd.DataFrame:
    """One row per family x app x resource: the count (used, percent of the rated part) or its text (DSP,
    Fmax), or why it is empty."""
    # why a build of the run has no results, by design and target: a target is built by one toolchain
    reason_of = {(design, target): why for (design, target, _), why in build_reasons(builds).items()}
    targets = {(entry.design, entry.target) for entry in matrix()} if "frame" in layout.rows else set()
    rows = []
    for family in layout.families:
        for app in layout.apps:
            built = results[(results["design"] == app) & (results["target"] == family.target)] if family.target \
                else results.iloc[0:0]
            missing = None
            if built.empty:
                missing = family.why_not or reason_of.get((app, family.target)) or "no target for this board"
            device = str(built["device"].dropna().iloc[0]) if len(built) and built["device"].notna().any() else None
            blocks = None if built.empty else _block_ram(family)(built)
            values = {"logic": None if built.empty else _logic(family)(built),
                      "flip-flops": None if built.empty else _flip_flops(family)(built),
                      "block RAM": blocks,
                      "block RAM bits": (blocks[0] * family.block_bits, blocks[1]) if blocks and family.block_bits
                      else None,
                      "IO": None if built.empty else _io(family)(built)}
            texts = {"frame": None if built.empty else frame_size(app, family.target, targets),
                     "DSP": None if built.empty else _dsp(family, built),
                     "Fmax": None if built.empty else _fmax(family, built)}
            units = {"frame": "pixels", "logic": family.logic, "flip-flops": "FF", "block RAM": family.block,
                     "block RAM bits": f"bits of the {family.block}s", "DSP": "cells", "IO": "pins",
                     "Fmax": "MHz, slowest clock"}
            for resource in layout.rows:
                value, text = values.get(resource), texts.get(resource)
                why = missing or (None if value or text else
                                  "synthesis only: no timing" if resource == "Fmax" and family.tool == "yosys"
                                  else UNREPORTED)
                rows.append({"table": NUMBER, "family": family.name, "board": family.board, "app": app,
                             "target": family.target or None, "device": device, "tool": family.tool,
                             "resource": resource, "unit": units[resource], "used": value[0] if value else None,
                             "percent": value[1] if value else None, "text": text, "missing": why})
    return pd.DataFrame(rows)


def _did_not_fit(builds: pd.DataFrame | None) -> list[str]:
    """Every build of the run that ran out of a resource, with what it needed and the frame that fits."""
    if builds is None or builds.empty:
        return []
    verdicts = builds[builds["status"] == "does not fit"]
    return [f"{row.design} for {row.target} ({family_of(row.part) or row.part}): does not fit, {row.reason}."
            for row in verdicts.itertuples(index=False)]


@dataclass(frozen=True)
class _Spec:  # what the templates read of a table
    number: int
    title: str


def render(table: pd.DataFrame, fmt: str, builds: pd.DataFrame | None = None, layout: Layout = OWN) -> str:
    marks: dict[str, str] = {}

    def cell(row: pd.Series) -> str:
        if not blank(row["missing"]):
            letter = marks.setdefault(str(row["missing"]), "abcdefghijklmnopqrstuvwxyz"[len(marks)])
            return f"not built ({letter})" if str(row["missing"]).startswith(("no ", "not built")) else \
                f"— ({letter})"
        if not blank(row["text"]):
            text = escape(str(row["text"]), fmt)
            # a hierarchical clock name (camera[0].line.buffer.rd_clk) may break after its dots in a narrow column
            return re.sub(r"\.(?=[A-Za-z\[])", lambda _: ".\\allowbreak{}", text) if fmt == "tex" else text
        return count_text(row["used"], row["percent"], fmt)

    blocks = []
    first = {key: group.iloc[0] for key, group in table.groupby(["family", "resource", "app"], sort=False)}
    for family in layout.families:
        body = [(escape(f"{resource} ({first[(family.name, resource, layout.apps[0])]['unit']})", fmt), "",
                 [cell(first[(family.name, resource, app)]) for app in layout.apps])
                for resource in layout.rows]
        blocks.append((escape(family.name, fmt), escape(family.board, fmt), body))
    columns = [(app, layout.headings[app], "") for app in layout.apps]
    notes = [f"({letter}) {reason}" for reason, letter in marks.items()] + _did_not_fit(builds)
    return TEMPLATES.get_template(f"table.{fmt}.j2").render(
        spec=_Spec(NUMBER, layout.title), columns=columns, blocks=blocks, notes=[escape(n, fmt) for n in notes],
        legend=escape(layout.legend, fmt), multi_board=True,
        # four apps, and texts (DSP cells, Fmax) that wrap: narrow paragraph columns fit a plain article's page
        tex_columns=">{\\raggedright}p{2.0cm}@{}p{0pt}", tex_cell=">{\\raggedleft\\arraybackslash}p{2.2cm}")


def write_family_table(results: pd.DataFrame, directory: Path, builds: pd.DataFrame | None = None,
                       layout: Layout = OWN) -> list[Path]:
    if not layout.families:
        return []
    table = long_table(results, builds, layout)
    written = []
    for fmt in FORMATS:
        path = directory / f"table{NUMBER}.{fmt}"
        write_atomically(path, render(table, fmt, builds, layout))
        written.append(path)
    path = directory / f"table{NUMBER}.csv"
    write_atomically(path, table.to_csv(index=False, lineterminator="\n"))
    return [*written, path]
