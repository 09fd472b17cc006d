# SPDX-License-Identifier: MIT
"""Which parser reads a file: decided by what the file says, not by its name alone.

Each parser module declares its readers (robobench.parsers.common.Reader: a name, a test of the file's name and
head, the file names it expects, a parser, the top module it names); this module gathers them. :func:`parse_file`
reads a file and returns its records or raises :class:`ParseError` (``unknown report`` when no reader claims it);
:func:`report_files` lists the reports under a directory.
"""

from __future__ import annotations

import contextlib
import re
import warnings
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from robobench.errors import ParseError, RobobenchError
from robobench.parsers import builddir, gowin, icecube2, icetime, ise, lattice, nextpnr, quartus, vivado, yosys
from robobench.parsers.common import Reader, ReportNote, json_top, with_device
from robobench.records import Record
from robobench.taxonomy import device_key, family_of

HEAD = 4000  # characters every sniffer may look at


# The reader modules, each declaring what it reads (parsers/<tool>.py's READERS): a file is the first reader's
# that claims it, and no file of the corpus is claimed by two (tests/bench/test_readers_registry.py).
READER_MODULES = (yosys, nextpnr, lattice, ise, vivado, quartus, gowin, icecube2, icetime)
READERS = [reader for module in READER_MODULES for reader in module.READERS]
# The tools whose reports are read, as the readers name them (Lattice: Diamond and Radiant).
KNOWN_TOOLS = tuple(dict.fromkeys(reader.name.split()[0] for reader in READERS))
REPORT_SUFFIXES = " ".join(dict.fromkeys(suffix for reader in READERS for suffix in reader.suffixes))
REPORT_NAMES = re.compile("(" + "|".join(map(re.escape, REPORT_SUFFIXES.split())) + ")$")


def read_text(path: Path) -> str:
    # Reports are ASCII; a stray Latin-1 byte (a degree sign in a Quartus legend) must not stop the read.
    return path.read_bytes().decode("utf-8", errors="replace")


def head_of(text: str) -> str:
    """What the readers' claims look at: the text's first HEAD characters, without a byte-order mark."""
    return text[:HEAD].lstrip("\ufeff")


def reader_for(name: str, text: str) -> Reader | None:
    head = head_of(text)
    return next((reader for reader in READERS if reader.claims(name, head)), None)


class UnknownReport(ParseError):
    """A file no reader claims: an error when it was named, a file to pass over inside a directory."""


# Files named like reports that are none: what they are, for the message.
NOT_REPORTS = [
    (lambda h: h.startswith("INFO: Preparing "), "fusesoc's console log of a build (its tools' reports are in "
                                                 "the build directory beside it)"),
]


def parse_text(text: str, path: str) -> list[Record]:
    return _parsed(text, path)[0]


def _parsed(text: str, path: str) -> tuple[list[Record], str | None]:
    """The records of a report's text and the top-level module it names (None where it names none)."""
    head = head_of(text)
    known = next((what for test, what in NOT_REPORTS if test(head)), None)
    if known:  # before the readers: such a log quotes a tool's output, which a reader would claim
        raise UnknownReport(path, 1, "a tool's report", known)
    reader = reader_for(Path(path).name, text)
    if reader is None:
        first = next((line.strip() for line in text.splitlines() if line.strip()), "")
        raise UnknownReport(path, 1, f"a known report ({', '.join(KNOWN_TOOLS)})",
                            f"unknown report starting {first[:40]!r}")
    return reader.parse(text, path), reader.top(text)


def parse_file(path: Path) -> list[Record]:
    """The records of one report; its notes (:class:`ReportNote`) are warnings (:func:`noting` collects them)."""
    return _parsed_file(path)[0]


def _parsed_file(path: Path) -> tuple[list[Record], str | None]:
    try:
        text = read_text(path)
    except FileNotFoundError:
        raise RobobenchError(f"{path}: no such file or directory") from None
    except OSError as error:
        raise RobobenchError(f"{path}: cannot be read: {error.strerror or error}") from None
    return _parsed(text, str(path))


@contextlib.contextmanager
def noting(notes: list[str]) -> Iterator[None]:
    """Reports' notes (:class:`ReportNote`) raised inside, appended to ``notes`` instead of warned."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", ReportNote)
        try:
            yield
        finally:
            notes += [str(w.message) for w in caught if issubclass(w.category, ReportNote)]


@dataclass
class Parsed:
    """The records of the reports under some paths, an error line per file that did not parse, notes (files
    passed over, a --device not applied) that are not errors, and the top-level module each report names."""

    records: list[Record] = field(default_factory=list)
    errors: list[str] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    tops: dict[str, str] = field(default_factory=dict)  # report (as its records name it) -> its top module


def _with_part(records: list[Record], part: str, path: Path) -> tuple[list[Record], str | None]:
    """``records`` of one report given the part they were built for, unless the report names a part itself or
    is of another family (then unchanged, and the note that says why)."""
    named = sorted({r.device for r in records if r.device})
    if named:
        if any(device_key(d)[0] != device_key(part)[0] for d in named):
            return records, f"{path}: names its own part {', '.join(named)}; --device {part} not applied"
        return records, None
    families = sorted({r.family for r in records if r.family})
    if families and family_of(part) not in families:
        return records, (f"{path}: a report of the {', '.join(families)} family; --device {part} is "
                         f"{family_of(part)}: not applied")
    return [with_device(r, part) for r in records], None


def parse_paths(paths: Sequence[Path], device: str | None = None) -> Parsed:
    """Every report of ``paths``: files as given (each must be a report), directories searched for files named
    like reports (one that no reader claims, such as fusesoc's own run log, is passed over with a note); a build
    directory found in a walk is read as a run reads it, each figure once (robobench.parsers.builddir)."""
    if device is not None and family_of(device) is None:
        raise RobobenchError(f"--device {device}: not a part robobench knows (for example LFE5U-85F-6BG381C, "
                             f"iCE40HX4K-TQ144, xc7a100tcsg324-1, 10CL080YF484I7G; bench/robobench/taxonomy.py "
                             f"lists the dies)")
    result = Parsed()
    passed_over: list[Path] = []
    for given in paths:
        if not given.exists():
            result.errors.append(f"{given}: no such file or directory")
            continue
        walked = given.is_dir()
        files = report_files([given])
        if walked and not files:
            result.errors.append(f"{given}: no report files in this directory (names ending {REPORT_SUFFIXES})")
        builds = sorted({path.parent for path in files if walked and builddir.is_build_directory(path.parent)})
        for directory in builds:  # each figure once, as a run reads it
            if verdict := builddir.verdict(directory):
                result.notes.append(f"{directory}: does not fit: {verdict}")
                continue
            try:
                with noting(result.notes):
                    found = builddir.read_build_directory(directory)
            except RobobenchError as error:
                result.errors.append(str(error))
                continue
            stat = directory / builddir.STAT_JSON
            if stat.is_file() and (top := json_top(read_text(stat))):
                result.tops[str(directory)] = top
            if device:
                with noting(result.notes):
                    found, note = _with_part(found, device, directory)
                if note:
                    result.notes.append(note)
            result.records += found
        for path in files:
            if walked and path.parent in builds and builddir.handled(path):
                continue
            try:
                with noting(result.notes):
                    found, top = _parsed_file(path)
                if top:
                    result.tops[str(path)] = top
            except UnknownReport as error:
                if walked:
                    passed_over.append(path)
                else:
                    result.errors.append(str(error))
                continue
            except RobobenchError as error:
                result.errors.append(str(error))
                continue
            if device:
                with noting(result.notes):
                    found, note = _with_part(found, device, path)
                if note:
                    result.notes.append(note)
            result.records += found
    if passed_over:
        result.notes.append(f"passed over {len(passed_over)} files that are not reports of a known tool: "
                            + ", ".join(str(p) for p in passed_over[:5]) + (", ..." if len(passed_over) > 5 else ""))
    return result


def report_files(paths: Iterable[Path]) -> list[Path]:
    """The files given, and under each directory given the files that look like reports, sorted."""
    found: list[Path] = []
    for path in paths:
        if path.is_dir():
            found += sorted(p for p in path.rglob("*") if p.is_file() and REPORT_NAMES.search(p.name))
        else:
            found.append(path)
    return found
