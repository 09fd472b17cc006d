# SPDX-License-Identifier: MIT
"""A run kept apart with --reports DIR is apart: every command given DIR reads DIR and writes DIR, and nothing
the repository tracks changes (git status is the same after each), while the commands' own files land in DIR."""

from __future__ import annotations

import subprocess
from pathlib import Path

from conftest import FIXTURES
from repository import REPOSITORY
from robobench.cli import main
from robobench.schema import RESULTS, read_table


def tracked_state() -> str:
    """What git says of the repository's tracked files (and of untracked ones outside the ignored build tree)."""
    return subprocess.run(["git", "status", "--porcelain"], cwd=REPOSITORY, capture_output=True, text=True,
                          check=True).stdout


def test_every_command_with_reports_dir_changes_nothing_outside_it(tmp_path: Path, capsys) -> None:
    out = tmp_path / "mine"
    mrp = FIXTURES / "diamond" / "diamond3.13_lfe5u85f_sdr_hls_top_impl.mrp"
    commands = [
        (["run", "--core", "pwm"], ["results.csv", "results.md", "builds.csv", "store.csv", "goals.md",
                                    "report.html", "tables/table1.md", "plots/fmax.svg"]),
        (["goals"], ["goals.md"]),
        (["tables"], ["tables/table5.csv"]),
        (["report"], ["report.html"]),
        (["regress"], []),
        (["regress", "--update-baseline"], ["baseline/results.csv", "baseline/rules.toml"]),
        (["import", str(mrp), "--design", "follower_1cam", "--force"], ["store.csv"]),
        (["merge", str(out / "results.csv")], ["results.csv", "builds.csv"]),
    ]
    before = tracked_state()
    for command, written in commands:
        status = main([*command, "--reports", str(out)])
        said = capsys.readouterr()
        assert status == 0, f"{command}: {said.out[-2000:]}\n{said.err}"
        assert tracked_state() == before, f"robobench {' '.join(command)} --reports DIR changed the repository"
        assert all((out / name).is_file() for name in written), f"{command}: its files are in DIR"
    baseline = read_table(out / "baseline" / "results.csv", RESULTS)
    committed = read_table(REPOSITORY / "reports" / "baseline" / "results.csv", RESULTS)
    assert len(baseline) == len(committed), "the accepted baseline is the project's with this run's builds"


def test_goals_and_report_read_the_directory_they_are_given(tmp_path: Path, capsys) -> None:
    """An empty directory has no results: the commands say so rather than writing the project's."""
    for command in (["goals"], ["report"], ["regress"]):
        assert main([*command, "--reports", str(tmp_path)]) == 2
        assert capsys.readouterr().err == (f"robobench: {tmp_path / 'results.csv'}: no results table; `robobench "
                                           "run` writes it\n")
    assert not any(tmp_path.iterdir())


def test_sim_writes_the_build_tree_unless_given_reports(capsys) -> None:
    """`robobench sim`'s plots go to the untracked build tree by default; the committed reports/sim only when asked
    for (--reports reports)."""
    before = tracked_state()
    assert main(["sim", "self_balancing", "--scenes", "1", "--time-limit", "0.2"]) == 0
    written = capsys.readouterr().out.splitlines()[-1]
    assert written == "wrote build/sim/self_balancing_tilt.png, build/sim/self_balancing_tilt.svg", written
    assert tracked_state() == before
