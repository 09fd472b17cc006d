# SPDX-License-Identifier: MIT
"""Lattice iCEcube2's placer log and its Synplify Pro synthesis log.

The placer log (``sbt/outputs/placer/sbtplacer.log``, also on the console of a flow run): its ``Final Design
Statistics`` and the ``Device Utilization Summary`` after it.

Rows are ``    Number of LUTs      <TAB>:<TAB>986`` and ``    BRAMs        :<TAB>24/32``. The placer prints the
statistics three times (input, after packing, final): only the final ones are read. The summary's rows are the
totals, each with the part's capacity as the report prints it; the statistics that count the same hardware name
their summary row as parent (``Number of RAMs`` and ``Number of ROMs`` are the ``BRAMs``, ``Number of IOs`` and
``Number of GBIOs`` the ``IOs and GBIOs``). The part is the ``--deviceMarketName`` and ``--package`` the placer was
given, the version its ``Release:`` line.

Not read: the placer's "Placement Timing Summary", which is an estimate from placement before routing (the log says
so); the routed design's Fmax is in the timer's report (below). A log cut after the summary, without ``Placement of
design completed successfully``, is read with a note.

The flow's report (``sbt/outputs/<top>_sbt.rpt``, "iCEcube Report"), written after routing: its ``Logic Resource
Utilization``, rows ``Block RAMs:   0   out of   32   0%`` and one ``Total Logic Cells: 1156/7680``, which the
combinational and sequential cells it is made of name as parent. The pins are printed only by direction (input,
output, inout, each out of the package's pins): their sum is the ``Pins`` heading's count, which the three name as
parent. Of its ``Design statistics`` only ``LUTs`` is read (the LUT4s in the logic cells); the others repeat the
utilisation. The part is ``Device`` and ``Package``; the version the header's.

The timer's report (``sbt/outputs/timer/<top>_timing.rpt``, "iCEcube Static Timer"): the routed design's Fmax per
clock from its ``Clock Frequency Summary`` (``Clock: clk_usb | Frequency: 89.49 MHz | Target: 48.01 MHz |``), the
target as the constraint. A clock the timer found no path on prints ``N/A``: it has no Fmax. The part is the header's
``Device, Power Grade: LP8K`` (iCE40LP8K); an UltraPlus is printed by its size alone (``5K``), so its report names
no part (``--device`` gives it).

The packer's log (``sbt/outputs/packer``, or the flow's console): its last ``used logic cells: 1030``, the part its
command line's ``--devicename`` and ``--package``. The router's log prints no resource or timing figure (iterations,
nets, run time): it is refused with where the routed figures are.

The Synplify log (``<implementation>/<project>.srr``): the mapper's last ``Resource Usage Report``, its cells by type
(``SB_LUT4         674 uses``; the constant drivers GND and VCC are no hardware) and its totals, which the cells of
their class and unit name as parent: ``Block Rams : 24 of 32`` the SB_RAM cells, ``Register bits not including
I/Os`` the flip-flops, ``Total  LUTs`` the SB_LUT4. Its part is the ``Mapping to part:`` name (``ice40lp8kcm81``),
its version the ``#Build:`` line's. Its timing report is Synplify's estimate before place and route (it says so):
not read.
"""

from __future__ import annotations

import re

from robobench.errors import ParseError
from robobench.parsers.common import Reader, RecordMaker, note, number, report_lines, require_complete
from robobench.records import Record
from robobench.taxonomy import (
    CONSTANT_DRIVERS,
    ICECUBE2,
    ICECUBE2_REPORT,
    ICECUBE2_TOTALLED_BY,
    OPEN_FLOW,
    SYNPLIFY_ICE40,
    classify,
)

TITLE = "Lattice Semiconductor Corporation  Placer"
STATISTICS = "Final Design Statistics"
SUMMARY = "Device Utilization Summary"
FINISHED = "I2054: Placement of design completed successfully"
ROW = re.compile(r"^\s+(?P<name>[A-Za-z][^:\t]*?)\s*:\s*(?P<value>\S.*?)\s*$")
USED_OF = re.compile(r"^(?P<used>\d+)/(?P<available>\d+)$")
RELEASE = re.compile(r"^Release:\s+(?P<version>\S+)\s*$")
MARKET_NAME = re.compile(r"--deviceMarketName\s+(?P<device>\S+)")
PACKAGE = re.compile(r"--package\s+(?P<package>\S+)")


def _found(lines: list[str], index: int) -> str:
    """What a ParseError says it found at ``index``: the line's start, or the end of the file."""
    return repr(lines[index][:40]) if index < len(lines) else "end of file"


def _part(device: str, package: str | None) -> str:
    """The part as the reports name it: iCE40LP8K-CM81."""
    return f"{device}-{package}" if package else device


def _given_part(command_line: str, name_option: re.Pattern) -> str | None:
    """The part an iCEcube2 tool was given on its command line: the option naming the device, and ``--package``."""
    device, package = name_option.search(command_line), PACKAGE.search(command_line)
    return _part(device.group("device"), package.group("package") if package else None) if device else None


def _last(lines: list[str], is_it) -> int | None:
    """The index of the last line ``is_it`` accepts: a report printed more than once is read at its final print."""
    return next((i for i in range(len(lines) - 1, -1, -1) if is_it(lines[i])), None)


def _rows(lines: list[str], start: int, path: str) -> tuple[list[tuple[int, str, str]], int]:
    """The indented ``name : value`` rows after the heading at ``start``: (line number, name, value), and the index
    of the first line after them."""
    rows = []
    index = start + 1
    while index < len(lines) and (row := ROW.match(lines[index])):
        rows.append((index + 1, row.group("name"), row.group("value")))
        index += 1
    if not rows:
        raise ParseError(path, index + 1, f"'name : value' rows under {lines[start].strip()!r}", _found(lines, index))
    return rows, index


def parse_placer_log(text: str, path: str) -> list[Record]:
    require_complete(text, path)
    lines = report_lines(text)
    head = "\n".join(lines[:40])
    if TITLE not in head:
        raise ParseError(path, 1, repr(TITLE), repr(lines[0][:40]))
    release = next((m.group("version") for m in map(RELEASE.match, lines[:40]) if m), None)
    maker = RecordMaker(path, "icecube2", release, _given_part(head, MARKET_NAME), ICECUBE2, family="iCE40")
    start = _last(lines, lambda line: line.strip() == STATISTICS)
    if start is None:
        raise ParseError(path, len(lines), f"the placer's {STATISTICS!r}", "end of file")
    statistics, after = _rows(lines, start, path)
    if after >= len(lines) or lines[after].strip() != SUMMARY:
        raise ParseError(path, after + 1, f"the {SUMMARY!r} after the {STATISTICS!r}", _found(lines, after))
    summary, _ = _rows(lines, after, path)
    records: list[Record] = []
    totals = set()
    for line, name, value in summary:
        used_of = USED_OF.match(value)
        if used_of is None:
            raise ParseError(path, line, f"'used/available' for {name!r}", repr(value[:40]))
        totals.add(name)
        records.append(maker.count(name, float(used_of.group("used")), float(used_of.group("available"))))
    finished = FINISHED in lines
    for line, name, value in statistics:
        parent = ICECUBE2_TOTALLED_BY.get(name)
        # A log cut inside the summary may have lost the row that totals a statistic: the statistic still names it.
        records.append(maker.count(name, number(value, path, line, f"a count for {name!r}"),
                                   parent=parent if parent in totals or not finished else None))
    if not finished:
        note(path, len(lines), f"cut after its {SUMMARY!r} (no {FINISHED!r}): read to that summary")
    return records


SYNPLIFY_TITLE = re.compile(r"^#Build: Synplify (?:Pro )?(?P<version>\S+), Build")
RESOURCE_USAGE = re.compile(r"^Resource Usage Report for \S+\s*$")
MAPPED_PART = re.compile(r"^Mapping to part:\s+(?P<part>\S+)\s*$")
ICE40_PART = re.compile(r"^ice40(?P<series>[a-z]{2}\d+k)(?P<package>[a-z]+\d+)$", re.I)  # ice40lp8kcm81
CELL = re.compile(r"^(?P<name>[A-Za-z_][\w$]*)\s+(?P<used>\d+) uses?\s*$")
TOTAL = re.compile(r"^(?P<name>Block Rams|Register bits not including I/Os|I/O Register bits|Total  LUTs)\s*:\s*"
                   r"(?P<used>\d+)(?: of (?P<available>\d+))?(?: \(\d+%\))?\s*$")
SYNPLIFY_END = "Mapper successful!"


def parse_synplify_srr(text: str, path: str) -> list[Record]:
    require_complete(text, path)
    lines = report_lines(text)
    title = SYNPLIFY_TITLE.match(lines[0])
    if title is None:
        raise ParseError(path, 1, "'#Build: Synplify ... , Build'", repr(lines[0][:40]))
    start = _last(lines, RESOURCE_USAGE.match)
    if start is None:
        raise ParseError(path, len(lines), "the mapper's 'Resource Usage Report for <top>'", "end of file")
    part = MAPPED_PART.match(lines[start + 1]) if start + 1 < len(lines) else None
    if part is None:
        raise ParseError(path, start + 2, "'Mapping to part: <part>'", _found(lines, start + 1))
    ice40 = ICE40_PART.match(part.group("part"))
    device = f"iCE40{ice40.group('series').upper()}-{ice40.group('package').upper()}" if ice40 else None
    maker = RecordMaker(path, "synplify", title.group("version"), device, {**OPEN_FLOW, **SYNPLIFY_ICE40},
                        family="iCE40" if ice40 else None)
    cells: list[tuple[str, float]] = []
    totals: list[Record] = []
    for index in range(start + 2, len(lines)):
        line = lines[index]
        if line.strip() == SYNPLIFY_END:
            break
        if cell := CELL.match(line):
            if cell.group("name") not in CONSTANT_DRIVERS:
                cells.append((cell.group("name"), float(cell.group("used"))))
        elif total := TOTAL.match(line):
            available = total.group("available")
            totals.append(maker.count(total.group("name"), float(total.group("used")),
                                      float(available) if available else None))
    else:
        raise ParseError(path, len(lines), f"the mapper's closing {SYNPLIFY_END!r}", "end of file")
    if not cells:
        raise ParseError(path, start + 4, "'<cell>  N uses' rows of the Cell usage", "none")
    # A cell counts toward the total of its own class and unit (SB_RAM2048x2 and Block Rams are both RAM4K).
    total_of = {(record.resource, record.unit): record.native_name for record in totals}
    return totals + [maker.count(name, used, parent=total_of.get(classify(name, maker.table))) for name, used in cells]


REPORT_TITLE = "* iCEcube Report"
HEADER_VERSION = re.compile(r"^[*#] Version:\s+(?P<version>\S+)\s*$")
DEVICE_INFO = re.compile(r"^\s+(?P<key>Device|Package):\s+(?P<value>\S+)\s*$")
UTILIZATION = "Logic Resource Utilization:"
OUT_OF = re.compile(r"^\s+(?P<name>[A-Za-z][^:]*?):\s*(?:(?P<used>\d+)\s+out of\s+(?P<available>\d+)\b.*"
                    r"|(?P<total>\d+)/(?P<total_available>\d+))?\s*$")
LUTS = re.compile(r"^\s+LUTs:\s+(?P<used>\d+)\s*$")
PIN_TOTAL = "Pins"
LOGIC_CELLS = "Total Logic Cells"


def _header_version(lines: list[str]) -> str | None:
    return next((m.group("version") for m in map(HEADER_VERSION.match, lines[:20]) if m), None)


def parse_flow_report(text: str, path: str) -> list[Record]:
    require_complete(text, path)
    lines = report_lines(text)
    if REPORT_TITLE not in lines[:6]:
        raise ParseError(path, 1, repr(REPORT_TITLE), repr(lines[0][:40]))
    info = {m.group("key"): m.group("value") for m in map(DEVICE_INFO.match, lines) if m}
    if "Device" not in info:
        raise ParseError(path, len(lines), "'Device Info:' with its 'Device:' line", "end of file")
    maker = RecordMaker(path, "icecube2", _header_version(lines), _part(info["Device"], info.get("Package")),
                        ICECUBE2_REPORT, family="iCE40")
    start = next((i for i, line in enumerate(lines) if line.strip() == UTILIZATION), None)
    if start is None:
        raise ParseError(path, len(lines), repr(UTILIZATION), "end of file")
    records: list[Record] = []
    pins: list[tuple[str, float, float]] = []  # (name, used, available) by direction
    totals: set[str] = set()
    index = start + 2  # past the heading's underline
    while index < len(lines) and (row := OUT_OF.match(lines[index])):
        name = row.group("name")
        if row.group("total"):
            totals.add(name)
            records.append(maker.count(name, float(row.group("total")), float(row.group("total_available"))))
        elif row.group("used"):
            used, available = float(row.group("used")), float(row.group("available"))
            if name.endswith(" Pins"):
                pins.append((name, used, available))
            else:  # the combinational and sequential cells are the total's parts
                parent = LOGIC_CELLS if name.endswith(" Logic Cells") and LOGIC_CELLS in totals else None
                records.append(maker.count(name, used, available, parent=parent))
        index += 1
    # The section ends at a blank line before the next heading: a file cut inside it is not read as complete.
    if index + 1 >= len(lines) or lines[index].strip() or not lines[index + 1].strip():
        raise ParseError(path, index + 1, f"the end of the {UTILIZATION!r} rows and the next section",
                         _found(lines, index))
    if not records:
        raise ParseError(path, start + 3, f"'name: N out of M' rows under {UTILIZATION!r}", _found(lines, start + 2))
    if pins:
        packages = {available for _, _, available in pins}
        records.append(maker.count(PIN_TOTAL, sum(used for _, used, _ in pins),
                                   packages.pop() if len(packages) == 1 else None))
        records += [maker.count(name, used, available, parent=PIN_TOTAL) for name, used, available in pins]
    luts = next((m for m in map(LUTS.match, lines[:start]) if m), None)
    if luts:
        records.append(maker.count("LUTs", float(luts.group("used"))))
    return records


TIMER_TITLE = "# iCEcube Static Timer"
# "LP8K, -T" names the part (iCE40LP8K); an UltraPlus is printed by its size alone ("5K, -T"), which names none.
POWER_GRADE = re.compile(r"^Device, Power Grade:\s+(?P<die>(?:LP|HX|LM|UL|UP)\d+K?),")
FREQUENCY_SUMMARY = "1::Clock Frequency Summary"
FREQUENCY_SUMMARY_END = "End of Clock Frequency Summary"
NUMBER_OF_CLOCKS = re.compile(r"^Number of clocks:\s+(?P<count>\d+)\s*$")
CLOCK = re.compile(r"^Clock:\s+(?P<name>\S.*?)\s+\|\s+(?:Frequency:\s+(?P<fmax>\d+(?:\.\d+)?) MHz|N/A)\s+\|"
                   r"\s+Target:\s+(?P<target>\d+(?:\.\d+)?) MHz(?:\s+\|)?\s*$")


def parse_timing_report(text: str, path: str) -> list[Record]:
    require_complete(text, path)
    lines = report_lines(text)
    if TIMER_TITLE not in lines[:6]:
        raise ParseError(path, 1, repr(TIMER_TITLE), repr(lines[0][:40]))
    grade = next((m for m in map(POWER_GRADE.match, lines[:40]) if m), None)
    maker = RecordMaker(path, "icecube2", _header_version(lines), f"iCE40{grade.group('die')}" if grade else None,
                        ICECUBE2_REPORT, family="iCE40")
    # The table of contents names the summary too (indented by a tab): the section's heading is the other line.
    start = next((i for i, line in enumerate(lines) if line.strip() == FREQUENCY_SUMMARY and not line.startswith("\t")),
                 None)
    if start is None:
        raise ParseError(path, len(lines), f"the {FREQUENCY_SUMMARY!r} section", "end of file")
    at = start + 2
    count = NUMBER_OF_CLOCKS.match(lines[at]) if at < len(lines) else None
    if count is None:
        raise ParseError(path, at + 1, "'Number of clocks: N'", _found(lines, at))
    clocks = []
    for index in range(at + 1, at + 1 + int(count.group("count"))):
        clock = CLOCK.match(lines[index]) if index < len(lines) else None
        if clock is None:
            raise ParseError(path, index + 1, "'Clock: <name> | Frequency: F MHz | Target: T MHz |' (or N/A)",
                             _found(lines, index))
        clocks.append(clock)
    after = at + 1 + len(clocks)  # a blank line, the rule, then the section's end
    if not any(lines[i].strip() == FREQUENCY_SUMMARY_END for i in range(after, min(after + 3, len(lines)))):
        raise ParseError(path, after + 1, repr(FREQUENCY_SUMMARY_END), _found(lines, after))
    records = []
    for clock in clocks:
        if clock.group("fmax") is None:
            continue  # no timing path on this clock: no Fmax
        fmax, target = float(clock.group("fmax")), float(clock.group("target"))
        records.append(maker.fmax(clock.group("name"), clock.group("name"), fmax, target, fmax >= target))
    return records


PACKER_TITLE = "Lattice Semiconductor Corporation  Packer"
USED_CELLS = re.compile(r"^used logic cells:\s+(?P<used>\d+)\s*$")
DEVICE_NAME = re.compile(r"--devicename\s+(?P<device>\S+)")
PACKED = "Packer succeeded"
ROUTER_TITLE = "Lattice Semiconductor Corporation  Router"


def parse_packer_log(text: str, path: str) -> list[Record]:
    require_complete(text, path)
    lines = report_lines(text)
    title = next((i for i, line in enumerate(lines[:40]) if line.strip() == PACKER_TITLE), None)
    if title is None:
        raise ParseError(path, 1, repr(PACKER_TITLE), repr(lines[0][:40]))
    used = _last(lines, USED_CELLS.match)
    if used is None:
        raise ParseError(path, len(lines), "the packer's 'used logic cells: N'", "end of file")
    commands = [line for line in lines[:used] if "--devicename" in line]
    release = next((m.group("version") for m in map(RELEASE.match, lines[title:used]) if m), None)
    maker = RecordMaker(path, "icecube2", release, _given_part(commands[-1], DEVICE_NAME) if commands else None,
                        ICECUBE2_REPORT, family="iCE40")
    if PACKED not in (line.strip() for line in lines[used:]):
        note(path, len(lines), f"no {PACKED!r} after its last count: read to that count")
    return [maker.count("used logic cells", float(USED_CELLS.match(lines[used]).group("used")))]


def refuse_router_log(text: str, path: str) -> list[Record]:
    lines = report_lines(text)
    title = next((i for i, line in enumerate(lines) if line.strip() == ROUTER_TITLE), 0)
    raise ParseError(path, title + 1, "a report with resource or timing figures (iCEcube2's router log prints "
                     "none: the routed design's are in sbt/outputs/<top>_sbt.rpt and timer/<top>_timing.rpt)",
                     "the router's log")


# iCEcube2's placer, flow report, timer, packer and router, and the Synplify Pro it ships.
READERS = (
    Reader("iCEcube2 placer log", lambda n, h: TITLE in h, parse_placer_log, (".log",)),
    Reader("iCEcube2 flow report", lambda n, h: REPORT_TITLE in h[:300], parse_flow_report, (".rpt",)),
    Reader("iCEcube2 timing report", lambda n, h: TIMER_TITLE in h[:300], parse_timing_report, (".rpt",)),
    Reader("iCEcube2 packer log", lambda n, h: PACKER_TITLE in h, parse_packer_log, (".log",)),
    Reader("iCEcube2 router log", lambda n, h: ROUTER_TITLE in h, refuse_router_log, (".log",)),
    Reader("Synplify log", lambda n, h: bool(SYNPLIFY_TITLE.match(h)), parse_synplify_srr, (".srr",)),
)
