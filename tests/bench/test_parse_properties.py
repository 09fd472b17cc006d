# SPDX-License-Identifier: MIT
"""Property tests on the real fixtures: a cut or mutated report gives the project's ParseError or, for a
cut, only records that the whole report also gives (never a wrong number); never any other exception."""

from __future__ import annotations

import os
from functools import cache

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from test_parse_fixtures import HEADLINES

from robobench.errors import ParseError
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
    cut = parse_or_none(text[:end], path)
    if cut is None:
        return
    known = {(r.native_name, r.clock): r for r in whole}
    for record in cut:
        assert known.get((record.native_name, record.clock)) == record, record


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
