# SPDX-License-Identifier: MIT
"""robobench acts on the project it is run in, found as fusesoc finds its configuration: the nearest fusesoc.conf
upward from the current directory, or --project; outside any project a command that needs one says so, and one
that only reads what it is given (parse, env) runs."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from repository import REPOSITORY
from robobench.errors import RobobenchError
from robobench.project import find


def robobench(cwd: Path, *args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "robobench.cli", *args], cwd=cwd, capture_output=True, text=True,
                          timeout=120)


def test_the_project_is_the_nearest_fusesoc_conf_upward(tmp_path: Path) -> None:
    assert find(REPOSITORY / "cores" / "io").root == REPOSITORY
    assert find(REPOSITORY).reports == REPOSITORY / "reports"
    inner = tmp_path / "mine" / "deep" / "down"
    inner.mkdir(parents=True)
    (tmp_path / "mine" / "fusesoc.conf").write_text("")
    found = find(inner, reports=tmp_path / "elsewhere")
    assert found.root == tmp_path / "mine" and found.reports == tmp_path / "elsewhere" and found.separate
    assert found.store == tmp_path / "elsewhere" / "store.csv"
    assert found.baseline == tmp_path / "mine" / "reports" / "baseline", "one without reads the project's"
    assert found.accepted_baseline == tmp_path / "elsewhere" / "baseline", "and writes its own"
    assert find(project=tmp_path / "mine" / "deep").own_library, "a directory without fusesoc.conf is its own library"
    with pytest.raises(RobobenchError, match=r"no fusesoc\.conf in "):
        find(tmp_path)


def test_outside_a_project_a_command_that_needs_one_says_so(tmp_path: Path) -> None:
    said = robobench(tmp_path, "goals")
    assert said.returncode == 2
    assert said.stderr == (f"robobench: no fusesoc.conf in {tmp_path} or any directory above it: run robobench in a "
                           "FuseSoC project (a directory whose fusesoc.conf names its core libraries), or name one "
                           "with --project DIR\n")
    parse = robobench(tmp_path, "parse", str(REPOSITORY / "tests/fixtures/reports/icetime"))
    assert parse.returncode == 0 and parse.stderr == ""


def test_from_a_subdirectory_it_acts_on_the_project(tmp_path: Path) -> None:
    said = robobench(REPOSITORY / "cores" / "io", "goals", "--reports", str(tmp_path))
    assert said.returncode == 2 and said.stderr == f"robobench: {tmp_path / 'results.csv'}: no results table; " \
                                                   "`robobench run` writes it\n", "it reads its own reports directory"
    listed = robobench(REPOSITORY / "cores" / "io", "run", "--list", "--core", "pwm")
    assert listed.returncode == 0 and '"design": "pwm"' in listed.stdout, listed.stderr
    other = robobench(tmp_path, "--project", str(REPOSITORY), "run", "--list", "--core", "pwm")
    assert other.stdout == listed.stdout
