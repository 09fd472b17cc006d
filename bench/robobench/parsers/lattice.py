# SPDX-License-Identifier: MIT
"""Lattice Diamond (ECP5) map, place-and-route and timing reports; Radiant map and par reports.

- ``.mrp`` (map): the Design Summary. Breakdown lines are indented under their total (``PFU registers``
  under ``Number of registers``) and say so in ``parent``. Page breaks (``Page N`` ... ``Design Summary
  (cont)`` ``----``) are cut out first, so a table split over two pages reads as one; lines Diamond wraps
  (continued with five spaces) are joined. The summary must run to its ``Number of clocks`` line.
- ``.par``: the "Device utilization summary" (``EBR 1/208 <1% used``); the ``bonded`` line under a PIO
  line is the package's bonded I/O, the PIO line itself counts the die's pad sites.
- ``.twr`` (Diamond TRACE): per ``FREQUENCY NET|PORT`` preference of the setup report, the line
  ``X MHz is the maximum frequency for this preference``: after ``Report:`` the preference is met, after
  ``Warning:`` it is not. A preference wrapped onto the next line is joined.
- Radiant's ``.twr``: the Clock Summary of its setup part (see :func:`parse_radiant_timing`).
"""

from __future__ import annotations

import dataclasses
import re
from collections.abc import Iterator

from robobench.errors import ParseError
from robobench.parsers.common import CTIME, Reader, RecordMaker, iso_date, note, report_lines, require_complete
from robobench.records import Record
from robobench.taxonomy import DIAMOND, LATTICE_PACKAGES, device_key

PAGE = re.compile(r"^\s+Page \d+\s*$")
DASHES = re.compile(r"^-{5,}\s*$")
# "Number of PIO sites used: 152 + 4(JTAG) out of 207 (75%)" (MachXO2/3): the total, of which the JTAG pins
ITEM = re.compile(r"^(?P<indent>\s*)(?P<name>[A-Za-z][^:]*?):\s+(?P<used>\d+)"
                  r"(?:\s*\+\s*(?P<reserved>\d+)\((?P<reserved_for>[A-Z]+)\))?\s+out of\s+(?P<available>\d+)\s+"
                  r"\(\s*<?\s*\d+\s*%\)")
YES_NO = re.compile(r"^\s+(?P<name>EFB used)\s*:\s+(?P<value>Yes|No)\s*$")
# Radiant's "Number of ripple logic: 69 (138 LUT4s)": 69 ripple slices, which are 138 of the LUT4s above.
CHILD_VALUE = re.compile(r"^(?P<indent>\s+)(?P<name>Number (?:used as|of) [^:]+?):\s+(?P<used>\d+)"
                         r"(?:\s+\((?P<as_used>\d+) (?P<as_unit>LUT4)s\))?\s*$")
DSP_TABLE = re.compile(r"^\s*Number Of Mapped DSP Components:\s*$")
# The DSP components Diamond lists are the same hardware as the sites it counts below them: each component names
# its sites' line as parent (a MULT18X18D takes two MULT9 sites), so the DSPs are counted once.
DSP_SITES = {**dict.fromkeys(("MULT18X18D", "MULT9X9D"), "Number of Used DSP MULT Sites"),
             **dict.fromkeys(("ALU54B", "ALU24B"), "Number of Used DSP ALU Sites"),
             **dict.fromkeys(("PRADD18A", "PRADD9A"), "Number of Used DSP PRADD Sites")}
DSP_ROW = re.compile(r"^\s+(?P<name>[A-Z][A-Z0-9]+)\s+(?P<used>\d+)\s*$")
SUMMARY_END = re.compile(r"^\s+Number of [Cc]locks:\s+\d+")
DIAMOND_VERSION = re.compile(r"Diamond(?: \(64-bit\) |_)(\d+(?:\.\d+)+)")  # Diamond 1.x: "Diamond_1.3_Production"
RADIANT_VERSION = re.compile(r"Radiant Software \(64-bit\) (\d+(?:\.\d+)+)")
DIAMOND_TARGET = re.compile(r"^Target Device:\s+(?P<die>LFE5U\w*-\d+F|LCMXO(?:2|3LF|3L|3D)-\d+(?:HC|HE|ZE|C|E)?)"
                            r"(?P<package>[A-Z]+\d+)\s*$")
# The family's own block RAM: "Number of block RAMs" and the par's "EBR" count DP16KD on ECP5, 9-Kbit EBR on
# MachXO2/3 and 4-Kbit RAM4K on Radiant's iCE40.
BLOCK_RAM_UNIT = {"MachXO2": "EBR9K", "MachXO3": "EBR9K", "MachXO": "EBR9K", "CrossLink": "EBR9K", "iCE40": "RAM4K",
                  "ECP2": "EBR18K", "ECP3": "EBR18K", "XP2": "EBR18K"}
MULTIPLIER_UNIT = {"XP2": "MULT18X18B", "ECP2": "MULT18X18B", "ECP3": "MULT18X18C"}  # ECP5's is the taxonomy's
# Any other part the taxonomy knows (its part patterns: ECP2, ECP3, XP2, MachXO, CrossLink), as Diamond prints it
ANY_TARGET = re.compile(r"^Target Device:\s+(?P<part>\S+)\s*$")
# Diamond 1 and 2 print the LUT4 breakdown first, at the total's own indent, and then the total.
TOTAL_LUTS = re.compile(r"^(?P<indent>\s+)(?P<name>Total number of LUT4s):\s+(?P<used>\d+)\s*$")
LUT_BREAKDOWN = ("Number of logic LUT4s", "Number of distributed RAM", "Number of distributed RAM (LUT4s)",
                 "Number of ripple logic", "Number of ripple logic (LUT4s)", "Number of shift registers")
BLOCK_RAM_NAMES = ("Number of block RAMs", "EBR")
FIELD = re.compile(r"^(?P<key>Device|Package|Performance|Device,speed|Target Performance|Mapped on):\s+"
                   r"(?P<value>\S.*?)\s*$")
GRADE = re.compile(r"-oc\s+(Commercial|Industrial|Automotive)")
PAR_LINE = re.compile(r"^(?P<indent>\s+)(?P<name>\S.*?)?\s+(?P<used>\d+)/(?P<available>\d+)\s+<?\d+% "
                      r"(?P<kind>used|bonded)\s*$")
PREFERENCE = re.compile(r'^Preference: FREQUENCY (?P<kind>NET|PORT) "(?P<name>[^"]+)"\s+'
                        r"(?P<constraint>\d+(?:\.\d+)?) MHz(?:\s+PAR_ADJ\s+\d+(?:\.\d+)?)?\s*;")
SCORED = re.compile(r"^\s+(?P<items>\d+) items scored, ")
MAX_FREQUENCY = re.compile(r"^(?P<verdict>Report|Warning):\s+(?P<fmax>\d+(?:\.\d+)?)\s*MHz is the maximum "
                           r"frequency for this preference\.")


def _unpaged(lines: list[str]) -> list[tuple[int, str]]:
    """(line number, text) without page-break blocks, with Diamond's 5-space continuations joined."""
    kept: list[tuple[int, str]] = []
    index = 0
    while index < len(lines):
        if PAGE.match(lines[index]):
            end = next((j for j in range(index + 1, min(index + 10, len(lines))) if DASHES.match(lines[j])), None)
            if end is not None and any("(cont)" in lines[j] for j in range(index, end)):
                index = end + 1
                continue
        line = lines[index]
        if kept and re.match(r"^ {5}\S", line) and kept[-1][1].strip():
            kept[-1] = (kept[-1][0], kept[-1][1].rstrip() + " " + line.strip())
        else:
            kept.append((index + 1, line))
        index += 1
    return kept


def _fields(lines: list[str]) -> dict[str, str]:
    found: dict[str, str] = {}
    for line in lines:
        match = FIELD.match(line)
        if match:
            found.setdefault(match.group("key"), match.group("value"))
    return found


def _lattice_part(die: str, package: str | None, speed: str | None, grade: str | None) -> str:
    """LFE5U-85F-6BG381C, LCMXO2-4000HC-4BG256C: the part number from Diamond's die, package, speed and grade."""
    code = LATTICE_PACKAGES.get(package or "")
    if code is None:
        return f"{die}{package or ''}"
    return f"{die}-{speed or ''}{code}{grade or ''}"


def _unit(name: str | None, family: str | None) -> str | None:
    """The unit of a count where it depends on the family (block RAM, the 18x18 multiplier), else None (the
    taxonomy's)."""
    if name in BLOCK_RAM_NAMES:
        return BLOCK_RAM_UNIT.get(family or "")
    return MULTIPLIER_UNIT.get(family or "") if name == "MULT18" else None


def _version(text: str) -> tuple[str, str | None]:
    radiant = RADIANT_VERSION.search(text)
    if radiant:
        return "radiant", radiant.group(1)
    diamond = DIAMOND_VERSION.search(text)
    return "diamond", diamond.group(1) if diamond else None


def _map_device(lines: list[str], text: str, tool: str) -> str | None:
    fields = _fields(lines[:80])
    if tool == "radiant":
        device, package = fields.get("Device"), fields.get("Package")
        return f"{device}-{package}" if device and package else device
    for line in lines[:80]:
        target = DIAMOND_TARGET.match(line.strip())
        if target:
            grade = GRADE.search(" ".join(lines[:20]))
            return _lattice_part(target.group("die"), target.group("package"),
                              fields.get("Target Performance"), grade.group(1)[0] if grade else None)
        other = ANY_TARGET.match(line.strip())
        if other and device_key(other.group("part"))[0] is not None:
            return other.group("part")
    return None


def parse_map_report(text: str, path: str) -> list[Record]:
    """The Design Summary of a Diamond or Radiant ``.mrp``."""
    require_complete(text, path)
    lines = report_lines(text)
    tool, version = _version(text)
    mapped_on = _fields(lines[:80]).get("Mapped on")
    date = iso_date(mapped_on, ("%m/%d/%y %H:%M:%S", CTIME)) if mapped_on else None
    maker = RecordMaker(path, tool, version, _map_device(lines, text, tool), DIAMOND, date)
    body = _unpaged(lines)
    start = next((k for k, (_, line) in enumerate(body) if line.strip() == "Design Summary"), None)
    if start is None:
        raise ParseError(path, 1, "a 'Design Summary' section", "none")
    records: list[Record] = []
    parent: tuple[int, str] | None = None  # (indent, name) of the last top-level item
    dsp_rules = 0  # the DSP component table sits between two rules of dashes
    for _, line in body[start + 2:]:
        if SUMMARY_END.match(line):
            break
        if DSP_TABLE.match(line):
            dsp_rules = 1
            continue
        if dsp_rules:
            row = DSP_ROW.match(line)
            if row and dsp_rules == 2:
                records.append(maker.count(row.group("name"), float(row.group("used"))))
            elif DASHES.match(line.strip()):
                dsp_rules = dsp_rules + 1 if dsp_rules < 2 else 0
            continue
        yes_no = YES_NO.match(line)
        if yes_no:
            records.append(maker.count(yes_no.group("name"), float(yes_no.group("value") == "Yes"), 1.0))
            continue
        item = ITEM.match(line) or CHILD_VALUE.match(line) or TOTAL_LUTS.match(line)
        if not item:
            continue
        indent, name = len(item.group("indent")), " ".join(item.group("name").split())
        groups = item.groupdict()
        available = float(groups["available"]) if "available" in groups else None
        used, unit = float(item.group("used")), _unit(name, maker.family)
        if groups.get("as_used") and parent is not None:
            records.append(maker.count(name, used, parent=parent[1]))
            records.append(maker.count(f"{name} ({groups['as_unit']}s)", float(groups["as_used"]), parent=parent[1]))
        elif groups.get("reserved"):  # Diamond's percentage counts the reserved pins: so does the total
            reserved = float(groups["reserved"])
            records.append(maker.count(name, used + reserved, available))
            records.append(maker.count(f"{name} ({groups['reserved_for']})", reserved, parent=name))
            parent = (indent, name)
        elif parent is None or indent <= parent[0]:
            parent = (indent, name)
            records.append(maker.count(name, used, available, unit=unit))
        else:
            records.append(maker.count(name, used, available, parent=parent[1], unit=unit))
    else:
        raise ParseError(path, len(lines), "the end of the Design Summary ('Number of clocks')", "end of file")
    if any(r.native_name == "Total number of LUT4s" for r in records):
        records = [dataclasses.replace(r, parent="Total number of LUT4s") if r.native_name in LUT_BREAKDOWN else r
                   for r in records]
    sites = {r.native_name for r in records}
    records = [dataclasses.replace(r, parent=DSP_SITES[r.native_name])
               if r.native_name in DSP_SITES and DSP_SITES[r.native_name] in sites else r for r in records]
    if not any(r.native_name in ("Number of LUT4s", "Total number of LUT4s") for r in records):
        raise ParseError(path, body[start][0], "'Number of LUT4s: N out of M' (or Diamond 1 and 2's 'Total number "
                                               "of LUT4s: N') in the Design Summary", "none")
    return records


def _par_lines(lines: list[str], start: int, path: str) -> Iterator[tuple[int, re.Match[str]]]:
    """The summary's lines: groups split by single blank lines, ended by two or by an unindented line."""
    blank = 0
    for index in range(start, len(lines)):
        line = lines[index]
        match = PAR_LINE.match(line)
        if match:
            blank = 0
            yield index, match
        elif not line.strip():
            blank += 1
            if blank == 2:
                return
        elif not line[0].isspace():
            return
        else:
            raise ParseError(path, index + 1, "'NAME used/available N% used' or a blank line",
                             repr(line.strip()[:40]))
    raise ParseError(path, len(lines), "the end of the utilization summary", "end of file")


def parse_par_report(text: str, path: str) -> list[Record]:
    """The "Device utilization summary" of a Diamond or Radiant ``.par``."""
    require_complete(text, path)
    lines = report_lines(text)
    tool, version = _version(text)
    fields = _fields(lines[:120])
    die, package, speed = fields.get("Device"), fields.get("Package"), fields.get("Performance")
    if tool == "diamond" and die:
        device = _lattice_part(die, package, speed, None)
    else:
        device = f"{die}-{package}" if die and package else die
    title = next((i for i, line in enumerate(lines) if line.startswith("Lattice Place and Route Report")), None)
    date = iso_date(lines[title + 1]) if title is not None and title + 1 < len(lines) else None
    maker = RecordMaker(path, tool, version, device, DIAMOND, date)
    start = next((i for i, line in enumerate(lines) if line.strip() == "Device utilization summary:"), None)
    if start is None:
        raise ParseError(path, 1, "a 'Device utilization summary:' block", "none")
    records: list[Record] = []
    top: tuple[int, Record] | None = None
    for index, match in _par_lines(lines, start + 1, path):
        used, available = float(match.group("used")), float(match.group("available"))
        name, indent = match.group("name"), len(match.group("indent"))
        unit = _unit(name, maker.family)
        if match.group("kind") == "bonded":
            if top is None or name is not None:
                raise ParseError(path, index + 1, "a 'bonded' line under a PIO line", repr(lines[index].strip()))
            records.append(_part_of(top[1], maker.count(f"{top[1].native_name} bonded", used, available)))
        elif name is None:
            raise ParseError(path, index + 1, "a resource name", repr(lines[index].strip()[:40]))
        elif top is None or indent <= top[0]:
            top = (indent, maker.count(name, used, available, unit=unit))
            records.append(top[1])
        else:
            records.append(_part_of(top[1], maker.count(name, used, available, unit=unit)))
    if not records:
        raise ParseError(path, start + 2, "utilization lines", "none")
    # A block the design leaves unused is not in the summary; the Clock Report still counts the PLLs.
    if not any(r.resource == "pll" for r in records):
        plls = next(filter(None, map(PAR_CLOCK_PLL.match, lines[start:])), None)
        if plls:
            records.append(maker.count("PLL", float(plls.group("used")), float(plls.group("available"))))
        elif not lines[-1].rstrip().endswith("All rights reserved."):  # a .par closes with the copyright lines
            note(path, len(lines), "cut before its Clock Report: the summary is read, without the PLL count")
    return records


PAR_CLOCK_PLL = re.compile(r"^\s+PLL\s+:\s+(?P<used>\d+) out of (?P<available>\d+)\b")


def _part_of(top: Record, row: Record) -> Record:
    """An indented row is part of the row above it only where both count in one class and unit: Radiant's LUT
    and REG lines under "SLICE (est.)", and a PIO's "bonded" count against the package's pins, are figures of
    their own."""
    same = (row.resource, row.unit) == (top.resource, top.unit)
    return dataclasses.replace(row, parent=top.native_name if same else None)


def parse_trace_report(text: str, path: str) -> list[Record]:
    """Fmax per FREQUENCY preference from the setup part of a Diamond ``.twr``."""
    require_complete(text, path)
    lines = report_lines(text)
    tool, version = _version(text)
    if tool == "radiant":
        return parse_radiant_timing(text, path)
    setup = next((i for i, line in enumerate(lines) if line.startswith("Lattice TRACE Report - Setup")), None)
    if setup is None:
        raise ParseError(path, 1, "'Lattice TRACE Report - Setup'", "none")
    hold = next((i for i in range(setup + 1, len(lines)) if lines[i].startswith("Lattice TRACE Report - Hold")),
                len(lines))
    fields = _fields(lines)
    die_speed = fields.get("Device,speed", "")
    die, _, speed = die_speed.partition(",")
    device = _lattice_part(die, fields.get("Package"), speed if speed.isdigit() else None, None) if die else None
    date = iso_date(lines[setup + 1]) if setup + 1 < len(lines) else None
    maker = RecordMaker(path, tool, version, device, DIAMOND, date)
    section = lines[setup:hold]
    if not any(line.strip() == "Report Summary" for line in section):
        raise ParseError(path, hold, "the setup report's 'Report Summary'", "end of file")
    records: list[Record] = []
    preference: re.Match[str] | None = None
    for offset, line in enumerate(section):
        if line.startswith("Preference: FREQUENCY"):
            joined = line if ";" in line else line.rstrip() + " " + section[offset + 1].strip()
            preference = PREFERENCE.match(joined)
            if preference is None:
                raise ParseError(path, setup + offset + 1, 'Preference: FREQUENCY NET|PORT "name" X MHz ;',
                                 repr(joined[:60]))
            continue
        scored = SCORED.match(line)
        if scored and preference is not None and int(scored.group("items")) == 0:
            preference = None  # no path analysed: the limit it would report is a pin's pulse width, no Fmax
            continue
        found = MAX_FREQUENCY.match(line)
        if found and preference is not None:
            constraint = float(preference.group("constraint"))
            native = f'FREQUENCY {preference.group("kind")} "{preference.group("name")}"'
            records.append(maker.fmax(native, preference.group("name"), float(found.group("fmax")), constraint,
                                      found.group("verdict") == "Report"))
            preference = None
    return records


RADIANT_SETUP = re.compile(r"^\d+\s+Setup at ")
RADIANT_CLOCK = re.compile(r'^\d+\.\d+\.\d+ Clock "(?P<name>[^"]+)"\s*$')
RADIANT_ROW = re.compile(r"^(?P<first>[^|]*)\|\s*(?P<label>[^|]*?)\s*\|\s*(?P<period>\S+) ns\s*\|\s*"
                         r"(?P<mhz>\d+(?:\.\d+)?) MHz\s*$")


def parse_radiant_timing(text: str, path: str) -> list[Record]:
    """Fmax per clock from a Radiant ``.twr``: in the setup part's Clock Summary, each ``Clock "name"`` table's
    "Target" row is the constraint and its "Actual (all paths)" row the Fmax. A row marked (MPW) is the clock
    pin's minimum pulse width, another check than a path's, so never an Fmax; a clock without an Actual row has
    no paths; a Clock Summary without clocks is a report of none (a design without clock constraints)."""
    require_complete(text, path)
    lines = report_lines(text)
    _, version = _version(text)
    fields = _fields(lines[:40])
    device = f"{fields['Device']}-{fields['Package']}" if "Device" in fields and "Package" in fields else None
    maker = RecordMaker(path, "radiant", version, device, DIAMOND, iso_date(lines[2]) if len(lines) > 2 else None)
    setup = next((i for i, line in enumerate(lines) if RADIANT_SETUP.match(line)), None)
    summary = next((i for i in range(setup or 0, len(lines)) if lines[i].strip().endswith("Clock Summary")), None)
    if setup is None or summary is None:
        raise ParseError(path, len(lines), "the setup part's 'Clock Summary'", "end of file")
    end = next((i for i in range(summary + 1, len(lines)) if lines[i].strip().endswith("Endpoint slacks")), None)
    if end is None:
        raise ParseError(path, len(lines), "the 'Endpoint slacks' after the Clock Summary", "end of file")
    tables: dict[str, dict[str, float]] = {}  # clock -> {row label: MHz}
    clock: str | None = None
    for line in lines[summary:end]:
        named = RADIANT_CLOCK.match(line)
        if named:
            clock = named.group("name")
            tables[clock] = {}
        elif (row := RADIANT_ROW.match(line)) and clock is not None and "(MPW)" not in row.group("first"):
            tables[clock][row.group("label")] = float(row.group("mhz"))
    records = []
    for name, rows in tables.items():
        actual, target = rows.get("Actual (all paths)"), rows.get("Target")
        if actual is not None:
            records.append(maker.fmax(f'Clock "{name}"', name, actual, target, actual >= target if target else None))
    return records


LATTICE_TOP = re.compile(r"^\s*(?:Lattice Mapping Report File for Design Module '([^']+)'|Design(?: name)?:\s+(\S+))",
                         re.M)


def _top(text: str) -> str | None:
    found = LATTICE_TOP.search(text)
    return (found.group(1) or found.group(2)) if found else None


# Diamond's and Radiant's map, place-and-route and timing reports.
READERS = (
    Reader("Lattice map report", lambda n, h: "Lattice Mapping Report File" in h, parse_map_report, (".mrp",), _top),
    Reader("Lattice place-and-route report", lambda n, h: "PAR: Place And Route" in h, parse_par_report, (".par",),
           _top),
    Reader("Lattice timing report", lambda n, h: "Lattice TRACE Report" in h or "Lattice Timing Report" in h,
           parse_trace_report, (".twr",), _top),
)
