# SPDX-License-Identifier: MIT
"""robobench takes its cores, build/ and reports/ from the checkout it is installed from; run from elsewhere, a
command that acts on that checkout says so in one line, and one that only reads what it is given does not."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from robobench.cores import REPOSITORY


def robobench(cwd: Path, *args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "robobench.cli", *args], cwd=cwd, capture_output=True, text=True,
                          timeout=120)


def test_outside_the_checkout_a_command_names_the_checkout_it_acts_on(tmp_path: Path) -> None:
    said = robobench(tmp_path, "goals", "--results", str(tmp_path / "missing.csv"))
    assert said.stderr.splitlines()[0] == (f"robobench: acting on the checkout {REPOSITORY} (where it is installed "
                                           f"from), not on {tmp_path}")


def test_inside_the_checkout_and_for_parse_nothing_is_said(tmp_path: Path) -> None:
    inside = robobench(REPOSITORY / "cores", "goals", "--results", str(tmp_path / "missing.csv"))
    assert "acting on the checkout" not in inside.stderr
    parse = robobench(tmp_path, "parse", str(REPOSITORY / "tests/fixtures/reports/icetime"))
    assert parse.returncode == 0 and "acting on the checkout" not in parse.stderr
