# SPDX-License-Identifier: MIT
"""The paper's own data, owned here: its apps, its published resource tables (reports/paper/resource_tables.csv,
Tables 1 to 4 as the paper prints them) and what a reader should know about them. Everything that compares with
the paper asks this module.

:func:`inconsistencies` measures the tables against the parts' rated capacities: which capacity each printed
percentage was computed from, whether it was truncated or rounded, and values one column repeats from another.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping
from functools import cache
from pathlib import Path

import pandas as pd

from robobench.names import PAPER_TABLES
from robobench.project import current
from robobench.schema import PAPER, blank, read_table
from robobench.taxonomy import DIES, PACKAGE_IO, device_key, rated_capacity

PUBLISHED = Path(PAPER_TABLES)  # in the project's own reports directory
APPS = ("follower_1cam", "follower_2cam", "tracker_3cam")  # the paper's three camera robots
# The apps' ULX3S open-flow build with the screen the published and the Diamond builds have (a VGA port): every
# comparison reads it. The default ulx3s target sends the screen as DVI instead, which adds the link's logic and
# its 125 MHz clock, a difference of design that no comparison may show as the tool's.
LIKE_FOR_LIKE_TARGET = "ulx3s_vga"
# The (class, unit) each published row counts, for its part's rated capacity.
PUBLISHED_UNITS = {"RAM16K": ("bram", "DP16KD"), "Logic Slice": ("logic", "SLICE"), "IO Slice": ("io", "PIO"),
                   "Slice LUTs": ("logic", "LUT6"), "Slice Registers": ("ff", "FF"),
                   "BRAM 36K": ("bram", "RAMB36 tile"), "Bonded IOB": ("io", "IOB"), "Memory bits": ("bram", "bit"),
                   "Logic elements": ("logic", "LE"), "IO pins": ("io", "pin")}


def published_path() -> Path:
    return current().own_reports / PUBLISHED


@cache
def _published() -> pd.DataFrame:
    table = read_table(published_path(), PAPER)
    table["percent_text"] = table["percent"]  # as printed: "34.40" keeps its digits
    table["percent"] = pd.to_numeric(table["percent"])
    return table


def published() -> pd.DataFrame:
    """The published tables: one row per table x board x app x resource, with used and percent (a number, and
    percent_text as printed)."""
    return _published().copy()


def _decimals(printed: str) -> int:
    return len(printed.split(".")[1]) if "." in printed else 0


def _truncated(exact: float, decimals: int) -> float:
    return math.floor(exact * 10 ** decimals + 1e-9) / 10 ** decimals


def _rounded(exact: float, decimals: int) -> float:
    return math.floor(exact * 10 ** decimals + 0.5) / 10 ** decimals  # half up, as a person rounds


def _fits(used: float, capacity: float, printed: str) -> tuple[bool, bool]:
    """(truncated fits, rounded fits) for used / capacity against the printed percentage."""
    exact, decimals, value = 100 * used / capacity, _decimals(printed), float(printed)
    return (math.isclose(_truncated(exact, decimals), value, abs_tol=1e-9),
            math.isclose(_rounded(exact, decimals), value, abs_tol=1e-9))


def _capacities(resource: tuple[str, str]) -> dict[str, int]:
    """Every rated die (or die and package, for IO) with a capacity of this class and unit."""
    if resource[0] == "io":
        return {f"{die} {package}": count for (die, package), (unit, count) in PACKAGE_IO.items()
                if unit == resource[1]}
    return {die: capacities[resource] for die, capacities in DIES.items() if resource in capacities}


def _number(value: float) -> str:
    return str(int(value)) if float(value).is_integer() else f"{value:g}"


def inconsistencies(parts: Mapping[str, str]) -> dict[int, list[str]]:
    """Per table, the notes a reader needs: percentages computed against another part's capacity, truncated
    rather than rounded, and one app's value repeating another's. ``parts``: the paper's board name -> the full
    part on that board (its package rates the IO)."""
    table = published()
    notes: dict[int, list[str]] = {}
    for (number, board), rows in table.groupby(["table", "board"], sort=False):
        number = int(number)
        part = parts.get(board)
        die = device_key(part)[0]
        wrong: list[str] = []
        other: dict[str, list[str]] = {}
        truncated, rounded = [], []
        for row in rows.itertuples(index=False):
            resource = PUBLISHED_UNITS.get(row.resource)
            capacity = rated_capacity(part, *resource) if resource and part else None
            if capacity is None or blank(row.percent_text):
                continue
            by_truncation, by_rounding = _fits(row.used, capacity, row.percent_text)
            exact = 100 * row.used / capacity
            if by_truncation and not by_rounding:
                truncated.append(f"{_number(row.used)} / {capacity} = {exact:.2f} %, printed {row.percent_text}")
            elif by_rounding and not by_truncation:
                rounded.append(f"{_number(row.used)} / {capacity} = {exact:.2f} %, printed {row.percent_text}")
            elif not by_rounding and not by_truncation:
                wrong.append(f"{row.resource} {_number(row.used)} ({row.percent_text} %, {exact:.2f} % of "
                             f"{capacity})")
                for name, count in _capacities(resource).items():
                    if name.split()[0] != die and any(_fits(row.used, count, row.percent_text)):
                        other.setdefault(name.split()[0], []).append(
                            f"{_number(row.used)} / {count} = {100 * row.used / count:.2f} %")
        if wrong:
            culprit = max(other, key=lambda name: len(other[name])) if other else None
            said = (f"Table {number}, {board}: {len(wrong)} printed percentages do not fit the {die}'s rated "
                    f"capacities")
            if culprit and len(other[culprit]) == len(wrong):
                said += (f"; they are of the {culprit}'s capacities ({', '.join(dict.fromkeys(other[culprit]))}), "
                         f"a part of another board in the paper")
            notes.setdefault(number, []).append(said + ".")
        if truncated:
            note = (f"Table {number}, {board}: the paper's percentages are truncated, not rounded "
                    f"({'; '.join(truncated[:3])})")
            if rounded:
                note += f", but some are rounded ({'; '.join(rounded[:2])})"
            notes.setdefault(number, []).append(note + ".")
    notes_of_repeats(table, notes)
    return notes


def notes_of_repeats(table: pd.DataFrame, notes: dict[int, list[str]]) -> None:
    """A resource whose value one app repeats from another on one board, where the table's other board tells
    the two apps apart: likely a copy in the paper."""
    for (number, resource), rows in table.groupby(["table", "resource"], sort=False):
        boards = {board: dict(zip(group["app"], group["used"], strict=True))
                  for board, group in rows.groupby("board", sort=False)}
        if len(boards) < 2:
            continue
        for board, used in boards.items():
            for first, second in itertools.pairwise(APPS):
                if used.get(first) is None or used.get(first) != used.get(second):
                    continue
                others = [f"{b} {_number(u[first])} and {_number(u[second])}" for b, u in boards.items()
                          if b != board and u.get(first) != u.get(second)]
                if others:
                    notes.setdefault(int(number), []).append(
                        f"Table {int(number)}, {board}: {second}'s {resource} ({_number(used[second])}) repeats "
                        f"{first}'s, where the {'; '.join(others)} differ: probably copied.")
