# SPDX-License-Identifier: MIT
"""The readers on the corpus of real reports (tests/fixtures/reports, sources in SOURCES.tsv), against the figures
read off each file by hand (HEADLINES.tsv: a class's headline in one unit, a clock's Fmax, a clock with none, a
file to refuse). The ``read`` column says which of them the readers get right today: a reader that loses one
fails here, and a reader that gains one fails until the column says so, so the share `robobench measure
readers` prints can only be changed on purpose."""

from __future__ import annotations

import csv
from pathlib import Path

import pytest

from repository import REPOSITORY
from robobench.measure_readers import HEADLINES, Figure, read_corpus, read_headlines, score

CORPUS = REPOSITORY / "tests" / "fixtures" / "reports"
FIGURES = read_headlines(CORPUS / HEADLINES)
PARSED = read_corpus(CORPUS, sorted({f.file for f in FIGURES}))


def test_every_figure_names_a_corpus_file_with_its_source() -> None:
    sources = {f"{row['category']}/{row['file']}" for row in csv.DictReader(
        (CORPUS / "SOURCES.tsv").open(newline=""), delimiter="\t")}
    assert {f.file for f in FIGURES} <= sources
    assert all((CORPUS / f.file).is_file() for f in FIGURES)


@pytest.mark.parametrize("figure", FIGURES, ids=lambda f: f"{f.file}:{f.kind}:{f.name}")
def test_a_figure_is_read_as_the_corpus_says(figure: Figure) -> None:
    expected = figure.read
    assert expected in ("right", "wrong"), f"HEADLINES.tsv:{figure.line}: read is right or wrong"
    got = "right" if score(figure, PARSED[figure.file]) else "wrong"
    assert got == expected, (f"HEADLINES.tsv:{figure.line}: {figure.file} {figure.kind} {figure.name} "
                             f"{figure.value}: read {got} (the corpus says {expected})")


def test_the_score_can_tell_right_from_wrong() -> None:
    """A figure one off, a wrong unit, an Fmax off by more than the reports' precision: scored wrong."""
    file = "quartus/quartus18.1_cycloneIVE_ep4ce6_roboarm.fit.summary"
    records = PARSED[file]
    assert score(Figure(file, "logic", "LE", 287, 6272, 0), records)
    assert not score(Figure(file, "logic", "LE", 288, 6272, 0), records)
    assert not score(Figure(file, "logic", "LE", 287, 6273, 0), records)
    assert not score(Figure(file, "logic", "ALM", 287, None, 0), records)
    assert not score(Figure(file, "refused", "", None, None, 0), records)
    timing = "quartus/quartus18.1_cycloneIVE_ep4ce6_roboarm.sta.rpt"
    assert score(Figure(timing, "fmax", "clk", 211.64, None, 0), PARSED[timing])
    assert not score(Figure(timing, "fmax", "clk", 211.66, None, 0), PARSED[timing])
    assert not score(Figure(timing, "nofmax", "clk", None, None, 0), PARSED[timing])


def test_a_bad_headline_line_names_its_line(tmp_path: Path) -> None:
    bad = tmp_path / HEADLINES
    bad.write_text("file\tclass\tunit\tused\tavailable\nx.rpt\tlogic\tLUT4\tmany\t\n")
    with pytest.raises(Exception, match=r"HEADLINES.tsv:2: expected file, class, unit, used, available"):
        read_headlines(bad)


def test_a_headline_of_no_known_class_names_its_line(tmp_path: Path) -> None:
    bad = tmp_path / HEADLINES
    bad.write_text("file\tclass\tunit\tused\tavailable\nx.rpt\tlogic\tLUT4\t3\t\nx.rpt\tlut\tLUT4\t3\t\n")
    with pytest.raises(Exception, match=r"HEADLINES.tsv:3: expected a class \(logic, ff, .*\), found 'lut'"):
        read_headlines(bad)


def test_a_critical_path_with_no_clock_named_is_scored_by_its_empty_name() -> None:
    """icetime names no clock: its figure's clock is empty, and only an Fmax of no clock matches it."""
    file = "icetime/icetime_up5k_picosoc_hardware.rpt"
    assert score(Figure(file, "fmax", "", 14.65, None, 0), PARSED[file])
    assert not score(Figure(file, "fmax", "clk", 14.65, None, 0), PARSED[file])
