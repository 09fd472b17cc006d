# SPDX-License-Identifier: MIT
"""The readers as a registry: each parser module declares what it reads (its READERS), detection gathers them,
and on the corpus of real reports every file is claimed by exactly one reader, under a name that reader expects,
and every reader claims some real file."""

from __future__ import annotations

import ast
import csv
from pathlib import Path

import pytest

from repository import REPOSITORY
from robobench.errors import ParseError
from robobench.parsers import detect

CORPUS = REPOSITORY / "tests" / "fixtures" / "reports"
FILES = [CORPUS / row["category"] / row["file"] for row in csv.DictReader(
    (CORPUS / "SOURCES.tsv").open(newline=""), delimiter="\t")]


def claimants(path: Path) -> list[str]:
    head = detect.head_of(detect.read_text(path))
    return [reader.name for reader in detect.READERS if reader.claims(path.name, head)]


CLAIMED = {path: claimants(path) for path in FILES}  # read once for the tests below


def test_every_corpus_file_is_claimed_by_exactly_one_reader() -> None:
    assert {path.relative_to(CORPUS).as_posix(): readers for path, readers in CLAIMED.items()
            if len(readers) != 1} == {}


def test_a_file_is_named_as_the_reader_claiming_it_expects() -> None:
    by_name = {reader.name: reader for reader in detect.READERS}
    misnamed = [path.name for path, readers in CLAIMED.items()
                if not path.name.endswith(by_name[readers[0]].suffixes)]
    assert misnamed == []


def test_every_reader_reads_a_real_report() -> None:
    used = {name for readers in CLAIMED.values() for name in readers}
    assert {reader.name for reader in detect.READERS} - used == set()


def test_every_parser_module_is_gathered() -> None:
    """A parsers/<tool>.py with a parse_ function declares READERS and is one of detection's modules."""
    parsers = REPOSITORY / "bench" / "robobench" / "parsers"
    bodies = {path.stem: ast.parse(path.read_text()).body for path in parsers.glob("*.py")
              if path.stem != "detect"}  # the one that gathers them
    readers = {stem for stem, body in bodies.items()
               if any(isinstance(node, ast.FunctionDef) and node.name.startswith("parse_") for node in body)
               and any(isinstance(node, ast.Assign) and any(getattr(t, "id", "") == "READERS" for t in node.targets)
                       for node in body)}
    gathered = {module.__name__.rsplit(".", 1)[-1] for module in detect.READER_MODULES}
    assert readers == gathered
    assert {"yosys", "nextpnr", "lattice", "vivado", "quartus", "icetime"} <= gathered


def test_a_file_of_figures_nobody_can_trust_is_refused_by_its_reader_saying_why() -> None:
    """Quartus' slack summary names its clocks only inside each check's title and prints no Fmax: its reader
    claims it and refuses it, pointing at the report that has the figures."""
    summary = CORPUS / "quartus" / "quartus18.1_cyclone10lp_10cl025_ov5640_lcd.sta.summary"
    assert claimants(summary) == ["Quartus timing summary"]
    with pytest.raises(ParseError, match=r"\.sta\.summary:2: expected a report with resource or timing figures \("
                                         r"the timing summary prints slacks only: the Fmax is in <revision>\.sta\.rpt"):
        detect.parse_file(summary)
