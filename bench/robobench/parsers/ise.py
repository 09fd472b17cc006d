# SPDX-License-Identifier: MIT
"""Xilinx ISE map report (``<top>_map.mrp``, ISE 10 to 14.7; Spartan-3/6, Virtex-4 to 6): its Design Summary.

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
