# SPDX-License-Identifier: MIT
"""Xilinx ISE map report (``<top>_map.mrp``, ISE 10 to 14.7; Spartan-3/6, Virtex-4 to 6): its Design Summary; and
the TRCE timing report (``<top>.twr``): Fmax per PERIOD constraint.

Lines are ``Number of X:  N out of  M  P%`` or ``Number used as X:  N``, in groups under a heading
(``Slice Logic Utilization:``); indentation says which total a line breaks down, to any depth. A name ISE wraps
onto the next line ("Number of slice register sites lost" / "to control set restrictions: 7 out of ...") is
joined. The summary ends at the "Average Fanout" line or the table of contents after it.
"""

from __future__ import annotations

import re

from robobench.errors import ParseError
from robobench.parsers.common import CTIME, RecordMaker, iso_date, number, report_lines, require_complete
from robobench.records import Record
from robobench.taxonomy import ISE

TITLE = "Xilinx Mapping Report File for Design"
RELEASE = re.compile(r"^Release (?P<version>\d+\.\d+(?:\.\d+)?)\s+Map\b")
FIELD = re.compile(r"^(?P<key>Target Device|Target Package|Target Speed|Mapped Date)\s*:\s*(?P<value>.+?)\s*$")
ITEM = re.compile(r"^(?P<indent>\s*)(?P<name>Number [^:]+?):\s+(?P<used>[\d,]+)"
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
    records: list[Record] = []
    parents: list[tuple[int, str]] = []  # (indent, name) of the totals the next line may break down
    for number_line, line in _summary(lines, path):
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
    if not any(r.resource == "logic" and r.parent is None for r in records):
        raise ParseError(path, 1, "a logic count ('Number of Slice LUTs' or '... 4 input LUTs')", "none")
    return records


TRACE = re.compile(r"^Release (?P<version>\d+\.\d+(?:\.\d+)?) Trace\b")
DEVICE = re.compile(r"^Device,package,speed:\s+(?P<device>\w+),(?P<package>\w+),(?:[A-Z],)?(?P<speed>-\d+)")
CONSTRAINT = re.compile(r'^Timing constraint: (?P<name>\S+) = PERIOD TIMEGRP "(?P<group>[^"]+)"\s+'
                        r"(?P<value>\d+(?:\.\d+)?) (?P<unit>ns|MHz)\b")
ERRORS = re.compile(r"^\s*\d+ timing errors? detected\. \((?P<setup>\d+) setup errors?")
MIN_PERIOD = re.compile(r"^\s*Minimum period is\s+(?P<ns>\d+(?:\.\d+)?)ns\.")
SETUP_TABLE = re.compile(r"^Clock to Setup on destination clock (?P<clock>\S+)\s*$")
COMPLETED = re.compile(r"^Analysis completed (?P<date>.+?)\s*$")


def _period_constraints(lines: list[str], path: str) -> list[tuple[str, str, float, float | None, bool | None]]:
    """(name, clock group, constraint MHz, Fmax MHz or None, met) per PERIOD constraint: Fmax from its
    "Minimum period is" (a constraint with no paths has none), met when it has no setup error."""
    found = []
    for index, line in enumerate(lines):
        if not line.startswith("Timing constraint:"):
            continue
        joined = line if ";" in line else line.rstrip() + " " + lines[index + 1].strip()  # wrapped by TRCE
        constraint = CONSTRAINT.match(joined)
        if constraint is None:
            continue  # OFFSET, FROM/TO and other constraints time no clock
        value = float(constraint.group("value"))
        target = 1000.0 / value if constraint.group("unit") == "ns" else value
        minimum, met = None, None
        for following in lines[index + 1:index + 12]:
            if errors := ERRORS.match(following):
                met = errors.group("setup") == "0"
            if period := MIN_PERIOD.match(following):
                minimum = float(period.group("ns"))
            if following.startswith("-" * 20):
                break
        if minimum == 0:
            raise ParseError(path, index + 1, "a minimum period above 0 ns", "0 ns")
        found.append((constraint.group("name"), constraint.group("group"), target,
                      1000.0 / minimum if minimum else None, met))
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
    return [maker.fmax(f"Clock to Setup on destination clock {clock}", clock, 1000.0 / delay, None, None)
            for clock, delay in _setup_tables(lines) if delay > 0]
