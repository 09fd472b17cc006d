# SPDX-License-Identifier: MIT
"""Vivado ``report_utilization`` (synthesized and placed, 2014.4 to 2025.2) and the timing summary's Fmax.

The report is cut into its numbered sections as edalize's ``VivadoReporting`` reads them (a title over a line of
dashes, then a table boxed by ``+---+`` rules: the header alone, or the header and its rows), by a line scan
rather than its pyparsing grammar, which took 100 ms a report; it finds every section of the fixtures from 2014.4
to 2025.2, with or without the Prohibited column. edalize then turns each table into a DataFrame and loses the
indentation that says "LUT as Logic" is part of "Slice LUTs", keeps the "*" of "Slice LUTs*" (synthesis
estimates) in the name, and its summary reads only LUTs, registers, block RAM and DSPs. Here every row of the
resource sections becomes a record with its parent; "Bonded IOB" is the I/O count, never "Bonded IOPADs" (the
Zynq PS's fixed pads).

From ``report_timing_summary``: the "Clock Summary" gives each clock's period and frequency (generated clocks
indented under their source) and the "Intra Clock Table" its setup WNS; Fmax = 1000 / (period - WNS) MHz, met
when WNS >= 0. A clock whose WNS cell is blank has no setup paths and so no Fmax (its pulse-width slack is
another check, not a path's).
"""

from __future__ import annotations

import re

from robobench.errors import ParseError
from robobench.parsers.common import Reader, RecordMaker, iso_date, named, number, report_lines, require_complete
from robobench.records import Record
from robobench.taxonomy import VIVADO

HEADER_FIELD = re.compile(r"^\| (?P<key>Tool Version|Date|Device|Design State)\s*: (?P<value>.+?)\s*$")
VERSION = re.compile(r"Vivado v\.(\d+\.\d+(?:\.\d+)?)")
RESOURCE_SECTIONS = (("Slice Logic", "CLB Logic"), ("Memory", "BLOCKRAM"), ("DSP", "ARITHMETIC"),
                     ("IO and GT Specific", "I/O"), ("Clocking", "CLOCK"))
DISTRIBUTION_SECTIONS = ("Slice Logic Distribution", "CLB Logic Distribution")
SITE_ROWS = {"Slice": None, "SLICEL": "Slice", "SLICEM": "Slice", "CLB": None, "CLBL": "CLB", "CLBM": "CLB"}  # parent
LAST_SECTION = "Instantiated Netlists"  # every utilization report ends with it: its absence means a cut file


def _header(lines: list[str]) -> dict[str, str]:
    fields: dict[str, str] = {}
    for line in lines[:20]:
        match = HEADER_FIELD.match(line)
        if match:
            fields[match.group("key")] = match.group("value")
    return fields


SECTION_TITLE = re.compile(r"^[\d.]+\s+(?P<title>\S.*?)\s*$")  # "1. Slice Logic", "1.1 Summary of Registers by Type"
TITLE_RULE = re.compile(r"^-+\s*$")
TABLE_RULE = re.compile(r"^\+[-+]*\s*$")


def _sections(lines: list[str]) -> dict[str, str]:
    """Each numbered section's title and its table's lines: the title over a line of dashes, blank lines, then
    the table from its first +---+ rule to its third (header and rows) or to its second where a blank line or the
    end follows (a header alone). A later section of the same title replaces an earlier one."""
    sections: dict[str, str] = {}
    for at, line in enumerate(lines[:-2]):
        title = SECTION_TITLE.match(line)
        if title is None or not TITLE_RULE.match(lines[at + 1]):
            continue
        start = at + 2
        while start < len(lines) and not lines[start].strip():
            start += 1
        if start == len(lines) or not TABLE_RULE.match(lines[start]):
            continue
        end, rules = start + 1, 1
        while end < len(lines) and lines[end].strip() and rules < 3:
            rules += bool(TABLE_RULE.match(lines[end]))
            end += 1
        if rules >= 2:
            sections[title.group("title")] = "\n".join(lines[start:end])
    return sections


def _rows(table: str) -> list[list[str]]:
    """The data rows of an ASCII table, cells unstripped (indentation is meaning)."""
    rows = []
    for line in table.splitlines():
        if line.startswith("|"):
            rows.append([cell for cell in line.split("|")[1:-1]])
    return rows


def parse_utilization(text: str, path: str) -> list[Record]:
    require_complete(text, path)
    lines = report_lines(text)
    fields = _header(lines)
    if "Device" not in fields:
        raise ParseError(path, 1, "a Vivado report header with '| Device :'", "none")
    version = VERSION.search(fields.get("Tool Version", ""))
    sections = _sections(lines)
    if LAST_SECTION not in sections:
        raise ParseError(path, len(lines), f"the report's last section, {LAST_SECTION!r}", "end of file")
    date = iso_date(fields["Date"]) if "Date" in fields else None
    maker = RecordMaker(path, "vivado", version.group(1) if version else None, fields["Device"], VIVADO, date)
    records: list[Record] = []
    seen: set[str] = set()
    for names in RESOURCE_SECTIONS:
        title = next((name for name in names if name in sections), None)
        if title is None:
            raise ParseError(path, 1, f"a {' or '.join(repr(n) for n in names)} section", "none")
        rows = _rows(sections[title])
        if not rows:
            raise ParseError(path, 1, f"a table in section {title!r}", "none")
        parents: list[tuple[int, str]] = []
        for raw, used_text, available_text in _site_rows(path, title, rows):
            name = raw.strip().rstrip("*").strip()
            indent = len(raw) - len(raw.lstrip())
            while parents and parents[-1][0] >= indent:
                parents.pop()
            parent = parents[-1][1] if parents else None
            parents.append((indent, name))
            if name in seen or not used_text.strip():
                continue
            seen.add(name)
            records.append(_site_count(maker, path, name, used_text, available_text, parent))
    return records + _sites(path, sections, maker)


def _sites(path: str, sections: dict[str, str], maker: RecordMaker) -> list[Record]:
    """The slices (7-series) or CLBs (UltraScale) the placer filled, from the Logic Distribution section that a
    placed report has: the unit a packed count compares in. Only those rows: the others repeat the logic section's
    counts or are not counts ("36(Lost)")."""
    title = next((name for name in DISTRIBUTION_SECTIONS if name in sections), None)
    if title is None:
        return []
    records = []
    for raw, used_text, available_text in _site_rows(path, title, _rows(sections[title])):
        name = raw.strip()
        if name in SITE_ROWS:
            records.append(_site_count(maker, path, name, used_text, available_text, SITE_ROWS[name]))
    return records


def _site_count(maker: RecordMaker, path: str, name: str, used_text: str, available_text: str,
                parent: str | None) -> Record:
    """A site row's record: its Used, and its Available where the row prints one."""
    available = available_text.strip()
    unit = ("DSP48E2" if "UltraScale" in (maker.family or "") else "DSP48E1") if name == "DSPs" else None
    return maker.count(name, number(used_text, path, 1, f"a count for {name!r}"),
                       number(available, path, 1, f"an available count for {name!r}") if available else None,
                       parent=parent, unit=unit)


def _site_rows(path: str, title: str, rows: list[list[str]]) -> list[tuple[str, str, str]]:
    """(Site Type as printed, Used, Available) of a section's table, its header checked and every row as wide."""
    header = [cell.strip() for cell in rows[0]] if rows else []
    if "Site Type" not in header or "Used" not in header or "Available" not in header:
        raise ParseError(path, 1, f"'Site Type | Used | ... | Available' in section {title!r}", repr(header))
    for row in rows[1:]:
        if len(row) != len(header):
            raise ParseError(path, 1, f"{len(header)} columns in section {title!r}", f"{len(row)}")
    at = [header.index(column) for column in ("Site Type", "Used", "Available")]
    return [(row[at[0]], row[at[1]], row[at[2]]) for row in rows[1:]]


CLOCK_ROW = re.compile(r"^\s*(?P<clock>\S+)\s+\{[^}]*\}\s+(?P<period>\d+\.\d+)\s+(?P<frequency>\d+\.\d+)\s*$")
SECTION_RULE = re.compile(r"^-{20,}\s*$")
COLUMN_RULE = re.compile(r"-+")
FLOAT = re.compile(r"^-?\d+\.\d+$")


def _section(lines: list[str], title: str, path: str) -> tuple[int, list[str]] | None:
    """(index of its first line, body) of a timing-summary section: after its boxed ``| Title`` header, up to the
    next box; None when the report has no such section. A section the file ends in was cut: every section of a
    whole report is followed by another (the report ends with its Timing Details)."""
    start = next((i for i, line in enumerate(lines) if line.strip() == f"| {title}"), None)
    if start is None:
        return None
    body = []
    for line in lines[start + 3:]:
        if SECTION_RULE.match(line):
            return start + 3, body
        body.append(line)
    raise ParseError(path, len(lines), f"the end of the {title!r} section (the next section's box)", "end of file")


Row = tuple[int, dict[str, str]]  # (line number, {column: cell})


def _columns(path: str, first: int, body: list[str], title: str) -> tuple[list[str], list[Row]]:
    """(column names, rows) of the one table of a section. Vivado right-aligns every number at the end of its
    column's rule of dashes and leaves a cell blank where the clock has no such path (a clock with only pulse-width
    checks has no WNS): a cell is the token that ends inside its column, never the next one along. Clock names are
    indented under the clock they are generated from; the name is the row's first token."""
    header_at = next((k for k, line in enumerate(body) if line.strip()), None)
    if header_at is None or header_at + 1 >= len(body) or not body[header_at + 1].lstrip().startswith("-"):
        raise ParseError(path, first + (header_at or 0) + 1, f"the {title!r} table's header and rule of dashes",
                         repr(body[header_at].strip()[:40]) if header_at is not None else "none")
    rule = body[header_at + 1]
    ends = [match.end() for match in COLUMN_RULE.finditer(rule)]
    names = body[header_at].split("  ")
    names = [name.strip() for name in names if name.strip()]
    if len(names) != len(ends):
        raise ParseError(path, first + header_at + 1, f"one column name per rule of dashes in {title!r}",
                         f"{len(names)} names for {len(ends)} columns")
    rows = []
    for offset, line in enumerate(body[header_at + 2:], start=header_at + 2):
        if not line.strip():
            continue
        tokens = list(re.finditer(r"\S+", line))
        row = {names[0]: tokens[0].group()}
        for token in tokens[1:]:
            column = next((k for k in range(1, len(ends)) if ends[k - 1] < token.end() <= ends[k]), None)
            if column is None or names[column] in row:
                raise ParseError(path, first + offset + 1, f"values aligned under the columns of {title!r}",
                                 repr(token.group()[:40]))
            row[names[column]] = token.group()
        rows.append((first + offset + 1, row))
    return names, rows


def parse_timing_summary(text: str, path: str) -> list[Record]:
    """Fmax per clock from the setup analysis: 1000 / (period - setup WNS). A clock with no setup paths (its WNS
    cell blank: only pulse-width checks, such as a PLL's input and feedback clocks) has no Fmax; a report whose
    clock table is empty is a valid report of a design without clocks."""
    require_complete(text, path)
    lines = report_lines(text)
    fields = _header(lines)
    version = VERSION.search(fields.get("Tool Version", ""))
    date = iso_date(fields["Date"]) if "Date" in fields else None
    maker = RecordMaker(path, "vivado", version.group(1) if version else None, fields.get("Device"), VIVADO, date)
    summary = _section(lines, "Clock Summary", path)
    if summary is None:
        raise ParseError(path, len(lines), "a '| Clock Summary' section", "end of file")
    clocks = {m.group("clock"): (float(m.group("period")), float(m.group("frequency")))
              for m in map(CLOCK_ROW.match, summary[1]) if m}
    if not clocks:
        return []
    intra = _section(lines, "Intra Clock Table", path)
    if intra is None:
        raise ParseError(path, len(lines), "an '| Intra Clock Table' section after the clocks", "end of file")
    names, rows = _columns(path, *intra, "Intra Clock Table")
    wns_column = next((name for name in names if name.startswith("WNS")), None)
    if wns_column is None:
        raise ParseError(path, intra[0] + 1, "a WNS(ns) column in the 'Intra Clock Table'", repr(names[:3]))
    records = []
    for line, row in rows:
        clock = row[names[0]]
        if clock not in clocks:
            raise ParseError(path, line, "a clock of the 'Clock Summary'", repr(clock[:40]))
        if wns_column not in row:
            continue  # no setup paths: no Fmax, whatever its pulse-width slack
        if not FLOAT.match(row[wns_column]):
            raise ParseError(path, line, f"a WNS in ns for {clock}", repr(row[wns_column][:40]))
        (period, frequency), wns = clocks[clock], float(row[wns_column])
        if period - wns <= 0:
            raise ParseError(path, line, f"a WNS below the period of {clock}", f"{wns}")
        records.append(maker.fmax(clock, clock, 1000.0 / (period - wns), frequency, wns >= 0))
    return records


DESIGN = r"^\|\s*Design\s*:\s*(\S+)"  # the top module, in every report's header
READERS = (
    Reader("Vivado utilization", lambda n, h: "| Tool Version : Vivado" in h and "Utilization Design Information" in h,
           parse_utilization, (".rpt",), named(DESIGN)),
    Reader("Vivado timing summary", lambda n, h: "Tool Version" in h and "report_timing_summary" in h,
           parse_timing_summary, (".rpt",), named(DESIGN)),
)
