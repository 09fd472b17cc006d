# SPDX-License-Identifier: MIT
"""The paper's Tables 1 to 4 from whatever results exist, like for like beside the published numbers.

Each app column shows two configurations of the same RTL (camera_line's PROCESSED_FRAME): the **paper
architecture** (two frame buffers per camera, as the published designs) and **this library** (one), then the
published number and a ratio for each (ours / published: below 1 is fewer resources). The paper architecture
against the published number is the toolchain's effect; this library against it adds the design's. A row says
what its numbers count (its unit) and, where that is not the table's own row, which published number it is set
against (packed SLICEs against Diamond's, in Table 1). Percentages are of the part's rated capacity
(robobench.taxonomy), the published ones as the paper printed them. An empty cell says why, in a footnote: the
build list's reason (a vendor tool not on PATH), or that nothing was built or imported.

Rendered to Markdown, HTML and LaTeX (booktabs) with jinja2, and to CSV (the long table).
"""

from __future__ import annotations

import tomllib
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import jinja2
import pandas as pd

from robobench import flows, paper
from robobench.errors import RobobenchError
from robobench.fileio import write_atomically
from robobench.matrix import matrix
from robobench.paper import APPS, LIKE_FOR_LIKE_TARGET
from robobench.schema import blank, cell_text
from robobench.taxonomy import same_part

FORMATS = ("md", "html", "tex")
TEMPLATES = jinja2.Environment(loader=jinja2.PackageLoader("robobench", "templates"), autoescape=False,
                               keep_trailing_newline=True, trim_blocks=True, lstrip_blocks=True)
Selector = Callable[[pd.DataFrame], tuple[float, float | None] | None]
CONFIGURATIONS = (("paper", "paper architecture"), ("library", "this library"))
HEADINGS = {"follower_1cam": "Single camera", "follower_2cam": "Two cameras", "tracker_3cam": "Three cameras"}


def first_count(tool_prefix: str, resource: str, unit: str) -> Selector:
    """The first parentless row of a class and unit from a tool: (used, percent)."""
    def select(rows: pd.DataFrame) -> tuple[float, float | None] | None:
        hit = rows[rows["tool"].astype(str).str.startswith(tool_prefix) & (rows["resource"] == resource)
                   & (rows["unit"] == unit) & rows["parent"].isna()]
        if hit.empty:
            return None
        row = hit.iloc[0]
        return float(row["used"]), None if blank(row["percent"]) else float(row["percent"])
    return select


def summed(tool: str, unit: str, resources: tuple[str, ...] | None = None) -> Selector:
    """The sum of a tool's parentless counts in one unit (LUT1 .. LUT6 and shift registers, all LUT6 sites), with
    its percentage of their common rated capacity."""
    def select(rows: pd.DataFrame) -> tuple[float, float | None] | None:
        hit = rows[(rows["tool"] == tool) & (rows["unit"] == unit) & rows["parent"].isna()]
        if resources:
            hit = hit[hit["resource"].isin(resources)]
        if hit.empty:
            return None
        used, capacity = float(hit["used"].sum()), hit["available"].dropna()
        return used, round(100 * used / float(capacity.iloc[0]), 2) if len(capacity) else None
    return select


def xc7_block_ram_tiles(rows: pd.DataFrame) -> tuple[float, float | None] | None:
    """yosys' RAMB36E1 and RAMB18E1 as 36 Kbit tiles, Vivado's "Block RAM Tile" unit (two RAMB18 share one).
    yosys' stat lists only the cells a design has, so a synthesis without either used none (a headless app)."""
    synthesized = rows[rows["tool"] == "yosys"]
    if synthesized.empty:
        return None
    tiles = synthesized[synthesized["native_name"].isin(["RAMB36E1", "RAMB18E1"])]
    if tiles.empty:
        return 0.0, 0.0
    used = float((tiles["used"] * tiles["native_name"].map({"RAMB36E1": 1.0, "RAMB18E1": 0.5})).sum())
    ramb18 = tiles[tiles["native_name"] == "RAMB18E1"]["available"].dropna()
    return used, round(100 * used / (float(ramb18.iloc[0]) / 2), 2) if len(ramb18) else None


def yosys_cells(rows: pd.DataFrame) -> tuple[float, float | None] | None:
    """Every cell yosys' synthesis left (its 'Number of cells'), the count the paper's open-flow column printed
    as 'Logic Slice'. A cell count has no capacity, so no percentage."""
    cells = rows[(rows["tool"] == "yosys") & ~rows["resource"].isin(["seconds", "peak_memory_mb"])
                 & rows["parent"].isna()]
    return (float(cells["used"].sum()), None) if len(cells) else None


@dataclass(frozen=True)
class Resource:
    """A row: the paper's resource name, what our number counts, how to read it per toolchain, and what it is set
    against (by default the same row of the same table; ``published`` names another, ``against`` says what)."""

    name: str
    unit: str
    ours: Selector | dict[str, Selector]
    published: tuple[int, str] | None = None
    against: str = ""

    def reader(self, toolchain: str) -> Selector | None:
        return self.ours.get(toolchain) if isinstance(self.ours, dict) else self.ours


@dataclass(frozen=True)
class Source:
    """A line of a table: how it is labelled, the configuration, and the build (target, toolchain) it reads."""

    label: str
    configuration: str  # paper | library
    target: str
    toolchain: str


@dataclass(frozen=True)
class Board:
    name: str                      # the paper's board name (resource_tables.csv)
    sources: tuple[Source, ...]    # this project's builds for it, one line each
    note: str = ""                 # a fact of this board a reader needs (headless: no frame buffer)


@dataclass(frozen=True)
class TableSpec:
    number: int
    title: str
    toolchain: str
    boards: tuple[Board, ...]
    rows: tuple[Resource, ...]

    def targets(self) -> dict[str, str]:
        """target -> the paper's board name, of the table's own toolchain, every configuration."""
        return {source.target: board.name for board in self.boards for source in board.sources
                if source.toolchain == self.toolchain}


def _both(target: str, toolchain: str, prefix: str = "", paper: str | None = None) -> tuple[Source, ...]:
    """The paper-architecture build (``paper``, default ``<target>_paper``) and the library's (``target``)."""
    return (Source(f"{prefix}paper architecture", "paper", paper or f"{target}_paper", toolchain),
            Source(f"{prefix}this library", "library", target, toolchain))


ESTIMATE = "yosys-xc7 estimate, "
INTEL_ESTIMATE = "yosys-intel estimate, "


TABLES = (
    TableSpec(1, "Open flow (yosys + nextpnr) on the ULX3S, LFE5U-85F", "yosys+nextpnr",
              (Board("ULX3S", _both(LIKE_FOR_LIKE_TARGET, "yosys+nextpnr", paper="ulx3s_paper")),),
              (Resource("RAM16K", "DP16KD blocks", first_count("nextpnr-ecp5", "bram", "DP16KD")),
               Resource("Logic Slice", "yosys cells, as the paper's open flow counted", yosys_cells),
               Resource("SLICE, packed", "SLICE sites nextpnr used", first_count("nextpnr-ecp5", "logic", "SLICE"),
                        (2, "Logic Slice"), "Diamond's Logic Slice (Table 2), the same unit"),
               Resource("IO Slice", "PIO", first_count("nextpnr-ecp5", "io", "PIO")))),
    TableSpec(2, "Lattice Diamond (area) on the ULX3S, LFE5U-85F", "diamond",
              (Board("ULX3S", _both("ulx3s_diamond", "diamond")),),
              (Resource("RAM16K", "DP16KD blocks", first_count("diamond", "bram", "DP16KD")),
               Resource("Logic Slice", "SLICEs", first_count("diamond", "logic", "SLICE")),
               Resource("IO Slice", "PIO", first_count("diamond", "io", "PIO")))),
    TableSpec(3, "Vivado on the Nexys4 DDR (XC7A100T) and the Zybo Z7-20 (XC7Z020), beside yosys' estimate", "vivado",
              (Board("Nexys4 DDR", (*_both("nexys4ddr_yosys", "yosys-xc7", ESTIMATE), *_both("nexys4ddr", "vivado",
                                                                                            "Vivado, "))),
               Board("Zybo Z7-20", (Source(f"{ESTIMATE}this library", "library", "zybo_z7_20_yosys", "yosys-xc7"),
                                    Source("Vivado, this library", "library", "zybo_z7_20", "vivado")),
                     "headless (the board has no VGA port), so no frame buffer in either configuration")),
              (Resource("Slice LUTs", "LUT6 sites", {"vivado": first_count("vivado", "logic", "LUT6"),
                                                     "yosys-xc7": summed("yosys", "LUT6")}),
               Resource("Slice Registers", "FF", {"vivado": first_count("vivado", "ff", "FF"),
                                                  "yosys-xc7": summed("yosys", "FF", ("ff",))}),
               Resource("BRAM 36K", "36 Kbit tiles", {"vivado": first_count("vivado", "bram", "RAMB36 tile"),
                                                      "yosys-xc7": xc7_block_ram_tiles}),
               Resource("Bonded IOB", "IOB", {"vivado": first_count("vivado", "io", "IOB"),
                                              "yosys-xc7": summed("yosys", "IOB", ("io",))}))),
    TableSpec(4, "Quartus on the Cyclone 10 LP 10CL080YF484I7G, beside yosys' estimate", "quartus",
              (Board("Cyclone 10 LP", (*_both("c10lp_yosys", "yosys-intel", INTEL_ESTIMATE),
                                       *_both("c10lp", "quartus", "Quartus, "))),),
              # yosys' M9K cells say how many blocks, not how many of their bits hold data: the estimate has no
              # memory bits, Quartus both; the paper printed only the bits.
              (Resource("Memory bits", "bits", {"quartus": first_count("quartus", "bram", "bit")}),
               Resource("M9K blocks", "M9K", {"quartus": first_count("quartus", "bram", "M9K"),
                                              "yosys-intel": summed("yosys", "M9K", ("bram",))}),
               Resource("Logic elements", "LE", {"quartus": first_count("quartus", "logic", "LE"),
                                                 "yosys-intel": summed("yosys", "LE", ("logic",))}),
               Resource("IO pins", "pins", {"quartus": first_count("quartus", "io", "pin"),
                                            "yosys-intel": summed("yosys", "pin", ("io",))}))),
)


@dataclass(frozen=True)
class Column:
    """Where a paper table's cell comes from: the paper's app column, in one configuration, is this design built
    for this target. By default design = app and the target is the table's; a mapping file names others."""

    app: str
    configuration: str
    design: str
    target: str


@dataclass
class Mapping:
    """A user's designs on the paper's columns (a TOML file): [[column]] table, app, configuration, design,
    target. A column it does not name keeps this project's design and target."""

    columns: dict[tuple[int, str, str], tuple[str, str]] = field(default_factory=dict)

    def column(self, table: int, app: str, configuration: str, target: str) -> Column:
        design, chosen = self.columns.get((table, app, configuration), (app, target))
        return Column(app, configuration, design, chosen)


def load_mapping(path: Path | None) -> Mapping:
    """The mapping file, or the project's own columns when there is none."""
    if path is None:
        return Mapping()
    try:
        entries = tomllib.loads(path.read_text())["column"]
        columns = {(int(e["table"]), str(e["app"]), str(e.get("configuration", "library"))):
                   (str(e["design"]), str(e["target"])) for e in entries}
    except FileNotFoundError:
        raise RobobenchError(f"{path}: no such mapping file") from None
    except (tomllib.TOMLDecodeError, KeyError, TypeError, ValueError) as error:
        raise RobobenchError(f"{path}: expected [[column]] tables with table, app, design, target (and "
                             f"configuration: paper or library): {error}") from None
    for table, app, configuration in columns:
        if table not in {t.number for t in TABLES} or app not in APPS or configuration not in dict(CONFIGURATIONS):
            raise RobobenchError(f"{path}: column table={table} app={app} configuration={configuration}: the "
                                 f"tables are 1 to 4, the apps {', '.join(APPS)}, the configurations paper, library")
    return Mapping(columns)


UNREPORTED = "the build's reports do not print this resource"


def _reason(reasons: dict[tuple[str, str, str], str], design: str, target: str, toolchain: str) -> str:
    return reasons.get((design, target, toolchain),
                       "not built: no run or import of it in the store (`robobench run`, or `robobench import` its "
                       "reports)")


def build_reasons(builds: pd.DataFrame | None) -> dict[tuple[str, str, str], str]:
    """(design, target, toolchain) -> why the last run left it without results, from its build list."""
    if builds is None or builds.empty:
        return {}
    missing = builds[builds["status"].isin(["skipped", "does not fit", "failed"])]
    said = {"skipped": "not built", "does not fit": "does not fit", "failed": "failed"}
    return {(row.design, row.target, row.toolchain): f"{said[row.status]}: {row.reason}"
            for row in missing.itertuples(index=False)}


def long_table(results: pd.DataFrame, spec: TableSpec, published: pd.DataFrame,
               reasons: dict[tuple[str, str, str], str] | None = None, mapping: Mapping | None = None) -> pd.DataFrame:
    """One row per board x app x configuration x resource: ours (used, percent, or why it is empty), the
    published number it is set against (used, percent as printed, which table), and the ratio."""
    mapping = mapping or Mapping()
    rows = []
    for board in spec.boards:
        for app in APPS:
            own = published[(published["table"] == spec.number) & (published["board"] == board.name)
                            & (published["app"] == app)]
            resolution = own["resolution"].iloc[0] if len(own) else ""
            for source in board.sources:
                column = (mapping.column(spec.number, app, source.configuration, source.target)
                          if source.toolchain == spec.toolchain else Column(app, source.configuration, app,
                                                                            source.target))
                built = results[(results["design"] == column.design) & (results["target"] == column.target)
                                & (results["toolchain"] == source.toolchain)]
                devices = sorted(set(built["device"].dropna())) if len(built) else []
                forced = sorted(set(built.reindex(columns=["forced"])["forced"].dropna())) if len(built) else []
                for resource in spec.rows:
                    reader = resource.reader(source.toolchain)
                    ours = reader(built) if len(built) and reader else None
                    table, name = resource.published or (spec.number, resource.name)
                    theirs = published[(published["table"] == table) & (published["board"] == board.name)
                                       & (published["app"] == app) & (published["resource"] == name)]
                    their_used = float(theirs["used"].iloc[0]) if len(theirs) else None
                    missing = None
                    if ours is None:
                        missing = (_reason(reasons or {}, column.design, column.target, source.toolchain)
                                   if built.empty else UNREPORTED)
                    rows.append({
                        "table": spec.number, "board": board.name, "app": app, "resolution": resolution,
                        "resource": resource.name, "unit": resource.unit, "source": source.label,
                        "configuration": source.configuration, "toolchain": source.toolchain,
                        "design": column.design, "target": column.target,
                        "device": devices[0] if len(devices) == 1 else ", ".join(devices) or None,
                        "forced": "; ".join(forced) or None,
                        "used": ours[0] if ours else None, "percent": ours[1] if ours else None,
                        "missing": missing, "published_used": their_used,
                        "published_percent": float(theirs["percent"].iloc[0]) if len(theirs) else None,
                        "published_percent_text": theirs["percent_text"].iloc[0] if len(theirs) else None,
                        "published_table": table if len(theirs) else None,
                        "ratio": round(ours[0] / their_used, 2) if ours and their_used else None})
    return pd.DataFrame(rows)


def number_text(value: float, fmt: str) -> str:
    """A count as the paper prints it: whole numbers with thin-space thousands separators from 10 000 up."""
    text = cell_text(value)
    if isinstance(value, float) and value.is_integer() and abs(value) >= 10_000:
        groups = f"{int(value):,}".split(",")
        text = {"tex": "\\,", "html": "&#8239;"}.get(fmt, "\u202f").join(groups)
    return text


def escape(text: str, fmt: str) -> str:
    if fmt == "tex":
        return text.replace("\\", "\\textbackslash{}").replace("_", "\\_").replace("%", "\\%").replace("&", "\\&")
    if fmt == "html":
        return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
    return text.replace("|", "\\|")


def _percent_sign(fmt: str) -> str:
    return "\\%" if fmt == "tex" else "%"


def count_text(used: object, percent: object, fmt: str) -> str:
    text = number_text(used, fmt)  # type: ignore[arg-type]
    if not blank(percent):
        text += f" ({cell_text(percent)} {_percent_sign(fmt)})"
    return text


@dataclass
class Rendered:
    """A table's cells as text in one format, and its footnotes."""

    blocks: list[tuple[str, str, list[tuple[str, str, list[str]]]]]  # (board, note, rows of (resource, line, cells))
    columns: list[tuple[str, str, str]]  # (app, heading, resolution)
    notes: list[str]


def _published_cell(row: pd.Series, spec: TableSpec, fmt: str) -> str:
    if blank(row["published_used"]):
        return "—"
    text = number_text(row["published_used"], fmt)
    if not blank(row["published_percent_text"]):
        text += f" ({row['published_percent_text']} {_percent_sign(fmt)})"
    return text


def _cells(table: pd.DataFrame, spec: TableSpec, fmt: str, checks: list[str], parts: dict[str, str]) -> Rendered:
    """The paper's layout, apps as columns and resources as rows, each resource in lines: every source (both
    configurations, of each toolchain the table shows), the published number, and a ratio per source."""
    marks: dict[str, str] = {}

    def mark(reason: str) -> str:
        if reason not in marks:
            marks[reason] = "abcdefghijklmnopqrstuvwxyz"[len(marks)]
        return marks[reason]

    def measured(row: pd.Series) -> str:
        if blank(row["used"]):  # a build that ran but whose reports lack the resource is built: a dash
            return f"{'—' if row['missing'] == UNREPORTED else 'not built'} ({mark(row['missing'])})"
        text = count_text(row["used"], row["percent"], fmt)
        if not blank(row.get("forced")):
            text += f" ({mark('imported with --force, though ' + str(row['forced']))})"
        part = parts.get(row["board"])
        if not blank(row["device"]) and part and not same_part(str(row["device"]).split(", ")[0], part):
            other = f"measured on {row['device']}, not the {part} of this table: its percentages are of that part"
            text += f" ({mark(other)})"
        return text

    times = "$\\times$" if fmt == "tex" else " \u00d7 "
    columns = [(app, HEADINGS.get(app, app), str(group["resolution"].iloc[0]).replace("x", times))
               for app, group in table.groupby("app", sort=False)]
    # One lookup per cell instead of a filter of the whole table for each line of each cell.
    by_cell = {key: group.set_index("source")
               for key, group in table.groupby(["board", "app", "resource"], sort=False)}
    blocks = []
    for board in spec.boards:
        body = []
        for resource in spec.rows:
            # Each source's line, the published line, then a ratio line per source.
            lines = [("measured", source) for source in board.sources] + [("published", None)]
            lines += [("ratio", source) for source in board.sources]
            for number, (kind, source) in enumerate(lines):
                cells = []
                for app, _, _ in columns:
                    rows = by_cell[(board.name, app, resource.name)]
                    if kind == "published":
                        cells.append(_published_cell(rows.iloc[0], spec, fmt))
                    else:
                        row = rows.loc[source.label]
                        cells.append(measured(row) if kind == "measured" else cell_text(row["ratio"]))
                label = source.label if kind == "measured" else (
                    f"ratio, {source.label} / published" if kind == "ratio" else
                    f"published, Table {resource.published[0]}" if resource.published else "published")
                name = f"{resource.name} ({resource.unit})" if number == 0 else ""
                body.append((escape(name, fmt), escape(label, fmt), cells))
        blocks.append((board.name, escape(board.note, fmt), body))
    notes = [f"{r.name}: set against {r.against}." for r in spec.rows if r.against]
    shown = {source.toolchain for board in spec.boards for source in board.sources}
    notes += [f"{flow.label}: synthesis only, no placement, so LUTs and registers are not packed."
              for flow in flows.FLOWS if flow.label and flow.toolchain in shown]
    notes += [f"({letter}) {reason}" for reason, letter in marks.items()]
    notes += checks
    return Rendered(blocks, columns, [escape(n, fmt) for n in notes])


LEGEND = ("For each app, built here: the paper architecture (this library's RTL with the published designs' memory "
          "architecture, a second, processed frame buffer per camera) and this library (one buffer per camera); then "
          "the published number and each ratio ours / published (below 1: fewer resources). The paper architecture's "
          "block RAM against the published is the toolchain's effect alone; its logic also counts this library's "
          "cores, which do more than the published ones (the GoPiGo3 message sequencer and the motor law in every "
          "app), and this library / published adds the one-buffer design. Our percentages are of the part's rated "
          "capacity (bench/robobench/taxonomy.py), the published ones as the paper printed them.")


def render(table: pd.DataFrame, spec: TableSpec, fmt: str, checks: list[str] | None = None,
           parts: dict[str, str] | None = None) -> str:
    """One table in one format. ``parts``: the paper's board name -> the part a measurement should be of (a
    measurement of another part is marked and says so)."""
    rendered = _cells(table, spec, fmt, checks or [], parts or {})
    return TEMPLATES.get_template(f"table.{fmt}.j2").render(
        spec=spec, columns=rendered.columns, blocks=rendered.blocks, notes=rendered.notes,
        legend=escape(LEGEND, fmt), multi_board=len(spec.boards) > 1)


def board_parts() -> dict[str, str]:
    """The paper's board name -> the part this project builds for it (from the .core files' targets)."""
    parts = {entry.target: entry.part for entry in matrix() if entry.part}
    return {board.name: parts[source.target] for spec in TABLES for board in spec.boards
            for source in board.sources if source.configuration == "library" and source.target in parts}


def write_tables(results: pd.DataFrame, directory: Path, builds: pd.DataFrame | None = None,
                 mapping: Mapping | None = None) -> list[Path]:
    published = paper.published()
    reasons = build_reasons(builds)
    parts = board_parts()
    checks = paper.inconsistencies(parts)
    written = []
    for spec in TABLES:
        table = long_table(results, spec, published, reasons, mapping)
        for fmt in FORMATS:
            path = directory / f"table{spec.number}.{fmt}"
            write_atomically(path, render(table, spec, fmt, checks.get(spec.number, []), parts))
            written.append(path)
        path = directory / f"table{spec.number}.csv"
        write_atomically(path, table.to_csv(index=False, lineterminator="\n"))
        written.append(path)
    return written
