# SPDX-License-Identifier: MIT
"""Xilinx ISE reports (ISE 10 to 14.7; Spartan-3/6, Virtex-4 to 6, 7-series): the map report (``<top>_map.mrp``,
its Design Summary), the place-and-route report (``<top>.par``, its Device Utilization Summary), XST's synthesis
report (``<top>.syr``, its Device utilization summary: an estimate before mapping) and the TRCE timing report
(``<top>.twr``): Fmax per PERIOD constraint.

Lines are ``Number of X:  N out of  M  P%`` or ``Number used as X:  N`` (older PAR prints no colon), in groups
under a heading (``Slice Logic Utilization:``); indentation says which total a line breaks down, to any depth. A
name ISE wraps onto the next line ("Number of slice register sites lost" / "to control set restrictions: 7 out of
...") is joined. A design with nothing in a group (an empty top) prints the heading alone: a valid report.
"""

from __future__ import annotations

import re

from robobench.errors import ParseError
from robobench.parsers.common import CTIME, Reader, RecordMaker, iso_date, named, number, report_lines, require_complete
from robobench.records import Record
from robobench.taxonomy import ISE

TITLE = "Xilinx Mapping Report File for Design"
RELEASE = re.compile(r"^Release (?P<version>\d+\.\d+(?:\.\d+)?)\s+Map\b")
FIELD = re.compile(r"^(?P<key>Target Device|Target Package|Target Speed|Mapped Date)\s*:\s*(?P<value>.+?)\s*$")
ITEM = re.compile(r"^(?P<indent>\s*)(?P<name>Number [^:]+?):?\s+(?P<used>[\d,]+)"
                  r"(?:\s+out of\s+(?P<available>[\d,]+)\s+\d+%)?\s*$")
SUMMARY_END = ("Average Fanout of Non-Clock Nets", "Peak Memory Usage", "Table of Contents")


def _summary(lines: list[str], path: str) -> list[tuple[int, str]]:
    """(line number, text) of the Design Summary, wrapped names joined."""
    start = next((i for i, line in enumerate(lines) if line.strip() == "Design Summary"), None)
    if start is None:
        raise ParseError(path, 1, "a 'Design Summary' section", "none")
    body: list[tuple[int, str]] = []
    for index in range(start + 2, len(lines)):
        line = lines[index]
        if line.startswith(SUMMARY_END):
            return body
        if body and re.match(r"^\s+Number [^:]*$", body[-1][1]) and line.strip():
            body[-1] = (body[-1][0], body[-1][1].rstrip() + " " + line.strip())
        else:
            body.append((index + 1, line))
    raise ParseError(path, len(lines), "the end of the Design Summary ('Average Fanout ...')", "end of file")


def _counts(maker: RecordMaker, body: list[tuple[int, str]], path: str) -> list[Record]:
    """A record per ``Number ...`` line of a utilization section, each under the total it is indented under."""
    records: list[Record] = []
    parents: list[tuple[int, str]] = []  # (indent, name) of the totals the next line may break down
    for number_line, line in body:
        if not line.strip():
            parents.clear()  # a blank line ends a group: what follows breaks nothing above it down
            continue
        item = ITEM.match(line)
        if not item:
            continue
        indent, name = len(item.group("indent")), " ".join(item.group("name").split())
        if name in ("Number of errors", "Number of warnings"):
            continue
        while parents and parents[-1][0] >= indent:
            parents.pop()
        used = number(item.group("used"), path, number_line, f"a count for {name!r}")
        available = (number(item.group("available"), path, number_line, "a count")
                     if item.group("available") else None)
        records.append(maker.count(name, used, available, parent=parents[-1][1] if parents else None))
        parents.append((indent, name))
    return records


def parse_map_report(text: str, path: str) -> list[Record]:
    require_complete(text, path)
    lines = report_lines(text)
    release = RELEASE.match(lines[0]) if lines else None
    fields = {m.group("key"): m.group("value") for m in map(FIELD.match, lines[:40]) if m}
    device = fields.get("Target Device")
    if device and "Target Package" in fields:
        device += fields["Target Package"] + (fields.get("Target Speed") or "")  # xc6slx9tqg144-3
    date = iso_date(fields["Mapped Date"], (CTIME,)) if "Mapped Date" in fields else None
    maker = RecordMaker(path, "ise", release.group("version") if release else None, device, ISE, date)
    records = _counts(maker, _summary(lines, path), path)
    if not records:
        raise ParseError(path, 1, "a count in the Design Summary ('Number of ...: N out of M')", "none")
    return records


PAR = re.compile(r"^Release (?P<version>\d+\.\d+(?:\.\d+)?) par\b")
PAR_DEVICE = re.compile(r"is an NCD, version [\d.]+, device (?P<device>\w+), package (?P<package>\w+), "
                        r"speed (?P<speed>-\d+)")
PAR_SUMMARY = ("Device Utilization Summary:", "Design Summary Report:")  # the second on Spartan-3
PAR_END = ("Overall effort level", "Starting Placer", "Starting Router", "Phase 1 ")


def _section(lines: list[str], titles: tuple[str, ...], ends: tuple[str, ...], path: str,
             what: str) -> list[tuple[int, str]]:
    start = next((i for i, line in enumerate(lines) if line.strip() in titles), None)
    if start is None:
        raise ParseError(path, 1, f"a {what} ({titles[0]!r})", "none")
    body = []
    for index in range(start + 1, len(lines)):
        if lines[index].strip().startswith(ends):
            return body
        body.append((index + 1, lines[index]))
    raise ParseError(path, len(lines), f"the end of the {what} ({ends[0]!r} ...)", "end of file")


def parse_par_report(text: str, path: str) -> list[Record]:
    """The counts of PAR's Device Utilization Summary: what the placed design takes."""
    lines = report_lines(text)
    if not any(line.startswith("PAR done!") for line in lines[-40:]):
        raise ParseError(path, len(lines), "PAR's closing 'PAR done!'", "end of file: the report was cut")
    release = PAR.match(lines[0]) if lines else None
    device = next((m for m in map(PAR_DEVICE.search, lines[:40]) if m), None)
    part = f"{device.group('device')}{device.group('package')}{device.group('speed')}" if device else None
    maker = RecordMaker(path, "ise", release.group("version") if release else None, part, ISE)
    records = _counts(maker, _section(lines, PAR_SUMMARY, PAR_END, path, "Device Utilization Summary"), path)
    if not records:
        raise ParseError(path, 1, "a count in the Device Utilization Summary ('Number of ...  N out of M')", "none")
    return records


XST = re.compile(r"^Release (?P<version>\d+\.\d+(?:\.\d+)?) - xst\b")
XST_DEVICE = re.compile(r"^Target Device\s*:\s*(?P<device>[a-z0-9]+)-(?P<speed>\d+)-(?P<package>[a-z0-9]+)\s*$", re.I)
XST_SUMMARY = ("Device utilization summary:",)
XST_END = ("Partition Resource Summary", "Timing Report", "TIMING REPORT")


def parse_xst_report(text: str, path: str) -> list[Record]:
    """XST's Device utilization summary: its estimate of the synthesized design, before map packs it."""
    lines = report_lines(text)
    release = XST.match(lines[0]) if lines else None
    device = next((m for m in map(XST_DEVICE.match, lines[:200]) if m), None)
    part = f"{device.group('device')}{device.group('package')}-{device.group('speed')}" if device else None
    maker = RecordMaker(path, "ise", release.group("version") if release else None, part, ISE)
    records = _counts(maker, _section(lines, XST_SUMMARY, XST_END, path, "Device utilization summary"), path)
    if not records:
        raise ParseError(path, 1, "a count in XST's Device utilization summary", "none")
    return records


TRACE = re.compile(r"^Release (?P<version>\d+\.\d+(?:\.\d+)?) Trace\b")
DEVICE = re.compile(r"^Device,package,speed:\s+(?P<device>\w+),(?P<package>\w+),(?:[A-Z],)?(?P<speed>-\d+)")
CONSTRAINT = re.compile(r'^Timing constraint: (?P<name>\S+) = PERIOD TIMEGRP "(?P<group>[^"]+)"\s+'
                        r"(?:(?P<value>\d+(?:\.\d+)?) (?P<unit>ns|MHz)\b|"
                        r"(?P<base>TS_\S+)(?:\s*(?P<op>[*/])\s*(?P<factor>\d+(?:\.\d+)?))?\s+(?:HIGH|LOW)\b)")
ERRORS = re.compile(r"^\s*\d+ timing errors? detected\. \((?P<setup>\d+) setup errors?")
PATHS = re.compile(r"^\s*(?P<paths>\d+) paths? analyzed,")
MIN_PERIOD = re.compile(r"^\s*Minimum period is\s+(?P<ns>\d+(?:\.\d+)?)ns\.")
SETUP_TABLE = re.compile(r"^Clock to Setup on destination clock (?P<clock>\S+)\s*$")
COMPLETED = re.compile(r"^Analysis completed (?P<date>.+?)\s*$")


def _period_constraints(lines: list[str], path: str) -> list[tuple[str, str, float, float | None, bool | None]]:
    """(name, clock group, constraint MHz, Fmax MHz or None, met) per PERIOD constraint: Fmax from its
    "Minimum period is" (a constraint with no paths has none), met when it has no setup error."""
    found = []
    targets: dict[str, float] = {}  # MHz, by constraint name: what a relative constraint is relative to
    for index, line in enumerate(lines):
        if not line.startswith("Timing constraint:"):
            continue
        joined = line  # TRCE wraps a long constraint over lines, up to its ';'
        for following in lines[index + 1:index + 6]:
            if ";" in joined:
                break
            joined = joined.rstrip() + " " + following.strip()
        constraint = CONSTRAINT.match(" ".join(joined.split()))
        if constraint is None:
            continue  # OFFSET, FROM/TO and other constraints time no clock
        if constraint.group("base"):  # relative to another PERIOD constraint: "TS_sys_clk_pin / 2" halves the period
            base = targets.get(constraint.group("base"))
            if base is None:
                continue
            factor = float(constraint.group("factor") or 1)
            target = base * factor if constraint.group("op") == "/" else base / factor
        else:
            value = float(constraint.group("value"))
            target = 1000.0 / value if constraint.group("unit") == "ns" else value
        targets[constraint.group("name")] = target
        minimum, met, paths = None, None, None
        for following in lines[index + 1:index + 14]:
            if analysed := PATHS.match(following):
                paths = int(analysed.group("paths"))
            if errors := ERRORS.match(following):
                met = errors.group("setup") == "0"
            if period := MIN_PERIOD.match(following):
                minimum = float(period.group("ns"))
            if following.startswith("-" * 20):
                break
        if minimum == 0:
            raise ParseError(path, index + 1, "a minimum period above 0 ns", "0 ns")
        # With no path analysed, the minimum period is a component's switching limit (a BUFG's, a PLL's), which
        # times no logic: no Fmax.
        found.append((constraint.group("name"), constraint.group("group"), target,
                      1000.0 / minimum if minimum and paths != 0 else None, met))
    return found


def _setup_tables(lines: list[str]) -> list[tuple[str, float]]:
    """(clock, worst register-to-register delay in ns) from the Data Sheet's "Clock to Setup on destination
    clock" tables: the same clock's rising-to-rising cell, for a report without PERIOD constraints."""
    found = []
    for index, line in enumerate(lines):
        table = SETUP_TABLE.match(line)
        if not table:
            continue
        for row in lines[index + 1:index + 12]:
            cells = [cell.strip() for cell in row.split("|")]
            if cells[0] == table.group("clock") and len(cells) > 1 and re.match(r"^\d+(?:\.\d+)?$", cells[1]):
                found.append((table.group("clock"), float(cells[1])))
                break
    return found


def parse_trace_report(text: str, path: str) -> list[Record]:
    """Fmax per clock from an ISE TRCE ``.twr``: per PERIOD constraint, 1000 / its "Minimum period" (the
    component switching limit checks that follow are pulse-width checks, never an Fmax); without constraints,
    from the Data Sheet's clock-to-setup delay of each clock to itself, with no constraint to meet."""
    require_complete(text, path)
    lines = report_lines(text)
    trace = TRACE.match(lines[1]) if len(lines) > 1 else None
    completed = next((m for m in map(COMPLETED.match, lines) if m), None)
    if completed is None:
        raise ParseError(path, len(lines), "TRCE's closing 'Analysis completed ...'", "end of file")
    device = next((m for m in map(DEVICE.match, lines[:30]) if m), None)
    part = f"{device.group('device')}{device.group('package')}{device.group('speed')}" if device else None
    maker = RecordMaker(path, "ise", trace.group("version") if trace else None, part, ISE,
                        iso_date(completed.group("date"), (CTIME,)))
    constraints = _period_constraints(lines, path)
    if constraints:
        return [maker.fmax(name, group, fmax, round(target, 3), met)
                for name, group, target, fmax, met in constraints if fmax is not None]
    return [maker.fmax(f"Clock to Setup on destination clock {clock}", clock, 1000.0 / delay, None, None,
                       derived=True) for clock, delay in _setup_tables(lines) if delay > 0]


# ISE's map, place-and-route, XST and TRCE reports.
READERS = (
    Reader("ISE map report", lambda n, h: TITLE in h[:300], parse_map_report, (".mrp",), named(rf"{TITLE} '([^']+)'")),
    Reader("ISE place-and-route report", lambda n, h: bool(PAR.match(h)), parse_par_report, (".par",)),
    Reader("XST synthesis report", lambda n, h: bool(XST.match(h)), parse_xst_report, (".syr",)),
    Reader("ISE timing report", lambda n, h: bool(re.search(r"^Release \d+\.\d+ Trace\b", h[:300], re.M)),
           parse_trace_report, (".twr",)),
)
