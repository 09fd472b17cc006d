# SPDX-License-Identifier: MIT
"""robobench on another FuseSoC project: a small library written into a temporary directory (its own fusesoc.conf,
three cores, five targets: one fails to synthesise, one depends on a core no library has, one names no device),
built, published and gated from that directory, as a user runs it in theirs. The paper's tables and goals are this
project's alone; the other project gets its results, Table 5 of what it built, the plots, the page and a gate."""

from __future__ import annotations

import csv
import subprocess
import sys
from pathlib import Path

from robobench.cli import main

CONF = """[library.cores]
location = cores
sync-type = local
auto-sync = false
"""
BLINK = """module blink (input wire clk, output reg led);
    reg [WIDTH-1:0] count = 0;
    always @(posedge clk) begin
        count <= count + 1'b1;
        led <= count[WIDTH-1];
    end
endmodule
"""
SYNTH = "    flow: generic\n    flow_options: {tool: yosys, arch: ice40}\n"  # yosys alone, for the iCE40


def core(name: str, filesets: str, targets: str) -> str:
    return f"CAPI=2:\nname: acme:demo:{name}:1.0\nfilesets:\n{filesets}targets:\n{targets}"


BLINK_CORE = core("blink", "  rtl: {files: [blink.v], file_type: verilogSource}\n"
                           "  pins: {files: [blink.pcf], file_type: PCF}\n",
                  "  default: &default {filesets: [rtl], toplevel: blink}\n"
                  "  icestick:\n    <<: *default\n    filesets: [rtl, pins]\n    flow: icestorm\n"
                  "    flow_options: {nextpnr_options: [--hx1k, --package, tq144]}\n"
                  "  synth:\n    <<: *default\n" + SYNTH +
                  "  nodevice:\n    <<: *default\n    flow: icestorm\n"
                  "    flow_options: {nextpnr_options: [--package, tq144]}\n")
BROKEN_CORE = core("broken", "  rtl: {files: [broken.v], file_type: verilogSource}\n",
                   "  synth:\n    filesets: [rtl]\n    toplevel: broken\n" + SYNTH)
NEEDY_CORE = core("needy", "  rtl: {depend: [acme:lib:missing]}\n",
                  "  synth:\n    filesets: [rtl]\n    toplevel: needy\n" + SYNTH)


def robobench(cwd: Path, *args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "robobench.cli", *args], cwd=cwd, capture_output=True, text=True,
                          timeout=600)


def write_library(root: Path, width: int) -> None:
    (root / "cores" / "blink").mkdir(parents=True, exist_ok=True)
    (root / "cores" / "broken").mkdir(parents=True, exist_ok=True)
    (root / "fusesoc.conf").write_text(CONF)
    (root / "cores" / "blink" / "blink.v").write_text(BLINK.replace("WIDTH-1", str(width - 1)))
    (root / "cores" / "blink" / "blink.pcf").write_text("set_io clk 21\nset_io led 95\n")  # the iCEstick's
    (root / "cores" / "blink" / "blink.core").write_text(BLINK_CORE)
    (root / "cores" / "broken" / "broken.v").write_text("module broken (input wire clk, output reg led);\n"
                                                        "    always @(posedge clk) led <= ~led\nendmodule\n")
    (root / "cores" / "broken" / "broken.core").write_text(BROKEN_CORE)
    (root / "cores" / "needy").mkdir(exist_ok=True)
    (root / "cores" / "needy" / "needy.core").write_text(NEEDY_CORE)


def rows(path: Path) -> list[dict[str, str]]:
    with path.open(newline="") as handle:
        return list(csv.DictReader(handle))


def test_robobench_builds_publishes_and_gates_another_fusesoc_project(tmp_path: Path, capsys) -> None:
    project = tmp_path / "acme"
    write_library(project, width=24)
    ran = robobench(project / "cores" / "blink", "run")  # from a subdirectory, as fusesoc and git are
    assert ran.returncode == 1, ran.stderr  # a build failed
    assert "FAILED broken for synth" in ran.stdout + ran.stderr
    reports = project / "reports"
    results = rows(reports / "results.csv")
    assert {(r["design"], r["target"]) for r in results} == {("blink", "icestick"), ("blink", "synth")}
    placed = {r["native_name"]: r for r in results if r["tool"] == "nextpnr-ice40"}
    assert float(placed["SB_IO"]["used"]) == 2 and placed["ICESTORM_LC"]["device"] == "iCE40HX1K-TQ144"
    builds = {(r["design"], r["target"]): (r["status"], r["reason"]) for r in rows(reports / "builds.csv")}
    assert builds[("broken", "synth")] == ("failed", "exit 1")
    assert builds[("blink", "nodevice")] == ("skipped", "icestorm nextpnr_options ['--package', 'tq144']: expected "
                                             "one of --lp384, --lp1k, --lp4k, --lp8k, --hx1k, --hx4k, --hx8k, --up5k, "
                                             "--u4k")
    assert builds[("needy", "synth")] == ("failed", "fusesoc cannot resolve its dependencies: acme:lib:missing, in "
                                                    "no library of the project's fusesoc.conf")
    table5 = (reports / "tables" / "table5.md").read_text()
    assert "**iCE40, icestick**: iCE40HX1K-TQ144, nextpnr-ice40 (placed)" in table5
    assert "design, blink | design, broken | design, needy |" in table5 and "failed: exit 1" in table5
    # the paper's designs are this project's: no Tables 1 to 4, no goals, no Fig. 9 beside the published numbers
    assert sorted(p.name for p in (reports / "tables").iterdir()) == [f"table5.{s}" for s in ("csv", "html", "md",
                                                                                              "tex")]
    assert not (reports / "goals.md").exists()
    assert {p.stem for p in (reports / "plots").glob("*.svg")} == {"families", "fmax", "trends"}
    page = (reports / "report.html").read_text()
    assert "<h1>acme: run report</h1>" in page and "Quality goals" not in page and "Cañas" not in page
    assert not (project / "cores" / "README.md").exists(), "a cores table only where the project keeps one"

    # the rest in this process, through --project (the command line restores the project it found before)
    assert main(["--project", str(project), "tables"]) == 0  # from the store: Table 5 alone again
    assert "wrote 4 files" in capsys.readouterr().out
    assert main(["--project", str(project), "goals"]) == 2
    assert "holds no published tables (reports/paper/resource_tables.csv)" in capsys.readouterr().err

    assert main(["--project", str(project), "regress", "--update-baseline"]) == 0
    assert sorted(p.name for p in (reports / "baseline").iterdir()) == ["results.csv"], "robobench's own rules"
    capsys.readouterr()
    assert main(["--project", str(project), "regress"]) == 0
    assert "## Regression gate: PASS" in capsys.readouterr().out

    write_library(project, width=32)  # a wider counter: more logic, which the gate must catch
    main(["--project", str(project), "run"])
    capsys.readouterr()
    assert main(["--project", str(project), "regress"]) == 1
    assert "| regression | blink | icestick |" in capsys.readouterr().out
