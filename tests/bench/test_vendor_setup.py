# SPDX-License-Identifier: MIT
"""Every vendor target of the apps writes a correct project with `fusesoc run --setup` (no vendor tool needed; the
command runs in this process): the part, the top level, every HDL source of the design and the board's constraints
are in the project script; and `robobench run` on a vendor target without its tool says it skipped it."""

from __future__ import annotations

import re
import shutil

import pytest

from fusesoc_in_process import fusesoc_run
from repository import REPOSITORY
from robobench.build import load_spec
from robobench.cli import main
from robobench.cores import get_core, hdl_sources
from robobench.flows import vendor_programs
from robobench.matrix import matrix

VENDOR = [entry for entry in matrix() if entry.program]
PROJECT_LINES = {  # how each tool's project script names the part, the top level, a source, a constraint file
    "vivado": ("set_property part {part}", "set_property top {top}", "read_verilog {{{source}}}",
               "read_xdc {{{constraint}}}"),
    "diamond": ("-dev {part}", "prj_impl option top {top}", "prj_src add -format Verilog {source}",
                "-lpf {constraint}"),
    "quartus": ("DEVICE {part}", "TOP_LEVEL_ENTITY {top}", "VERILOG_FILE {source}", "SDC_FILE {constraint}"),
}
CONSTRAINT_SUFFIX = {"vivado": ".xdc", "diamond": ".lpf", "quartus": ".sdc"}


def test_every_app_has_every_vendor_board() -> None:
    boards = {(entry.design, entry.target) for entry in VENDOR}
    for app in ("follower_1cam", "follower_2cam", "tracker_3cam"):
        assert {(app, b) for b in ("ulx3s_diamond", "nexys4ddr", "zybo_z7_20", "c10lp")} <= boards


@pytest.mark.parametrize("entry", VENDOR, ids=[f"{e.design}-{e.target}" for e in VENDOR])
def test_setup_writes_the_vendor_project(entry, capfd: pytest.CaptureFixture[str]) -> None:
    spec = load_spec(entry.vlnv, entry.target)
    work_root = REPOSITORY / "build" / "setup" / f"{spec.design}_{spec.target}"
    status = fusesoc_run("--setup", "--clean", "--target", entry.target, "--work-root", str(work_root),
                         entry.core_name)
    said = capfd.readouterr()
    assert status == 0, said.out + said.err
    scripts = [p for p in work_root.glob("*.tcl") if not p.stem.endswith(("_run", "_pgm", "_synth", "_netlist"))]
    assert len(scripts) == 1, scripts
    project = scripts[0].read_text()
    core = get_core(spec.vlnv)
    top = core.get_toplevel({"target": entry.target, "is_toplevel": True})
    part_line, top_line, source_line, constraint_line = PROJECT_LINES[entry.flow]
    assert part_line.format(part=spec.part) in project
    assert top_line.format(top=top) in project
    sources = hdl_sources(entry.vlnv, entry.target)
    assert any(p.name == f"{top}.v" for p in sources)
    for source in sources:  # fusesoc copies each core's files to src/<its vlnv>/
        named = re.escape(source_line.format(source="SRC")).replace("SRC", r"src/[^/\s]+/" + re.escape(source.name))
        assert re.search(named, project), (source.name, project[:1500])
    constraints = [line for line in project.splitlines() if CONSTRAINT_SUFFIX[entry.flow] in line]
    assert any(constraint_line.split("{")[0] in line for line in constraints), project[:1500]


def test_run_skips_a_vendor_target_without_its_tool(capsys, monkeypatch, tmp_path) -> None:
    which = shutil.which
    monkeypatch.setattr("robobench.pipeline.shutil.which",
                        lambda program: None if program in vendor_programs().values() else which(program))
    assert main(["run", "--core", "follower_1cam", "--target", "nexys4ddr", "--target", "c10lp",
                 "--target", "ulx3s_diamond", "--reports", str(tmp_path), "--store", str(tmp_path / "s.csv"),
                 "--results-only"]) == 0
    said = capsys.readouterr().out.splitlines()
    assert said[:3] == ["skipped: diamondc not on PATH (follower_1cam for ulx3s_diamond)",
                        "skipped: vivado not on PATH (follower_1cam for nexys4ddr)",
                        "skipped: quartus_sh not on PATH (follower_1cam for c10lp)"]
    summary = (tmp_path / "results.md").read_text()
    assert "The last run: 3 skipped." in summary
    assert ("- skipped: follower_1cam for nexys4ddr (vivado): vivado not on PATH (run on a licensed machine, or "
            "`robobench import` its reports)") in summary
