# SPDX-License-Identifier: MIT
"""Helpers every text parser shares: lines, numbers, completeness, and building records."""

from __future__ import annotations

import contextlib
import dataclasses
import datetime
import json
import re
import threading
import warnings
from collections.abc import Callable, Iterator

from robobench.errors import ParseError
from robobench.records import Record
from robobench.taxonomy import ClassUnit, capacity, classify, family_of


class ReportNote(UserWarning):
    """What a reader of a report that did parse should know (a log cut after its last figure, a capacity the
    report prints that the rated part disagrees with): raised as a warning, so parsers stay functions of their
    text; :func:`robobench.parsers.detect.parse_paths` collects them as notes."""


_HEARD = threading.local()  # per thread: the lists that hearing() gives notes to


def note(path: str, line: int | None, text: str) -> None:
    message = f"{path}:{line}: {text}" if line else f"{path}: {text}"
    for notes in getattr(_HEARD, "lists", []):
        notes.append(message)
    warnings.warn(ReportNote(message), stacklevel=2)


@contextlib.contextmanager
def hearing(notes: list[str]) -> Iterator[None]:
    """Each note this thread raises inside is also appended to ``notes`` (and still warned). Unlike
    warnings.catch_warnings, it is safe with builds read in parallel threads."""
    _HEARD.lists = [*getattr(_HEARD, "lists", []), notes]
    try:
        yield
    finally:
        _HEARD.lists = [heard for heard in _HEARD.lists if heard is not notes]


NUMBER = re.compile(r"^\d{1,3}(?:,\d{3})+$|^\d+$|^\d*\.\d+$")


def report_lines(text: str) -> list[str]:
    """The report's lines without line ends (CRLF and LF alike); the end of file is not a line."""
    lines = text.replace("\r\n", "\n").replace("\r", "\n").split("\n")
    return lines[:-1] if lines and lines[-1] == "" else lines


def require_complete(text: str, path: str) -> None:
    """A report is written whole: a last line without its line break means the file was cut."""
    if not text.strip():
        raise ParseError(path, 1, "a report", "an empty file")
    if not text.endswith(("\n", "\r")):
        lines = report_lines(text)
        raise ParseError(path, len(lines), "a complete file ending in a line break",
                         f"a cut-off last line {lines[-1][-40:]!r}")


def load_json(text: str, path: str, what: str) -> object:
    """The JSON value of a report, or the ParseError that names the line where it stops being JSON."""
    try:
        return json.loads(text)
    except json.JSONDecodeError as error:
        lines = text.splitlines() or [""]
        found = lines[min(error.lineno, len(lines)) - 1].strip()[:40] or "end of file"
        raise ParseError(path, error.lineno, f"{what} ({error.msg})", repr(found)) from None


def number(text: str, path: str, line: int, what: str) -> float:
    """A count as tools print it: ``2,541``, ``1681``, ``0.5``."""
    value = text.strip()
    if not NUMBER.match(value):
        raise ParseError(path, line, what, repr(value[:40]))
    return float(value.replace(",", ""))


CTIME = "%a %b %d %H:%M:%S %Y"  # "Sun Mar  1 20:46:08 2020" once the padding is collapsed


def iso_date(printed: str, formats: tuple[str, ...] = (CTIME,)) -> str:
    """ISO 8601 of a date as a tool printed it (space-padded days included), or the text if no format fits."""
    collapsed = " ".join(printed.split())
    for layout in formats:
        try:
            return datetime.datetime.strptime(collapsed, layout).isoformat()
        except ValueError:
            continue
    return collapsed


class RecordMaker:
    """Builds the records of one report: provenance once, capacity and class per line."""

    def __init__(self, path: str, tool: str, tool_version: str | None, device: str | None,
                 table: dict[str, ClassUnit], date: str | None = None, family: str | None = None,
                 part_given: bool = False) -> None:
        """``part_given``: ``device`` is the part the caller built for, not one the report names (nextpnr's and
        yosys' reports name none), so its rated capacity comes first (see :func:`taxonomy.capacity`)."""
        self.path, self.tool, self.tool_version, self.device = path, tool, tool_version, device
        self.table, self.date, self.prefer = table, date, "rated" if part_given else "tool"
        self.family = family_of(device) or family

    def count(self, native_name: str, used: float, tool_available: float | None = None,
              parent: str | None = None, unit: str | None = None) -> Record:
        resource, default_unit = classify(native_name, self.table)
        unit = unit or default_unit
        available, percent, source, rated = capacity(self.device, resource, unit, used, tool_available, self.prefer)
        _note_disagreement(self.path, native_name, tool_available, rated, self.device,
                           "the report's" if self.prefer == "tool" else "the part's rated")
        return Record(file=self.path, tool=self.tool, tool_version=self.tool_version, device=self.device,
                      family=self.family, resource=resource, native_name=native_name, unit=unit, used=used,
                      available=available, percent=percent, capacity_source=source, parent=parent,
                      date=self.date)

    def fmax(self, native_name: str, clock: str, fmax_mhz: float, constraint_mhz: float | None,
             met: bool | None, derived: bool = False) -> Record:
        return Record(file=self.path, tool=self.tool, tool_version=self.tool_version, device=self.device,
                      family=self.family, resource="fmax_mhz", native_name=native_name, unit="MHz",
                      clock=clock, fmax_mhz=round(fmax_mhz, 3), constraint_mhz=constraint_mhz, met=met,
                      date=self.date, derived=True if derived else None)


def _note_disagreement(path: str, native_name: str, printed: float | None, rated: int | None, part: str | None,
                       used: str) -> None:
    if printed is not None and rated is not None and printed != rated:
        note(path, None, f"{native_name}: the report prints {printed:g} available, the {part} is rated {rated}: "
                      f"{used} is used")


def with_device(record: Record, part: str) -> Record:
    """A record of a report that names no part (yosys, nextpnr, icetime), given the part it was built for."""
    if record.device is not None:
        return record
    family = family_of(part) or record.family
    if record.used is None:
        return dataclasses.replace(record, device=part, family=family)
    tool_available = record.available if record.capacity_source == "tool" else None
    available, percent, source, rated = capacity(part, record.resource, record.unit or "", record.used,
                                                 tool_available, prefer="rated")
    _note_disagreement(record.file, record.native_name, tool_available, rated, part, "the part's rated")
    return dataclasses.replace(record, device=part, family=family, available=available, percent=percent,
                               capacity_source=source)


@dataclasses.dataclass(frozen=True)
class Reader:
    """What a reader reads: its name (the tool's first), how it recognises a file from its name and head (the
    first characters; robobench.parsers.detect.HEAD), the file names it expects (for a directory's listing), its
    parser, and the top-level module the report says it is of. Each parser module declares its own READERS."""

    name: str
    claims: Callable[[str, str], bool]  # (file name, head of the text) -> is it mine?
    parse: Callable[[str, str], list[Record]]
    suffixes: tuple[str, ...]
    top: Callable[[str], str | None] = lambda _text: None


def json_with(key: str) -> Callable[[str, str], bool]:
    """A JSON file whose head has this key."""
    return lambda name, head: head.lstrip().startswith("{") and f'"{key}"' in head


def named(pattern: str) -> Callable[[str], str | None]:
    """The top module as the report names it in the line ``pattern`` matches (its first group; the last such line,
    as yosys names the top again after each hierarchy pass)."""
    compiled = re.compile(pattern, re.M)
    return lambda text: (found[-1] if (found := compiled.findall(text)) else None)


def json_top(text: str) -> str | None:
    """The one module of a flattened netlist or stat JSON (yosys' ``\\top``), None where there are several."""
    try:
        modules = json.loads(text).get("modules")
    except (ValueError, AttributeError):
        return None
    return next(iter(modules)).lstrip("\\") if isinstance(modules, dict) and len(modules) == 1 else None
