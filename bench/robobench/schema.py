# SPDX-License-Identifier: MIT
"""The columns of every CSV table the pipeline writes and reads, with their types, and the one reader of them.

pandas guesses a column's type from its values: a column of yosys versions that are all "0.70" becomes the
number 0.7, and the regression gate then compares "0.70" with "0.7". So nothing here is guessed: versions,
names, commits and dates are text, counts are numbers, flags are True/False, blank is missing. A file that is
not the table it should be (no header, a column missing, a cut last row, a number that is not one) is a
:class:`RobobenchError` naming the file, the line and what was expected.
"""

from __future__ import annotations

import csv
import hashlib
import io
import math
from dataclasses import dataclass, fields
from pathlib import Path

import pandas as pd

from robobench.errors import RobobenchError
from robobench.records import Record

TEXT, NUMBER, FLAG = "text", "number", "flag"


@dataclass(frozen=True)
class Schema:
    what: str  # how an error names the table: "a results table (robobench run)"
    columns: dict[str, str]  # name -> TEXT | NUMBER | FLAG, in the order they are written
    required: tuple[str, ...]  # the columns a file must have to be this table

    @property
    def names(self) -> list[str]:
        return list(self.columns)


_KIND_OF_ANNOTATION = {"float | None": NUMBER, "bool | None": FLAG}
# A record's fields keep the types the Record dataclass declares; the key and the provenance are text.
_RECORD = {f.name: _KIND_OF_ANNOTATION.get(str(f.type), TEXT) for f in fields(Record)}
_KEY = {"design": TEXT, "target": TEXT, "device": TEXT, "family": TEXT, "toolchain": TEXT}
# forced: an import recorded with --force, and what its reports said that the matrix does not (blank otherwise).
_PROVENANCE = {"yosys_backend": TEXT, "seed": TEXT, "git_commit": TEXT, "git_dirty": FLAG, "run_date": TEXT,
               "host": TEXT, "forced": TEXT}

RESULTS = Schema("a results table (robobench run, merge or import)", {**_KEY, **_RECORD, **_PROVENANCE},
                 ("design", "target", "toolchain", "tool", "tool_version", "resource", "native_name", "used",
                  "fmax_mhz", "run_date"))
# What differs between two runs that measured the same thing: the store records a rerun by these alone.
RUN = ("git_commit", "git_dirty", "run_date", "host")
REUSES = Schema("a store's list of runs that measured again what it holds (robobench run)",
                {"design": TEXT, "target": TEXT, "toolchain": TEXT, "same_as": TEXT, "git_commit": TEXT,
                 "git_dirty": FLAG, "run_date": TEXT, "host": TEXT},
                ("design", "target", "toolchain", "same_as", "run_date"))
BUILDS = Schema("a build list (robobench run)",
                {"design": TEXT, "target": TEXT, "toolchain": TEXT, "flow": TEXT, "part": TEXT, "status": TEXT,
                 "reason": TEXT, "seconds": NUMBER, "log": TEXT, "run_date": TEXT, "git_commit": TEXT,
                 "tools": TEXT},
                ("design", "target", "toolchain", "status"))
PAPER = Schema("the published tables (reports/paper/resource_tables.csv)",
                   {"table": NUMBER, "board": TEXT, "device": TEXT, "toolchain": TEXT, "app": TEXT,
                    "resolution": TEXT, "resource": TEXT, "used": NUMBER, "percent": TEXT},
                   ("table", "board", "app", "resource", "used", "percent"))


def blank(value: object) -> bool:
    """Missing, as a table cell: None, NaN or pandas' NA."""
    if value is None or value is pd.NA:
        return True
    return isinstance(value, float) and math.isnan(value)


def cell_text(value: object) -> str:
    """A table cell as text: blank when missing, a whole number without its '.0', other numbers as %g."""
    if blank(value):
        return ""
    if isinstance(value, float):
        return str(int(value)) if value.is_integer() else f"{value:g}"
    return str(value)


def _flag(value: str, path: Path, line: int, column: str) -> bool:
    if value in ("True", "true", "1"):
        return True
    if value in ("False", "false", "0"):
        return False
    raise RobobenchError(f"{path}:{line}: expected True or False in column {column}, found {value[:40]!r}")


def parse_table(text: str, path: Path, schema: Schema) -> pd.DataFrame:
    """The table in ``text`` (a CSV file's content), typed by ``schema``; columns it does not know stay text."""
    if not text.strip():
        raise RobobenchError(f"{path}:1: expected {schema.what} with a header line, found an empty file")
    if not text.endswith("\n"):
        lines = text.count("\n") + 1
        raise RobobenchError(f"{path}:{lines}: expected a complete last row ending in a line break, found a cut "
                             f"row (the file was truncated?)")
    rows = list(csv.reader(io.StringIO(text)))
    header = rows[0]
    missing = [c for c in schema.required if c not in header]
    if missing:
        raise RobobenchError(f"{path}:1: expected {schema.what}: a header with {', '.join(schema.required)}; "
                             f"missing {', '.join(missing)}")
    for number, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise RobobenchError(f"{path}:{number}: expected {len(header)} fields as in the header, "
                                 f"found {len(row)}")
    columns: dict[str, list[object]] = {name: [] for name in header}
    for number, row in enumerate(rows[1:], start=2):
        for name, value in zip(header, row, strict=True):
            kind = schema.columns.get(name, TEXT)
            if value == "":
                columns[name].append(None)
            elif kind == NUMBER:
                try:
                    columns[name].append(float(value))
                except ValueError:
                    raise RobobenchError(f"{path}:{number}: expected a number in column {name}, "
                                         f"found {value[:40]!r}") from None
            elif kind == FLAG:
                columns[name].append(_flag(value, path, number, name))
            else:
                columns[name].append(value)
    table = pd.DataFrame({name: pd.Series(values, dtype=_dtype(schema.columns.get(name, TEXT)))
                          for name, values in columns.items()}, columns=header)
    return table


def _dtype(kind: str) -> str:
    return "float64" if kind == NUMBER else "object"


def read_table(path: Path, schema: Schema) -> pd.DataFrame:
    """``path`` read as ``schema``'s table, or a RobobenchError that names the file and what is wrong."""
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise RobobenchError(f"{path}: no such file; expected {schema.what}") from None
    except (OSError, UnicodeDecodeError) as error:
        raise RobobenchError(f"{path}: cannot read {schema.what}: {error}") from None
    key = (str(path), schema.what, hashlib.sha256(text.encode()).digest())
    if key not in _READ:  # a run reads its results and store more than once; they are parsed once
        if len(_READ) >= 8:
            _READ.pop(next(iter(_READ)))
        _READ[key] = parse_table(text, path, schema)
    return _READ[key].copy()


_READ: dict[tuple[str, str, bytes], pd.DataFrame] = {}  # read_table's tables of this process, by content


def empty(schema: Schema) -> pd.DataFrame:
    return pd.DataFrame({name: pd.Series([], dtype=_dtype(kind)) for name, kind in schema.columns.items()})


def typed(table: pd.DataFrame, schema: Schema) -> pd.DataFrame:
    """``table`` with every column ``schema`` knows in its type (numbers as float, text and flags as objects
    with None for missing): what :func:`read_table` would give for the same table written and read back."""
    frame = table.copy()
    for name, kind in schema.columns.items():
        if name not in frame:
            continue
        if kind == NUMBER:
            frame[name] = pd.to_numeric(frame[name], errors="raise").astype("float64")
        else:
            frame[name] = frame[name].astype("object").where(~frame[name].map(blank), None)
    return frame


def to_csv(table: pd.DataFrame) -> str:
    """The CSV text of a table: missing cells blank, flags True/False, numbers as pandas writes floats."""
    return table.to_csv(index=False, lineterminator="\n")
