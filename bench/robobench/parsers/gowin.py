# SPDX-License-Identifier: MIT
"""GOWIN EDA's place-and-route report (``impl/pnr/<project>.rpt.txt``): its Resource Usage Summary; and its timing
report (``impl/pnr/<project>_tr_content.html``): the Max Frequency Summary.

Rows are ``  Name | used/available  P%``, ``| used`` or, for an unused block, ``| 0%`` (GOWIN EDA 1.9.8); from
1.9.9 the percentage has a column of its own (``| used/available | P%``, ``| used | -``), and a DSP count may be
fractional (``14.75/24``: a 9x9 multiplier takes a quarter of a DSP block). A breakdown row starts with ``--`` and
names the row above it as parent. The logic row's breakdown ``320(297 LUT, 23 ALU, 0 ROM16)`` repeats the total
and is read as its three parts. Part, tool version and date come from the PnR Messages.
"""

from __future__ import annotations

import re

from robobench.errors import ParseError
from robobench.parsers.common import CTIME, Reader, RecordMaker, iso_date, report_lines, require_complete
from robobench.records import Record
from robobench.taxonomy import GOWIN_EDA

TITLE = "PnR Report"  # "<Report Title>: PnR Report"; 1.8: "<Report Title>: Gowin PnR Report"
TITLE_LINE = re.compile(r"<Report Title>:\s*(?:Gowin )?PnR Report")
MESSAGE = re.compile(r"^\s+<(?P<key>[^>]+)>:\s*(?P<value>.*?)\s*$")
SUMMARY = "3. Resource Usage Summary"
CLOCK_SUMMARY = "5. Clock Resource Usage Summary"  # 1.9.9 on; 1.9.8's "Global Clock Usage Summary" is not read
ROW = re.compile(r"^\s+(?P<child>--)?(?P<name>[^|]+?)\s*\|\s*(?P<value>[^|]+?)\s*(?:\|\s*(?P<share>[^|]*?)\s*)?$")
SHARE = re.compile(r"^(?:<?\d+%|-)$")  # the Utilization column, 1.9.9 on ("<1%" for a small share)
# "73/6480  1%"; 1.8 prints a DSP count as macros of blocks: "0/(4*2)   0%"
USED_OF = re.compile(r"^(?P<used>\d+(?:\.\d+)?)/(?:(?P<available>\d+)|\((?P<blocks>\d+)\*(?P<per>\d+)\))"
                     r"(?:\s+<?\d+%)?$")
# the logic row's breakdown, "320(297 LUT, 23 ALU, 0 ROM16)"; 1.8 gives its total too, "46(21 LUTs, 25 ALUs)/4608  1%"
PARTS = re.compile(r"^(?P<total>\d+)\((?P<parts>[^)]*)\)(?:/(?P<available>\d+)(?:\s+<?\d+%)?)?$")
PART = re.compile(r"^(?P<used>\d+) (?P<name>\S+)$")


def _values(value: str, name: str, path: str, line: int) -> tuple[float, float | None]:
    """(used, available) of a row's value: ``73/6480  1%``, ``16``, or ``0%`` for a block the design leaves."""
    if used_of := USED_OF.match(value):
        available = used_of.group("available") or int(used_of.group("blocks")) * int(used_of.group("per"))
        return float(used_of.group("used")), float(available)
    if value.isdigit():
        return float(value), None
    if value == "0%":
        return 0.0, None
    raise ParseError(path, line, f"'used/available  N%', a count or '0%' for {name!r}", repr(value[:40]))


def parse_pnr_report(text: str, path: str) -> list[Record]:
    require_complete(text, path)
    lines = report_lines(text)
    messages = {m.group("key"): m.group("value") for m in map(MESSAGE.match, lines[:30]) if m}
    version = re.match(r"^V(\S+)", messages.get("Tool Version") or messages.get("PnR Version") or "")
    # 1.8 names no part number, only "GW1N, GW1N-4, LQFP144, 6": the device, which is the die
    part = messages.get("Part Number") or (messages.get("Series/Device/Package/Speed") or ",").split(",")[1].strip()
    maker = RecordMaker(path, "gowin", version.group(1) if version else None, part or None,
                        GOWIN_EDA, iso_date(messages["Created Time"], (CTIME,)) if "Created Time" in messages else None)
    # the section's title, after the Table of Contents that names it too (1.8's at the left margin as well)
    start = next((i for i in reversed(range(len(lines))) if lines[i].strip() == SUMMARY), None)
    if start is None:
        raise ParseError(path, len(lines), f"the {SUMMARY!r}", "end of file")
    records = _summary_rows(lines, start, path, maker)
    # From 1.9.9 the PLLs are counted here, no longer in the Resource Usage Summary: a report of 1.9.9 on without
    # it was cut after the resources.
    clocks = next((i for i in reversed(range(len(lines))) if lines[i].strip() == CLOCK_SUMMARY), None)
    if clocks is None and version and _release(version.group(1)) >= (1, 9, 9):
        raise ParseError(path, len(lines), f"the {CLOCK_SUMMARY!r} after the resources (GOWIN EDA 1.9.9 on counts "
                         "its PLLs there)", "end of file")
    return records + (_summary_rows(lines, clocks, path, maker) if clocks is not None else [])


def _release(version: str) -> tuple[int, ...]:
    """``1.9.12.01`` as (1, 9, 12, 1), to compare releases."""
    return tuple(int(part) for part in re.findall(r"\d+", version))


def _summary_rows(lines: list[str], start: int, path: str, maker: RecordMaker) -> list[Record]:
    """The rows of the summary table under a section's title line, up to its closing '=====' rule."""
    records: list[Record] = []
    parent: str | None = None
    rules = 0
    for index in range(start + 1, len(lines)):
        line = lines[index].strip()
        if line.startswith("==="):
            if not records:  # a title with no table under it: the Table of Contents' line of a cut report
                raise ParseError(path, index + 1, f"the rows of the {lines[start].strip()!r} table", "none")
            return records
        if line.startswith("---"):
            rules += 1
            continue
        row = ROW.match(lines[index])
        if rules < 2 or not row or row.group("name") in ("Resources", "Clock Resource"):
            continue
        name, value = row.group("name"), row.group("value")
        if row.group("share") is not None and not SHARE.match(row.group("share")):
            raise ParseError(path, index + 1, f"a utilization 'N%' or '-' for {name!r}", repr(row.group("share")[:40]))
        if parts := PARTS.match(value):  # the logic row's own breakdown: its parts, not the total again
            if parts.group("available"):  # 1.8: the row is the total, the parts its breakdown
                parent = name
                records.append(maker.count(name, float(parts.group("total")), float(parts.group("available"))))
            for part in (p.strip() for p in parts.group("parts").split(",")):
                found = PART.match(part)
                if found is None:
                    raise ParseError(path, index + 1, "'N NAME' parts of the breakdown", repr(part[:40]))
                records.append(maker.count(found.group("name"), float(found.group("used")), parent=parent))
            continue
        used, available = _values(value, name, path, index + 1)
        if row.group("child"):
            records.append(maker.count(name, used, available, parent=parent))
        else:
            parent = name
            records.append(maker.count(name, used, available))
    raise ParseError(path, len(lines), f"the {lines[start].strip()!r} table's closing '=====' rule", "end of file")


TIMING_TITLE = "<title>Timing Analysis Report</title>"
CELL = re.compile(r"<t[dh][^>]*>(.*?)(?=<t[dh][ >]|</tr>)", re.S)  # GOWIN leaves some cells unclosed
FMAX_CELL = re.compile(r"^(?P<mhz>\d+(?:\.\d+)?)\(MHz\)$")


def _html_table(text: str, anchor: str, path: str) -> list[tuple[int, list[str]]]:
    """The rows (header first) of the table after ``<a name="anchor">``, each with the report's line it starts on;
    none when the report has no such table; the report's line of the anchor in the error when the table is not
    closed."""
    at = text.find(f'<a name="{anchor}">')
    if at < 0:
        return []
    end = text.find("</table>", at)
    if end < 0:
        raise ParseError(path, text.count("\n", 0, at) + 1, f"the {anchor} table closed by '</table>'",
                         "end of file")
    return [(text.count("\n", 0, at + row.start()) + 1,
             [re.sub(r"</t[dh]>", "", cell).strip() for cell in CELL.findall(row.group(1) + "</tr>")])
            for row in re.finditer(r"<tr>(.*?)</tr>", text[at:end], re.S)]


def parse_timing_report(text: str, path: str) -> list[Record]:
    """Fmax per clock from GOWIN EDA's timing report (``impl/pnr/<project>_tr_content.html``): its Max Frequency
    Summary gives each clock's constraint and actual Fmax (only clocks with timing paths have a row); a clock is
    met when its setup TNS in the Total Negative Slack Summary is zero."""
    require_complete(text, path)
    messages = {row[0]: row[1] for _, row in _html_table(text, "Message", path) if len(row) >= 2}
    version = re.match(r"^V(\S+)", messages.get("Tool Version") or messages.get("Version", ""))  # 1.9.12 / 1.9.8
    created = messages.get("Created Time")
    maker = RecordMaker(path, "gowin", version.group(1) if version else None, messages.get("Part Number"),
                        GOWIN_EDA, iso_date(created, (CTIME,)) if created else None)
    fmax = _html_table(text, "Max_Frequency_Report", path)
    if not fmax:
        raise ParseError(path, len(report_lines(text)), "a 'Max Frequency Summary' table", "none")
    (header_line, header), *rows = fmax
    if header[:3] == ["NO.", "Clock Name", "Fmax"]:  # 1.8: no constraint column
        rows = [(line, [row[0], row[1], "", *row[2:]]) for line, row in rows]
    elif header[:4] != ["NO.", "Clock Name", "Constraint", "Actual Fmax"]:
        raise ParseError(path, header_line, "'NO. | Clock Name | Constraint | Actual Fmax' columns (1.8: "
                         "'NO. | Clock Name | Fmax')", repr(header[:4]))
    # The summary GOWIN EDA prints after the Fmax table (1.9.8 and 1.9.12): without it the report was cut there,
    # and its clocks would lose their verdicts.
    tns = _html_table(text, "Total_Negative_Slack_Report", path)
    if not tns:
        raise ParseError(path, len(report_lines(text)), "the 'Total Negative Slack Summary' after the Fmax table",
                         "end of file")
    setup_tns = {row[0]: row[2] for _, row in tns[1:] if len(row) >= 3 and row[1] == "Setup"}
    records = []
    for line, row in rows:
        if len(row) < 4:
            raise ParseError(path, line, "a row of four cells: number, clock, constraint, actual Fmax",
                             f"{len(row)} cells")
        clock, constraint, actual = row[1], FMAX_CELL.match(row[2]), FMAX_CELL.match(row[3])
        if actual is None:
            raise ParseError(path, line, f"an 'N(MHz)' Fmax for clock {clock!r}", repr(row[3][:40]))
        tns = setup_tns.get(clock)
        met = float(tns) == 0 if tns and re.match(r"^-?\d+(?:\.\d+)?$", tns) else None
        records.append(maker.fmax(clock, clock, float(actual.group("mhz")),
                                  float(constraint.group("mhz")) if constraint else None, met))
    return records


READERS = (
    Reader("GOWIN EDA place-and-route report", lambda n, h: "Gowin Semiconductor Corporation" in h[:200]
           and bool(TITLE_LINE.search(h)), parse_pnr_report, (".rpt.txt",)),
    Reader("GOWIN EDA timing report", lambda n, h: TIMING_TITLE in h[:400] and "Gowin Semiconductor Corporation" in h,
           parse_timing_report, ("_tr_content.html",)),
)
