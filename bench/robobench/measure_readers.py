# SPDX-License-Identifier: MIT
"""How many of the corpus's hand-read figures the readers get right.

    robobench measure readers [--corpus tests/fixtures/reports]

The corpus's HEADLINES.tsv holds, for each real report (its source in SOURCES.tsv), the figures a person reads
off it: a class's headline (the sum of the class's top-level rows, in one unit: ``logic LUT4 226 83640``), a
clock's Fmax (``fmax CLOCK MHz``), an Fmax that can only be derived from a clock-to-setup table
(``fmax_derived``), a clock the report gives no Fmax for (``nofmax CLOCK``, or every clock with none named),
``refused`` for a file with no figure that can be trusted, and the part (``device DIE``: every record's device
starts with the die the report prints) and the tool's version (``version X``) where the report prints them. Each
figure is scored against what the readers make of its file (:func:`score`). Prints the share read right, per tool
and in all, and writes readers.md of the reports directory.
"""

from __future__ import annotations

import argparse
import csv
import math
import time
from collections import defaultdict
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from robobench.errors import ParseError, RobobenchError
from robobench.fileio import write_atomically
from robobench.parsers.detect import noting, parse_file
from robobench.project import current, shown
from robobench.records import Record
from robobench.taxonomy import CLASSES

HEADLINES = "HEADLINES.tsv"
OUT = Path("readers.md")  # in the reports directory
FMAX_TOLERANCE_MHZ = 0.01  # the reports print three decimals at most
KINDS = ("fmax", "fmax_derived", "nofmax", "refused", "device", "version")  # besides the resource classes


@dataclass(frozen=True)
class Figure:
    """One hand-read figure of one report (a line of HEADLINES.tsv)."""

    file: str  # relative to the corpus
    kind: str  # a resource class (robobench.taxonomy) or one of KINDS
    name: str  # the unit of a class, the clock of an Fmax
    value: float | None
    available: float | None
    line: int  # in HEADLINES.tsv
    read: str | None = None  # the file's own verdict on today's readers, "right" or "wrong" (its test checks it)


def read_headlines(path: Path) -> list[Figure]:
    figures = []
    with path.open(newline="") as handle:
        for number, row in enumerate(csv.DictReader(handle, delimiter="\t"), start=2):
            try:
                figures.append(Figure(row["file"], row["class"], row["unit"], _number(row["used"]),
                                      _number(row["available"]), number, row.get("read") or None))
            except (KeyError, ValueError, TypeError):
                raise RobobenchError(f"{path}:{number}: expected file, class, unit, used, available separated by "
                                     f"tabs (used and available numbers or empty), found {row}") from None
            if row["class"] not in (*CLASSES, *KINDS):
                raise RobobenchError(f"{path}:{number}: expected a class ({', '.join((*CLASSES, *KINDS))}), found "
                                     f"{row['class']!r}")
    return figures


def _number(text: str | None) -> float | None:
    return float(text) if text not in (None, "") else None


def score(figure: Figure, records: list[Record] | None) -> bool:
    """Whether the readers got ``figure`` right; ``records`` is None where the file was refused."""
    if figure.kind == "refused":
        return records is None
    if records is None:
        return False
    if figure.kind == "device":  # every record names the part, starting with the die the report prints
        return bool(records) and all((r.device or "").upper().startswith(figure.name.upper()) for r in records)
    if figure.kind == "version":
        return bool(records) and all(r.tool_version == figure.name for r in records)
    clocks = [r for r in records if r.resource == "fmax_mhz"]
    if figure.kind == "nofmax":
        return not any((r.clock or "") == figure.name or not figure.name for r in clocks)
    if figure.kind in ("fmax", "fmax_derived"):
        derived = figure.kind == "fmax_derived"
        return any((r.clock or "") == figure.name and r.fmax_mhz is not None
                   and abs(r.fmax_mhz - figure.value) <= FMAX_TOLERANCE_MHZ
                   and bool(r.derived) == derived for r in clocks)
    top = [r for r in records if r.resource == figure.kind and r.unit == figure.name and r.parent is None]
    if not top or not math.isclose(sum(r.used or 0.0 for r in top), figure.value):
        return False
    return figure.available is None or any(r.available == figure.available for r in top)


def read_corpus(corpus: Path, files: Sequence[str]) -> dict[str, list[Record] | None]:
    """Each file's records, None for a file the readers refuse."""
    parsed: dict[str, list[Record] | None] = {}
    for name in files:
        try:
            with noting([]):
                parsed[name] = parse_file(corpus / name)
        except ParseError:
            parsed[name] = None
    return parsed


def wrong_figures(corpus: Path) -> tuple[list[Figure], list[Figure]]:
    """Every figure of the corpus, and those the readers get wrong."""
    figures = read_headlines(corpus / HEADLINES)
    parsed = read_corpus(corpus, sorted({f.file for f in figures}))
    return figures, [f for f in figures if not score(f, parsed[f.file])]


def measure(args: argparse.Namespace, reports: Path) -> int:
    corpus = args.corpus or current().root / "tests" / "fixtures" / "reports"
    figures, wrong = wrong_figures(corpus)
    missed = {(f.file, f.line) for f in wrong}
    by_tool: dict[str, list[bool]] = defaultdict(list)
    files: dict[str, list[bool]] = defaultdict(list)
    for figure in figures:
        right = (figure.file, figure.line) not in missed
        by_tool[figure.file.split("/")[0]].append(right)
        files[figure.file].append(right)
    whole = sum(all(marks) for marks in files.values())
    lines = [
        "# The readers on the corpus: hand-read figures read right",
        "",
        f"Measured by `robobench measure readers` on {time.strftime('%Y-%m-%d')}: {len(files)} reports of "
        f"{HEADLINES} ({shown(corpus)}; sources in SOURCES.tsv), {len(figures)} figures.",
        "",
        "| tool | reports | figures | read right | share |",
        "|---|---|---|---|---|",
        *(f"| {tool} | {sum(name.startswith(tool + '/') for name in files)} | {len(marks)} | "
          f"{sum(marks)} | {100 * sum(marks) / len(marks):.1f} % |" for tool, marks in sorted(by_tool.items())),
        f"| all | {len(files)} | {len(figures)} | {len(figures) - len(wrong)} | "
        f"{100 * (len(figures) - len(wrong)) / len(figures):.1f} % |",
        "",
        f"Reports read whole (every figure right): {whole} of {len(files)}.",
        "",
        "## Read wrong",
        "",
        "| report | figure | hand-read |",
        "|---|---|---|",
        *(f"| {f.file} | {f.kind} {f.name} | {'' if f.value is None else f'{f.value:g}'}"
          f"{'' if f.available is None else f' of {f.available:g}'} |" for f in wrong),
        "",
    ]
    write_atomically(reports / OUT, "\n".join(lines))
    print(f"{len(figures) - len(wrong)} of {len(figures)} figures read right "
          f"({100 * (len(figures) - len(wrong)) / len(figures):.1f} %), {whole} of {len(files)} reports whole")
    print(f"wrote {shown(reports / OUT)}")
    return 0
