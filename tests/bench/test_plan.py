# SPDX-License-Identifier: MIT
"""The nightly's plan on the project's own matrix: every build in exactly one job, each job's filters selecting
exactly its builds through the same matrix.select the job's `robobench run` uses, and never more jobs than the
limit (GitHub's 256, or a small one standing in for a matrix past it)."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from repository import REPOSITORY
from robobench import matrix
from robobench.plan import jobs, nightly_plan

ENTRIES = matrix.select()
OPEN = [e for e in ENTRIES if e.program is None]


def builds(entries) -> set[tuple[str, str]]:
    return {(e.core_name, e.target) for e in entries}


@pytest.mark.parametrize("limit", [len(OPEN), len(OPEN) - 1, 7, 1])  # GitHub's 256 takes them one a job, as len
def test_each_job_selects_exactly_its_builds_and_the_jobs_cover_the_matrix_once(limit: int) -> None:
    planned = jobs(OPEN, limit)
    assert 1 <= len(planned) <= limit
    covered: list[tuple[str, str]] = []
    for job in planned:
        selected = builds(e for e in matrix.select(list(job.cores), list(job.targets)) if e.program is None)
        assert len(selected) == job.builds, job.name
        covered += sorted(selected)
    assert sorted(covered) == sorted(builds(OPEN)), "every open build once"
    assert len({job.id for job in planned}) == len(planned)


def test_within_the_limit_each_build_is_a_job_and_past_it_jobs_take_whole_cores_evenly() -> None:
    assert [job.builds for job in jobs(OPEN, 256)] == [1] * len(OPEN)
    grouped = jobs(OPEN, 7)
    largest_core = max(sum(1 for e in OPEN if e.core_name == core) for core in {e.core_name for e in OPEN})
    sizes = [job.builds for job in grouped]
    assert len(grouped) == 7 and max(sizes) - min(sizes) <= largest_core
    assert all(len(job.cores) >= 1 for job in grouped) and sum(sizes) == len(OPEN)


def test_vendor_jobs_go_only_to_the_runners_the_repository_has() -> None:
    planned = nightly_plan(ENTRIES, {"vivado", "no-such-runner"}, limit=2)
    vivado = {(e.core_name, e.target) for e in ENTRIES if e.program == "vivado"}
    assert vivado and {job.runner for job in planned["vendor"]} == {"vivado"} and len(planned["vendor"]) <= 2
    selected = {(e.core_name, e.target) for job in planned["vendor"]
                for e in matrix.select(list(job.cores), list(job.targets)) if e.program == "vivado"}
    assert selected == vivado
    assert nightly_plan(ENTRIES, set())["vendor"] == []


def test_the_command_prints_github_output_lines() -> None:
    said = subprocess.run([sys.executable, "-m", "robobench.cli", "plan", "--limit", "5", "--vendor-runners", ""],
                          capture_output=True, text=True, cwd=REPOSITORY, timeout=120)
    assert said.returncode == 0, said.stderr
    lines = dict(line.split("=", 1) for line in said.stdout.splitlines())
    assert set(lines) == {"open", "vendor"}
    planned, vendor = json.loads(lines["open"]), json.loads(lines["vendor"])
    assert len(planned) == 5 and sum(job["builds"] for job in planned) == len(OPEN) and vendor == []
    assert set(planned[0]) == {"id", "name", "cores", "targets", "builds"}
