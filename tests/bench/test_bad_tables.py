# SPDX-License-Identifier: MIT
"""A store or results table that is not one (other columns, a cut last row, an empty file, a count that is not a
number) stops `tables`, `report`, `goals`, `regress` and `merge` with one line naming the file, the line and what
is wrong, exit 2, and every output they would have written left as it was."""

from __future__ import annotations

import csv
import io
from pathlib import Path

import pytest

from repository import REPOSITORY
from robobench.cli import main

COMMITTED = (REPOSITORY / "reports" / "results.csv").read_text()
LINES = COMMITTED.splitlines(keepends=True)


def with_a_word_for_a_count() -> tuple[str, int]:
    """The committed table with the first count in column used replaced by a word, and that line's number."""
    used = LINES[0].rstrip("\n").split(",").index("used")
    for number, line in enumerate(LINES[1:], start=2):
        fields = next(csv.reader([line]))
        if fields[used]:
            fields[used] = "many"
            changed = io.StringIO()
            csv.writer(changed, lineterminator="\n").writerow(fields)
            return "".join(LINES[: number - 1]) + changed.getvalue() + "".join(LINES[number:]), number
    raise AssertionError("the committed results have no count")


WORD_FOR_A_COUNT, WORD_LINE = with_a_word_for_a_count()
BROKEN = {  # what the file holds -> (line, what the message says)
    "other columns": ("design,x\nd,1\n", 1, "a header with design, target, toolchain"),
    "a cut last row": (COMMITTED[:-20], len(LINES), "a complete last row ending in a line break"),
    "an empty file": ("", 1, "a header line, found an empty file"),
    "a count that is not a number": (WORD_FOR_A_COUNT, WORD_LINE, "a number in column used, found 'many'"),
}
OLD = "what an earlier run wrote\n"


def commands(bad: Path, out: Path) -> dict[str, tuple[list[str], Path]]:
    """Each command with the broken file in its input, and one output it must leave untouched."""
    return {
        "tables": (["tables", "--store", str(bad), "--reports", str(out)], out / "tables" / "table1.md"),
        "report": (["report", "--results", str(bad), "--reports", str(out)], out / "report.html"),
        "goals": (["goals", "--results", str(bad), "--reports", str(out)], out / "goals.md"),
        "regress": (["regress", "--results", str(bad), "--update-baseline", "--baseline", str(out)],
                    out / "results.csv"),
        "merge": (["merge", str(bad), "--reports", str(out), "--store", str(out / "store.csv")], out / "results.md"),
        "run": (["run", "--core", "pwm", "--reports", str(out), "--store", str(bad)], out / "results.md"),
    }


@pytest.mark.parametrize("command", list(commands(Path(), Path())))
@pytest.mark.parametrize("kind", list(BROKEN))
def test_a_broken_table_is_one_clear_error(command: str, kind: str, tmp_path: Path, capsys) -> None:
    text, line, what = BROKEN[kind]
    bad = tmp_path / "broken.csv"
    bad.write_text(text)
    out = tmp_path / "out"
    out.mkdir()
    arguments, output = commands(bad, out)[command]
    output.parent.mkdir(exist_ok=True)
    output.write_text(OLD)
    assert main(arguments) == 2
    said = capsys.readouterr().err
    assert said.startswith(f"robobench: {bad}:{line}: expected ") and what in said and said.count("\n") == 1, said
    assert output.read_text() == OLD, "the old output is left in place"
