# SPDX-License-Identifier: MIT
"""Property tests on the real fixtures: a cut report is refused (the project's ParseError, naming the line) or
gives every record the whole report gives; only a reader that reads a cut log's whole blocks may give fewer, and
then says the log was cut (a note), and never a wrong number. A mutated report gives a ParseError or records, never
any other exception."""

from __future__ import annotations

import os
import warnings
from functools import cache

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from test_parse_fixtures import HEADLINES

from conftest import FIXTURES
from robobench.errors import ParseError
from robobench.parsers.common import ReportNote
from robobench.parsers.detect import parse_text

FILES = [*sorted(HEADLINES), "radiant/radiant2024.1_ice40up5k_lab7_impl_1.twr"]
# More examples for the nightly run: ROBOBENCH_PROPERTY_EXAMPLES=500.
EXAMPLES = settings(max_examples=int(os.environ.get("ROBOBENCH_PROPERTY_EXAMPLES", "12")), deadline=None,
                    derandomize=os.environ.get("ROBOBENCH_PROPERTY_EXAMPLES") is None,
                    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])


def parse_or_none(text: str, path: str):
    try:
        return parse_text(text, path)
    except ParseError:
        return None


def parse_noting(text: str, path: str) -> tuple[list | None, list[str]]:
    """The records (None for a ParseError) and the notes the reader raised."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", ReportNote)
        records = parse_or_none(text, path)
    return records, [str(w.message) for w in caught if issubclass(w.category, ReportNote)]


@cache
def parsed_whole(text: str, path: str):
    """The uncut report's records, once per file rather than once per example (a Vivado report takes 80 ms)."""
    return parse_or_none(text, path) or []


@pytest.mark.parametrize("relative", FILES)
@EXAMPLES
@given(fraction=st.floats(min_value=0.0, max_value=1.0, exclude_max=True), at_line_end=st.booleans())
def test_a_cut_report_never_gives_a_wrong_number(relative: str, fraction: float, at_line_end: bool,
                                                 fixture_text) -> None:
    text, path = fixture_text(relative)
    whole = parsed_whole(text, path)
    end = int(len(text) * fraction)
    if at_line_end:  # a cut between two lines looks like a complete file: the hard case
        end = text.find("\n", end) + 1 or len(text)
    cut, notes = parse_noting(text[:end], path)
    if cut is None:
        return
    known = {(r.native_name, r.clock): r for r in whole}
    for record in cut:
        assert known.get((record.native_name, record.clock)) == record, record
    if len(cut) < len(whole):
        assert any("cut" in note for note in notes), f"{len(cut)} of {len(whole)} records and no word of a cut"


EDIT = st.tuples(st.sampled_from(["replace", "delete_line", "duplicate_line", "insert"]),
                 st.floats(min_value=0.0, max_value=1.0, exclude_max=True),
                 st.text(alphabet=st.characters(min_codepoint=9, max_codepoint=126), min_size=1, max_size=12))


def mutate(text: str, edits: list[tuple[str, float, str]]) -> str:
    for kind, where, garbage in edits:
        lines = text.split("\n")
        line = int(len(lines) * where)
        position = int(len(text) * where)
        if kind == "replace":
            text = text[:position] + garbage + text[position + len(garbage):]
        elif kind == "delete_line":
            text = "\n".join(lines[:line] + lines[line + 1:])
        elif kind == "duplicate_line":
            text = "\n".join(lines[: line + 1] + lines[line:])
        else:
            text = text[:position] + garbage + text[position:]
    return text


@pytest.mark.parametrize("relative", FILES)
@EXAMPLES
@given(edits=st.lists(EDIT, min_size=1, max_size=4))
def test_a_garbled_report_raises_only_parse_errors(relative: str, edits, fixture_text) -> None:
    text, path = fixture_text(relative)
    parse_or_none(mutate(text, edits), path)


READABLE = sorted(path.relative_to(FIXTURES).as_posix() for path in FIXTURES.rglob("*")
                  if path.is_file() and path.suffix not in (".tsv", ".v", ".pcf", ".lpf"))


@pytest.mark.parametrize("relative", READABLE)
def test_a_report_cut_at_a_line_end_is_refused_or_whole(relative: str, fixture_text) -> None:
    """Every reader, every real report, cut at 20 line ends spread over it: a cut that leaves the file looking
    complete is the hard case (a Quartus summary cut in half once gave 1 record of 8, and exit 0)."""
    text, path = fixture_text(relative)
    whole, _ = parse_noting(text, path)
    if whole is None:
        return  # a fixture kept as one the readers refuse
    for step in range(1, 20):
        end = text.find("\n", len(text) * step // 20) + 1 or len(text)
        cut, notes = parse_noting(text[:end], path)
        if cut is None or sorted(map(repr, cut)) == sorted(map(repr, whole)):
            continue
        assert any("cut" in note for note in notes), f"cut at line {text[:end].count(chr(10))}: {len(cut)} of " \
                                                     f"{len(whole)} records, and no word of a cut"
