# SPDX-License-Identifier: MIT
"""Quartus II 13 to Prime 24: the fitter summary (``.fit.summary``, or its table in ``.fit.rpt`` and
``.flow.rpt``) and the Timing Analyzer's Fmax summaries (``.sta.rpt``).

Values look like ``2,541 / 24,624 ( 10 % )``, ``352 / 608,256 ( < 1 % )`` or ``1667``; a line indented
under another (``Total combinational functions`` under ``Total logic elements``) names it as parent.
Dates are space padded (``Sun Mar  1 20:46:08 2020``).

Fmax: the ``.sta.rpt`` has one "<corner> Model Fmax Summary" table per timing corner. edalize's Quartus
summary picks the "hottest" corner by comparing temperatures as strings ("85C" > "100C"); here the
temperature is read as a number, and the records come from the slowest corner at the highest temperature.
"""

from __future__ import annotations

import re
from collections.abc import Callable

from robobench.errors import ParseError
from robobench.parsers.common import Reader, RecordMaker, iso_date, named, number, report_lines, require_complete
from robobench.records import Record
from robobench.taxonomy import QUARTUS

KEY_VALUE = re.compile(r"^(?P<indent>\s*)(?P<key>[A-Za-z][^:;]*?)\s+:\s+(?P<value>.*?)\s*$")
TABLE_ROW = re.compile(r"^;(?P<indent>\s*)(?P<key>[^;]*?)\s*;\s*(?P<value>[^;]*?)\s*;\s*$")
USED_OF = re.compile(r"^(?P<used>[\d,]+)\s*/\s*(?P<available>[\d,]+)\s*\(\s*<?\s*\d+\s*%\s*\)$")
# "18.1.1 Build 646", "22.1std.2 Build 922", "21.4.0 Build 67" (Pro): the version in full, edition letters too
# "18.1.0 Build 625", "23.1std.1 Build 993"; Intel's own Pro builds print "24.1.0 Internal Build 111"
VERSION = re.compile(r"^(?P<version>\d+\.\d+(?:\.\d+)?(?:std|pro)?(?:\.\d+)?)\s+(?:Internal\s+)?Build\b")
VERSION_IN_TITLE = re.compile(r"Version (?P<version>\d+\.\d+(?:\.\d+)?(?:std|pro)?(?:\.\d+)?) (?:Internal )?Build\b")
SUMMARY_TITLES = ("; Fitter Summary", "; Flow Summary")
FMAX_TITLE = re.compile(r"^; (?P<corner>(?P<model>Slow|Fast)\b.*?(?:(?P<temperature>-?\d+)C)?) Model Fmax Summary\s*;")
TOC_ENTRY = re.compile(r"^\s*\d+\. (?P<title>.+?)\s*$")
STATUS_DATE = re.compile(r"^Successful - (?P<date>.+)$")


def _summary_pairs(lines: list[str], path: str) -> list[tuple[int, int, str, str]]:
    """(line number, indent, key, value) of the fitter/flow summary, in either layout."""
    title = next((i for i, line in enumerate(lines) if line.startswith(SUMMARY_TITLES)), None)
    pairs = []
    if title is not None:  # a "; Key ; Value ;" table between +---+ rules
        for index in range(title + 2, len(lines)):
            line = lines[index]
            if line.startswith("+"):
                return pairs
            row = TABLE_ROW.match(line)
            if not row:
                raise ParseError(path, index + 1, "'; key ; value ;' or the table's closing rule",
                                 repr(line[:40]))
            pairs.append((index + 1, len(row.group("indent")) - 1, row.group("key"), row.group("value")))
        raise ParseError(path, len(lines), "the summary table's closing rule", "end of file")
    for index, line in enumerate(lines):
        if not line.strip():
            continue
        pair = KEY_VALUE.match(line)
        if not pair:
            raise ParseError(path, index + 1, "'Key : Value'", repr(line[:40]))
        pairs.append((index + 1, len(pair.group("indent")), pair.group("key"), pair.group("value")))
    return pairs


# A fitter summary lists a family's resources in a fixed order and ends with its clocking: the PLLs everywhere, and
# after them the DLLs of a Cyclone V or Arria V and the user flash of a MAX 10, then the ADC of a MAX 10 with one (its
# part's feature letter A or F, as 10M08SA: Intel's MAX 10 overview). A summary without its last line was cut (a
# ``.fit.summary`` has no closing rule to show it).
LAST_LINES = {"Cyclone V": "Total DLLs", "Arria V": "Total DLLs", "MAX 10": "UFM blocks"}
MAX10_WITH_ADC = re.compile(r"^10M\d+[SD][AF]")
PLL_LINE = re.compile(r"\bPLLs?\b")


def _require_summary_end(pairs: list[tuple[int, int, str, str]], fields: dict[str, str], lines: list[str],
                         path: str) -> None:
    keys = [key for _, _, key, _ in pairs]
    if not any(PLL_LINE.search(key) for key in keys):
        raise ParseError(path, len(lines), "the summary's PLL line (every fitter summary counts its PLLs near its "
                         "end: the file was cut)", f"the summary ending at {keys[-1]!r}")
    family = fields["Family"]
    last = "ADC blocks" if family == "MAX 10" and MAX10_WITH_ADC.match(fields["Device"]) else LAST_LINES.get(family)
    if last and last not in keys:
        raise ParseError(path, len(lines), f"the summary's {last!r} line (a {family} summary ends with it: the file "
                         "was cut)", f"the summary ending at {keys[-1]!r}")


def parse_fit_summary(text: str, path: str) -> list[Record]:
    """The fitter summary: ``.fit.summary``, or the summary table of a ``.fit.rpt`` / ``.flow.rpt``."""
    require_complete(text, path)
    lines = report_lines(text)
    _require_listed(lines, path, lambda title: title in ("Fitter Summary", "Flow Summary",
                                                         "Fitter Resource Usage Summary"))
    pairs = _summary_pairs(lines, path)
    fields = {key: value for _, _, key, value in pairs}
    if "Device" not in fields or "Family" not in fields:
        raise ParseError(path, 1, "'Family' and 'Device' in the fitter summary", "none")
    _require_summary_end(pairs, fields, lines, path)
    maker = _summary_maker(path, fields, ("Fitter Status", "Flow Status"), fields["Device"])
    # names, statuses and "Timing Models : Final" are not counts
    records = _summary_counts(pairs, path, maker, fields["Family"],
                              lambda key, value: key in QUARTUS or bool(USED_OF.match(value)))
    records += _ram_blocks(lines, path, maker, records)
    if not any(r.resource == "logic" and r.parent is None for r in records):
        raise ParseError(path, 1, "a logic count ('Total logic elements' or 'Logic utilization')", "none")
    return records


def _summary_maker(path: str, fields: dict[str, str], status_keys: tuple[str, ...], device: str | None) -> RecordMaker:
    """The records' maker for a summary's fields: its version, its status line's date, its family."""
    version_key = next((k for k in fields if k.endswith("Version")), None)
    version = VERSION.match(fields[version_key]) if version_key else None
    date = STATUS_DATE.match(next((fields[k] for k in status_keys if k in fields), ""))
    return RecordMaker(path, "quartus", version.group("version") if version else None, device, QUARTUS,
                       iso_date(date.group("date")) if date else None, family=fields["Family"])


def _summary_counts(pairs: list[tuple[int, int, str, str]], path: str, maker: RecordMaker, family: str,
                    wanted: Callable[[str, str], bool]) -> list[Record]:
    """A record per ``wanted`` (key, value) pair, "N / M ( P % )" or a count, each under the total it is indented
    under; "Total RAM Blocks" in the family's own block."""
    records: list[Record] = []
    top: tuple[int, str] | None = None
    for number_line, indent, key, value in pairs:
        if not wanted(key, value):
            continue
        used_of = USED_OF.match(value)
        if used_of:
            used = number(used_of.group("used"), path, number_line, f"a count for {key!r}")
            available: float | None = number(used_of.group("available"), path, number_line, "a count")
        else:
            used, available = number(value, path, number_line, f"a count for {key!r}"), None
        unit = _ram_block_unit(family) if key == "Total RAM Blocks" else None
        if top is None or indent <= top[0]:
            top = (indent, key)
            records.append(maker.count(key, used, available, unit=unit))
        else:
            records.append(maker.count(key, used, available, parent=top[1], unit=unit))
    return records


# "Total RAM Blocks" counts the family's own block: 10-Kbit M10K on Cyclone V and Arria V, 20-Kbit M20K on the
# Stratix V and on the families after it (Intel's device handbooks); elsewhere it stays a "RAM block".
RAM_BLOCK_OF_FAMILY = {"Cyclone V": "M10K", "Arria V": "M10K", "Arria V GZ": "M20K", "Stratix V": "M20K",
                       "Arria 10": "M20K", "Cyclone 10 GX": "M20K", "Stratix 10": "M20K", "Agilex": "M20K"}


def _ram_block_unit(family: str) -> str | None:
    """The family's own block ("Agilex 7" and the other Agilex families: M20K), or None for a "RAM block"."""
    return RAM_BLOCK_OF_FAMILY.get(family) or ("M20K" if family.startswith("Agilex") else None)


RAM_BLOCK_ROWS = ("M4Ks", "M9Ks", "M10K blocks", "M20K blocks", "M144Ks")


def _ram_blocks(lines: list[str], path: str, maker: RecordMaker, summary: list[Record]) -> list[Record]:
    """The block RAMs in blocks, from a ``.fit.rpt``'s Fitter Resource Usage Summary: the fitter summary counts
    Cyclone IV and 10 LP memory only in bits. Where the summary counts "Total RAM Blocks" too (Cyclone V) they
    are the same blocks, and name it as parent."""
    at = _titled(lines, "Fitter Resource Usage Summary")
    if at is None:
        return []
    total = next((r.native_name for r in summary if r.native_name == "Total RAM Blocks"), None)
    found = []
    for number_line, cells in _table(lines, at, path):
        if len(cells) >= 2 and cells[0] in RAM_BLOCK_ROWS and (used_of := USED_OF.match(cells[1])):
            found.append(maker.count(cells[0], number(used_of.group("used"), path, number_line, "a count"),
                                     number(used_of.group("available"), path, number_line, "a count"), parent=total))
    return found


def _table(lines: list[str], title: int, path: str) -> list[tuple[int, list[str]]]:
    """(line number, cells) of the rows of the ``; ... ;`` table under a title line, its header row included, up
    to the first line that is no part of a table."""
    rows = []
    for index in range(title + 1, len(lines)):
        line = lines[index]
        if not line.startswith(("+", ";")):
            return rows
        if line.startswith(";"):
            rows.append((index + 1, [cell.strip() for cell in line.strip().strip(";").split(";")]))
    if lines and lines[-1].startswith("+") and len(rows) > 1:  # closed by its rule at the end of the file
        return rows
    raise ParseError(path, len(lines), f"the end of the table {lines[title].strip(' ;')!r}", "end of file")


def _require_listed(lines: list[str], path: str, read: Callable[[str], bool]) -> None:
    """A report cut between two tables ends at a line break like a whole one; its Table of Contents still lists
    what it held. Every listed table the reader reads must be there, or the figures read would be partial (an Fmax
    without its setup verdict, a cooler corner's Fmax for the hottest's)."""
    at = next((i for i, line in enumerate(lines) if line.strip(" ;") == "Table of Contents"), None)
    if at is None:
        return
    for line in lines[at + 2:]:
        entry = TOC_ENTRY.match(line)
        if entry is None:
            return
        if read(entry.group("title")) and _titled(lines, entry.group("title")) is None:
            raise ParseError(path, len(lines), f"the table {entry.group('title')!r} its Table of Contents lists",
                             "the end of the file")


def _titled(lines: list[str], title: str) -> int | None:
    return next((i for i, line in enumerate(lines) if line.startswith(";") and line.strip(" ;") == title), None)


def _columns(lines: list[str], title: str, path: str) -> list[dict[str, str]]:
    """The rows of a titled table as {column: cell}; none when the report has no such table."""
    at = _titled(lines, title)
    if at is None:
        return []
    (_, header), *rows = _table(lines, at, path) or [(at + 1, [])]
    return [dict(zip(header, cells, strict=False)) for _, cells in rows]


def _mhz(text: str | None) -> float | None:
    found = re.match(r"^(\d+(?:\.\d+)?) MHz$", text or "")
    return float(found.group(1)) if found else None


TIMING_SUMMARY_TITLE = "Timing Analyzer Summary"


def refuse_timing_summary(text: str, path: str) -> list[Record]:
    """The ``.sta.summary``: slacks per clock and corner, no Fmax (that is in the ``.sta.rpt``), and clocks named
    only inside the check's title: nothing a table could trust as a clock's figure."""
    lines = report_lines(text)
    title = next((i for i, line in enumerate(lines) if line.strip() == TIMING_SUMMARY_TITLE), 0)
    raise ParseError(path, title + 1, "a report with resource or timing figures (the timing summary prints slacks "
                     "only: the Fmax is in <revision>.sta.rpt)", "the Timing Analyzer's slack summary")


def parse_timing_report(text: str, path: str) -> list[Record]:
    """Fmax per clock from the ``.sta.rpt``'s slow corner with the highest temperature (read as a number); its
    constraint is the clock's frequency in the Clocks table (PLL outputs are generated clocks there) and it is met
    when the same corner's setup slack is not negative."""
    require_complete(text, path)
    lines = report_lines(text)
    _require_listed(lines, path, lambda title: title == "Clocks" or title in TIMING_SUMMARY_TITLES
                    or title.endswith(("Model Fmax Summary", "Model Setup Summary")))
    corners = []
    for index, line in enumerate(lines):
        title = FMAX_TITLE.match(line)
        if title and title.group("model") == "Slow":
            rows = []
            for number_line, cells in _table(lines, index, path)[1:]:  # below its header row
                restricted = _mhz(cells[1]) if len(cells) >= 3 else None
                if restricted is None or _mhz(cells[0]) is None:
                    raise ParseError(path, number_line, "'; X MHz ; Y MHz ; clock ;'", repr(";".join(cells)[:40]))
                rows.append((cells[2], restricted))
            temperature = int(title.group("temperature")) if title.group("temperature") else None
            corners.append((temperature, title.group("corner"), rows))
    if not corners:
        raise ParseError(path, 1, "a 'Slow ... Model Fmax Summary' table", "none")
    summary = _timing_summary(lines, path)
    printed = next((value for key, value in summary.items() if key.endswith("Version")), "")  # Quartus II 64-Bit ...
    version = VERSION.match(printed.removeprefix("Version ").strip())
    if version is None:  # before the summary table had it, the report's third line: "Quartus ... Version 13.0.1"
        version = next((m for m in (VERSION_IN_TITLE.search(line) for line in lines[:5]) if m), None)
    _, corner, rows = max(corners, key=lambda c: -1000 if c[0] is None else c[0])
    frequencies = {row.get("Clock Name"): _mhz(row.get("Frequency")) for row in _columns(lines, "Clocks", path)}
    slacks = {row.get("Clock"): row.get("Slack") for row in _columns(lines, f"{corner} Model Setup Summary", path)}
    maker = RecordMaker(path, "quartus", version.group("version") if version else None, summary.get("Device Name"),
                        QUARTUS, family=summary.get("Device Family"))
    records = []
    for clock, fmax in rows:
        slack = slacks.get(clock)
        met = float(slack) >= 0 if slack and re.match(r"^-?\d+(?:\.\d+)?$", slack) else None
        records.append(maker.fmax(f"{corner}: {clock}", clock, fmax, frequencies.get(clock), met))
    return records


TIMING_SUMMARY_TITLES = ("Timing Analyzer Summary", "TimeQuest Timing Analyzer Summary")


def _timing_summary(lines: list[str], path: str) -> dict[str, str]:
    """{key: value} of the report's Timing Analyzer Summary (device, family, version); empty without one."""
    at = next((i for title in TIMING_SUMMARY_TITLES if (i := _titled(lines, title)) is not None), None)
    return {cells[0]: cells[1] for _, cells in (_table(lines, at, path) if at is not None else []) if len(cells) >= 2}


SYNTHESIS_STATUS = "Analysis & Synthesis Status :"
NOT_YET = re.compile(r"^N/A\b")  # "N/A until Partition Merge": counted only after the fitter's merge


def parse_synthesis_summary(text: str, path: str) -> list[Record]:
    """Analysis & Synthesis' ``.map.summary``: its counts before fitting (no device: it names the family only). A
    count it gives as "N/A" is left out; a summary with no count at all is refused, since nothing in it can be
    used."""
    require_complete(text, path)
    lines = report_lines(text)
    pairs = _summary_pairs(lines, path)
    fields = {key: value for _, _, key, value in pairs}
    if "Family" not in fields:
        raise ParseError(path, 1, "'Family' in the Analysis & Synthesis summary", "none")
    if not any(PLL_LINE.search(key) for _, _, key, _ in pairs):
        raise ParseError(path, len(lines), "the summary's PLL line (every synthesis summary counts its PLLs near its "
                         "end: the file was cut)", f"the summary ending at {pairs[-1][2]!r}")
    maker = _summary_maker(path, fields, (SYNTHESIS_STATUS.rstrip(" :"),), None)
    records = _summary_counts(pairs, path, maker, fields["Family"],
                              lambda key, value: key in QUARTUS and not NOT_YET.match(value))
    if not records:
        raise ParseError(path, 1, "a count in the Analysis & Synthesis summary",
                         "'N/A' for every count (they are counted after the fitter's partition merge)")
    return records


# The fitter's summary (also its report and the flow report), Analysis & Synthesis' summary, the timing report.
READERS = (
    Reader("Quartus fitter summary", lambda n, h: h.startswith("Fitter Status :") or h.startswith("Flow report for")
           or h.startswith("Fitter report for"), parse_fit_summary, (".summary", ".rpt"),
           named(r"^;?\s*Top-level Entity Name\s*[:;]\s*([^\s;]+)")),
    Reader("Quartus synthesis summary", lambda n, h: h.startswith(SYNTHESIS_STATUS), parse_synthesis_summary,
           (".summary",), named(r"^Top-level Entity Name\s*:\s*(\S+)")),
    Reader("Quartus timing report", lambda n, h: "Timing Analyzer report for" in h[:200] or
           "TimeQuest Timing Analyzer report for" in h[:200], parse_timing_report, (".rpt",)),
    Reader("Quartus timing summary", lambda n, h: TIMING_SUMMARY_TITLE in h[:200].splitlines()[:3],
           refuse_timing_summary, (".summary",)),
)
