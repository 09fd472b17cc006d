# SPDX-License-Identifier: MIT
"""The repository's own contracts: README commands, CI entry point, workflow lint."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest
import yaml

from repository import REPOSITORY
from robobench.plan import Job

WORKFLOWS = sorted((REPOSITORY / ".github" / "workflows").glob("*.yml"))


def readme_commands() -> list[str]:
    """The shell commands in the README's first code block."""
    text = (REPOSITORY / "README.md").read_text()
    block = re.search(r"```(?:sh|bash)?\n(.*?)```", text, re.S)
    assert block, "README.md has no code block"
    return [line for line in block.group(1).splitlines() if line.strip() and not line.startswith("#")]


def test_readme_starts_with_exactly_two_commands() -> None:
    main_job, tests = readme_commands()
    assert "robobench run" in main_job and "pip install" in main_job
    assert "pytest" in tests and "[test]" in tests


def test_ci_runs_the_readmes_test_command() -> None:
    _, tests = readme_commands()
    assert tests in (REPOSITORY / ".ci" / "run").read_text()


def _require(tool: str) -> str:
    found = shutil.which(tool)
    if found is None:
        if os.environ.get("CI"):
            pytest.fail(f"{tool} not on PATH in CI: .ci/run installs it")
        pytest.skip(f"skipped: {tool} not on PATH (.ci/run installs it)")
    return found


def test_workflows_pass_actionlint() -> None:
    actionlint = _require("actionlint")
    said = subprocess.run([actionlint, *map(str, WORKFLOWS)], capture_output=True, text=True)
    assert said.returncode == 0, said.stdout + said.stderr


def test_workflows_pass_zizmor() -> None:
    zizmor = _require("zizmor")
    said = subprocess.run([zizmor, "--offline", *map(str, WORKFLOWS)], capture_output=True, text=True)
    assert said.returncode == 0, said.stdout + said.stderr


def test_workflows_exist() -> None:
    assert [p.name for p in WORKFLOWS] == ["ci.yml", "nightly.yml"]


def test_the_nightly_runs_the_suite_with_its_large_settings() -> None:
    """The README promises ROBOBENCH_SWEEP=1 and ROBOBENCH_PROPERTY_EXAMPLES=500 for the nightly run."""
    nightly = yaml.safe_load((REPOSITORY / ".github" / "workflows" / "nightly.yml").read_text())
    steps = [step for job in nightly["jobs"].values() for step in job.get("steps", [])]
    suite = [step for step in steps if ".venv/bin/pytest" in step.get("run", "")]
    assert [step.get("env") for step in suite] == [{"ROBOBENCH_SWEEP": "1", "ROBOBENCH_PROPERTY_EXAMPLES": "500"}]
    readme = (REPOSITORY / "README.md").read_text()
    assert "ROBOBENCH_SWEEP=1" in readme and "ROBOBENCH_PROPERTY_EXAMPLES=500" in readme


def test_the_nightly_matrix_reads_only_what_the_plan_gives() -> None:
    """The open and vendor jobs run over `robobench plan`'s output: every matrix.X they use is a field of its jobs
    (a renamed field would otherwise leave every job empty at night)."""
    nightly = yaml.safe_load((REPOSITORY / ".github" / "workflows" / "nightly.yml").read_text())
    assert any("robobench plan" in step.get("run", "") for step in nightly["jobs"]["plan"]["steps"])
    fields = set(Job("open-001", "x", ("c",), ("t",), 1, "vivado").as_json())
    for name in ("open", "vendor"):
        used = set(re.findall(r"matrix\.(\w+)", yaml.safe_dump(nightly["jobs"][name])))
        assert used and used <= fields, (name, used - fields)


def test_ruff_clean() -> None:
    ruff = _require("ruff")
    said = subprocess.run([ruff, "check", "bench", "tests"], cwd=REPOSITORY, capture_output=True, text=True)
    assert said.returncode == 0, said.stdout + said.stderr


def test_fusesoc_conf_uses_relative_locations() -> None:
    text = (REPOSITORY / "fusesoc.conf").read_text()
    locations = re.findall(r"^location\s*=\s*(\S+)", text, re.M)
    assert locations == ["cores", "targets"] and not any(Path(p).is_absolute() for p in locations)


def test_every_source_carries_its_licence() -> None:
    """MIT (LICENSE): an SPDX line in every Verilog, Python and shell source, a license key in every .core."""
    tracked = subprocess.run(["git", "ls-files"], cwd=REPOSITORY, capture_output=True, text=True,
                             check=True).stdout.split()
    assert (REPOSITORY / "LICENSE").read_text().startswith("MIT License")
    sources = [f for f in tracked if f.endswith((".v", ".vh", ".py")) and not f.startswith("tests/fixtures/")]
    assert len(sources) > 100
    unlicensed = [f for f in [*sources, ".ci/run"]
                  if not any(line.endswith("SPDX-License-Identifier: MIT")
                             for line in (REPOSITORY / f).read_text().splitlines()[:2])]
    assert unlicensed == []
    cores = [f for f in tracked if f.endswith(".core")]
    assert [f for f in cores if "\nlicense: MIT\n" not in (REPOSITORY / f).read_text()] == []


def test_committed_outputs_name_no_path_of_this_machine() -> None:
    """What robobench writes and the project commits names files relative to the project: an absolute path says
    where someone's disk is, and a clone elsewhere would show it as a change."""
    tracked = subprocess.run(["git", "ls-files", "reports", "docs", "README.md", "cores/README.md"], cwd=REPOSITORY,
                             capture_output=True, text=True, check=True).stdout.split()
    machine = re.compile(rf"{re.escape(str(REPOSITORY))}/|(?<![\w.~])/(?:home|tmp|root|work|Users)/\w")
    named = [f"{name}:{number}" for name in tracked if (REPOSITORY / name).suffix in (".csv", ".md", ".html", ".svg",
                                                                                     ".tex", ".toml", ".txt")
             for number, line in enumerate((REPOSITORY / name).read_text(errors="replace").splitlines(), start=1)
             if machine.search(line)]
    assert not named, f"absolute paths in {', '.join(named[:5])}"
