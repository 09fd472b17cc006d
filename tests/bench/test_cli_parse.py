# SPDX-License-Identifier: MIT
"""The parse and import command lines: a contract (names, JSON keys, exit status) others script against."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
from cli_runner import robobench

from conftest import FIXTURES
from repository import REPOSITORY
from robobench.measure_readers import read_headlines
from robobench.schema import RESULTS, blank, read_table
from robobench.store import load

CONTRACT_KEYS = {"file", "tool", "tool_version", "device", "family", "resource", "native_name", "unit", "used",
                 "available", "percent", "clock", "fmax_mhz", "constraint_mhz", "met"}



def test_parse_json_lines_carry_the_contract_keys(fixture_text) -> None:
    fixture_text("quartus/quartus18.1.1_cyclone10lp_10cl025_cyc1000.fit.summary")  # a missing fixture fails by name
    # the corpus's files that the readers refuse, rightly or not yet (HEADLINES.tsv), are the corpus test's
    refused = {f.file for f in read_headlines(FIXTURES / "HEADLINES.tsv") if f.kind == "refused" or f.read == "wrong"}
    quartus = [str(p) for p in sorted((FIXTURES / "quartus").iterdir()) if f"quartus/{p.name}" not in refused]
    said = robobench("parse", *quartus, str(FIXTURES / "icetime"), "--json")
    assert said.returncode == 0, said.stderr
    records = [json.loads(line) for line in said.stdout.splitlines()]
    assert all(set(r) >= CONTRACT_KEYS for r in records)
    pins = [r for r in records if r["native_name"] == "Total pins" and "cyc1000.fit.summary" in r["file"]]
    assert [(p["used"], p["available"], p["device"]) for p in pins] == [(41, 151, "10CL025YU256C8G")]
    assert {r["tool"] for r in records} == {"quartus", "icetime"}


def test_parse_readable_table_and_device_option(fixture_text) -> None:
    fixture_text("icetime/icetime_hx4k_alhambra2_apio_hardware.rpt")
    said = robobench("parse", str(FIXTURES / "icetime" / "icetime_hx4k_alhambra2_apio_hardware.rpt"),
                     "--device", "iCE40HX4K-TQ144")
    assert said.returncode == 0, said.stderr
    assert "| icetime |" in said.stdout and "| iCE40HX4K-TQ144 |" in said.stdout and "85.67" in said.stdout


def test_parse_failure_exits_2_with_path_line_expected_found(tmp_path: Path) -> None:
    broken = tmp_path / "top.fit.summary"
    broken.write_text("Fitter Status : Successful - Sun Mar  1 20:46:08 2020\nTotal pins : 41 / 151 ( 2")
    unknown = tmp_path / "notes.log"
    unknown.write_text("nothing a tool wrote\n")
    said = robobench("parse", str(broken), str(unknown))
    assert said.returncode == 2
    assert said.stderr.splitlines() == [
        f"{broken}:2: expected a complete file ending in a line break, found a cut-off last line "
        "'Total pins : 41 / 151 ( 2'",
        f"{unknown}:1: expected a known report (yosys, nextpnr, Lattice, ISE, XST, Vivado, Quartus, GOWIN, iCEcube2, "
        "Synplify, icetime), found unknown report starting 'nothing a tool wrote'",
    ]


def test_import_adds_named_records_to_the_store(tmp_path: Path, fixture_text) -> None:
    fixture_text("vivado/vivado2025.2_xc7a100t_utilization_placed.rpt")
    store = tmp_path / "store.csv"
    report = str(FIXTURES / "vivado" / "vivado2025.2_xc7a100t_utilization_placed.rpt")
    for _ in range(2):
        said = robobench("import", report, "--design", "follower_1cam", "--toolchain", "vivado",
                         "--target", "nexys4ddr", "--store", str(store), "--force")  # another design's report
        assert said.returncode == 0, said.stderr
    table = load(store)
    luts = table[table["native_name"] == "Slice LUTs"]
    assert list(luts["used"]) == [87, 87], "both imports"
    assert len(pd.read_csv(store)) == len(table) // 2, "the same report read again is a reuse, not a copy"
    assert set(luts["design"]) == {"follower_1cam"} and set(luts["toolchain"]) == {"vivado"}
    assert set(luts["target"]) == {"nexys4ddr"} and set(luts["device"]) == {"xc7a100tcsg324-1"}
    assert luts["git_commit"].notna().all()


def test_import_refuses_a_bad_file_and_writes_nothing(tmp_path: Path) -> None:
    bad = tmp_path / "x.mrp"
    bad.write_text("Lattice Mapping Report File\n")
    store = tmp_path / "store.csv"
    said = robobench("import", str(bad), "--design", "d", "--toolchain", "diamond", "--store", str(store))
    assert said.returncode == 2 and "nothing imported" in said.stderr
    assert not store.exists()


def test_a_missing_file_is_named_in_plain_words(tmp_path: Path) -> None:
    said = robobench("parse", str(tmp_path / "top_impl.mrp"))
    assert said.returncode == 2 and said.stderr == f"{tmp_path / 'top_impl.mrp'}: no such file or directory\n"


def test_the_project_parses_every_report_its_own_builds_leave(tmp_path: Path) -> None:
    """After a run, `robobench parse` of whole build directories (a leaf core's synthesis-only builds and the LED
    demo on the three first boards) exits 0 and gives each figure once, with the tool names, versions and counts of the
    run's own results; a yosys log named on its own gives the same counts as yosys' stat JSON."""
    boards = ("synth_ecp5", "synth_ice40", "ulx3s", "alhambra2", "tangnano20k")  # the other boards: test_open_builds
    built = subprocess.run([sys.executable, "-m", "robobench.cli", "run", "--core", "pwm", "--core", "pwm_leds",
                            *(word for board in boards for word in ("--target", board)),
                            "--reports", str(tmp_path), "--store", str(tmp_path / "store.csv"), "--results-only"],
                           capture_output=True, text=True, cwd=REPOSITORY, timeout=600)
    assert built.returncode == 0, built.stdout + built.stderr
    directories = [REPOSITORY / "build" / name for name in ("fpga-robotics_io_pwm_1.0.0",
                                                            "fpga-robotics_demo_pwm_leds_1.0.0")]
    said = robobench("parse", *map(str, directories), "--json")
    assert said.returncode == 0, said.stderr
    run_logs = sum(1 for directory in directories for _ in directory.glob("*.log"))  # fusesoc's, one a build
    assert said.stderr.startswith(f"passed over {run_logs} files that are not reports"), said.stderr
    records = [json.loads(line) for line in said.stdout.splitlines() if Path(json.loads(line)["file"]).parent.name
               in boards]  # builds of other targets (the full run's) may sit beside them

    def figures(rows: list[dict]) -> list[tuple]:
        return sorted((Path(r["file"]).parent.name, r["tool"], r["tool_version"] or "", r["native_name"],
                       r["used"] if r["used"] is not None else r["fmax_mhz"]) for r in rows
                      if r["resource"] not in ("seconds", "peak_memory_mb"))  # timings differ run to run

    ran = [{k: None if blank(v) else v for k, v in row.items()}
           for row in read_table(tmp_path / "results.csv", RESULTS).to_dict("records")]
    assert figures(records) == figures(ran), "each figure once, named and counted as the run did"
    for work in [d / t for d in directories for t in boards if (d / t).is_dir()]:
        log = robobench("parse", str(work / "yosys.log"), "--json")
        from_log = {(r["native_name"], r["used"]) for r in map(json.loads, log.stdout.splitlines())}
        from_json = {(r["native_name"], r["used"]) for r in records
                     if r["file"] == str(work / "yosys_stat.json")}
        assert from_log == from_json != set(), work


def test_device_applies_only_to_reports_that_name_no_part_of_its_family() -> None:
    ecp5 = FIXTURES / "yosys" / "yosys0.33_synth_ecp5_lfe5u25f_hub75_yosys.log"
    ice40 = FIXTURES / "yosys" / "yosys0.9+4081_synth_ice40_up5k_picosoc_yosys.log"
    diamond = FIXTURES / "diamond" / "diamond3.13_lfe5u85f_sdr_hls_top_impl.mrp"
    said = robobench("parse", str(ecp5), str(ice40), str(diamond), "--device", "iCE40HX4K-TQ144", "--json")
    assert said.returncode == 0, said.stderr
    records = [json.loads(line) for line in said.stdout.splitlines()]
    assert {r["device"] for r in records if r["file"] == str(ice40)} == {"iCE40HX4K-TQ144"}
    assert {r["device"] for r in records if r["file"] == str(ecp5)} == {None}, "never rated as the HX4K"
    assert {r["device"] for r in records if r["file"] == str(diamond)} == {"LFE5U-85F-6BG381C"}
    assert said.stderr.splitlines() == [
        f"{ecp5}: a report of the ECP5 family; --device iCE40HX4K-TQ144 is iCE40: not applied",
        f"{diamond}: names its own part LFE5U-85F-6BG381C; --device iCE40HX4K-TQ144 not applied"]
    said = robobench("parse", str(ice40), "--device", "iCE40HX8K-TQ144:4K")
    assert said.returncode == 2 and said.stderr.startswith(
        "robobench: --device iCE40HX8K-TQ144:4K: not a part robobench knows"), said.stderr


DIAMOND_MRP = FIXTURES / "diamond" / "diamond3.13_lfe5u85f_sdr_hls_top_impl.mrp"
VIVADO_UTIL = FIXTURES / "vivado" / "vivado2025.2_xc7a100t_utilization_placed.rpt"


@pytest.mark.parametrize(("arguments", "message"), [
    ([str(DIAMOND_MRP), "--design", "nosuch"], "robobench: --design nosuch: not a design of the matrix; one of "),
    ([str(DIAMOND_MRP), "--design", "follower_1cam", "--toolchain", "vivado"],
     "robobench: --toolchain vivado: the reports are diamond's, the diamond toolchain"),
    ([str(DIAMOND_MRP), "--design", "follower_1cam", "--target", "nexys4ddr"],
     "robobench: not imported: --target nexys4ddr builds follower_1cam with vivado, and these are diamond reports "
     "(diamond); the reports' part is LFE5U-85F-6BG381C, and nexys4ddr builds for xc7a100tcsg324-1; the reports' top "
     "module is top, and nexys4ddr builds follower_1cam with top follower (--force records it anyway"),
    ([str(DIAMOND_MRP), "--design", "follower_1cam"],
     "robobench: not imported: the reports' top module is top, and ulx3s_diamond builds follower_1cam with top "
     "follower (--force"),
    ([str(FIXTURES / "diamond" / "diamond3.14_lcmxo2-4000hc_sdram_controller_impl1.mrp"), "--design",
      "follower_1cam"], "robobench: not imported: the reports' part is LCMXO2-4000HC-4BG256C, and ulx3s_diamond "
                        "builds for LFE5U-85F-6BG381C; the reports' top module is sdram_controller"),
    ([str(DIAMOND_MRP), "--design", "pwm"], "robobench: not imported: pwm has no target built with diamond (its "
                                            "targets: synth_ecp5 (yosys+nextpnr), synth_ice40 (yosys+nextpnr))"),
    ([str(DIAMOND_MRP), "--design", "follower_1cam", "--target", "nosuch"],
     "robobench: --target nosuch: follower_1cam has no such target; its targets are "),
])
def test_import_refuses_names_that_do_not_fit(arguments: list[str], message: str, tmp_path: Path) -> None:
    said = robobench("import", *arguments, "--store", str(tmp_path / "store.csv"))
    assert said.returncode == 2 and said.stderr.startswith(message), said.stderr
    assert not (tmp_path / "store.csv").exists()


def test_import_finds_the_target_and_says_where_it_shows(tmp_path: Path) -> None:
    store = tmp_path / "store.csv"
    said = robobench("import", str(DIAMOND_MRP), "--design", "follower_1cam", "--store", str(store), "--force")
    assert said.returncode == 0, said.stderr
    assert "(diamond, target ulx3s_diamond)" in said.stdout
    assert "They fill Table 2's follower_1cam column (ULX3S)" in said.stdout
    said = robobench("import", str(VIVADO_UTIL), "--design", "tracker_3cam", "--store", str(store), "--force")
    assert said.returncode == 0, said.stderr
    assert "(vivado, target nexys4ddr)" in said.stdout, "of two Vivado targets, the one of the report's part"
    assert "They fill Table 3's tracker_3cam column (Nexys4 DDR)" in said.stdout
    table = pd.read_csv(store)
    assert set(zip(table["design"], table["target"], table["toolchain"], strict=True)) == {
        ("follower_1cam", "ulx3s_diamond", "diamond"), ("tracker_3cam", "nexys4ddr", "vivado")}


def test_a_forced_import_is_marked_in_the_table_it_fills(tmp_path: Path) -> None:
    reports = tmp_path / "reports"
    said = robobench("import", str(DIAMOND_MRP), "--design", "follower_1cam", "--reports", str(reports), "--force")
    assert said.returncode == 0, said.stderr
    assert "recorded with --force: the reports' top module is top, and ulx3s_diamond builds follower_1cam with top " \
           "follower" in said.stderr
    assert robobench("tables", "--reports", str(reports)).returncode == 0
    table = (reports / "tables" / "table2.md").read_text()
    lines = table.splitlines()
    slices = lines[lines.index(next(line for line in lines if line.startswith("| Logic Slice"))) + 1]
    assert slices.startswith("|  | this library | 1681 (4.02 %) (b) | not built (a) |"), slices
    assert "- (b) imported with --force, though the reports' top module is top, and ulx3s_diamond builds " \
           "follower_1cam with top follower" in table


def test_a_build_directory_of_the_design_imports_without_force(led_demo_build, tmp_path: Path) -> None:
    """Reports of the design itself (its build directory, as another machine's open-flow run leaves it) pass every
    check: its top module, part and tools are the target's."""
    said = robobench("import", str(led_demo_build.spec.directory), "--design", "pwm_leds", "--target", "ulx3s",
                     "--store", str(tmp_path / "store.csv"))
    assert said.returncode == 0 and "(yosys+nextpnr, target ulx3s)" in said.stdout, said.stderr
    assert "force" not in said.stderr


def test_every_subcommand_says_what_it_does_and_its_defaults() -> None:
    """Each subcommand has a description, and each option with a default value names it in its help."""
    import argparse

    from robobench.cli import parser

    subcommands = next(a for a in parser()._actions if isinstance(a, argparse._SubParsersAction)).choices
    assert [name for name, command in subcommands.items() if not command.description] == []
    unstated = [(name, action.option_strings[0]) for name, command in subcommands.items()
                for action in command._actions
                if action.option_strings and action.default not in (None, False, [], (), argparse.SUPPRESS)
                and "default" not in (action.help or "")]
    assert unstated == []
