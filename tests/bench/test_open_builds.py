# SPDX-License-Identifier: MIT
"""End to end through unmodified fusesoc/edalize and the adapter: bitstreams and reports on the three open boards,
built under the test's own temporary directory (a README check parses the repository's build/ meanwhile)."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import pytest

from repository import REPOSITORY
from robobench.build import load_spec, run_build
from robobench.progress import describe
from robobench.toolchain import tool_environment
from robobench.toolchain.environment import find_program

DEMO = "fpga-robotics:demo:pwm_leds"


@pytest.mark.parametrize(("target", "part", "logic", "bitstream"), [
    ("ulx3s", "LFE5U-85F-6BG381C", "TRELLIS_COMB", ".bit"),
    ("alhambra2", "iCE40HX4K-TQ144", "ICESTORM_LC", ".bin"),
])
def test_demo_builds_on_each_open_board(target: str, part: str, logic: str, bitstream: str, tmp_path: Path) -> None:
    spec = load_spec(DEMO, target, build_root=tmp_path)
    assert spec.part == part
    outcome = run_build(spec, tool_environment())
    assert outcome.returncode == 0, outcome.log.read_text()[-3000:]
    assert outcome.bitstream is not None and outcome.bitstream.suffix == bitstream
    assert outcome.bitstream.stat().st_size > 10_000
    work = REPOSITORY / spec.work_root
    for report in ("yosys.log", "yosys_stat.json", "next.log", "nextpnr_report.json"):
        assert (work / report).is_file(), report
    records = {(r.tool.split("-")[0], r.native_name): r for r in outcome.records}
    assert records[("nextpnr", logic)].used > 0
    assert any(r.tool == "yosys" and r.resource == "ff" and r.used > 0 for r in outcome.records)
    (fmax,) = [r for r in outcome.records if r.resource == "fmax_mhz"]
    assert fmax.clock == "clk" and fmax.met


def _synth_stat(backend: str, build_root: Path) -> dict:
    spec = load_spec("fpga-robotics:io:pwm", "synth_ice40", build_root=build_root / backend)
    outcome = run_build(spec, {**tool_environment(), "ROBOBENCH_YOSYS": backend})
    assert outcome.returncode == 0, outcome.log.read_text()[-3000:]
    return json.loads((REPOSITORY / spec.work_root / "yosys_stat.json").read_text())["modules"]


def test_both_yosys_backends_synthesize_the_same_netlist(tmp_path: Path) -> None:
    native, wasm = _synth_stat("pyosys", tmp_path), _synth_stat("yowasp", tmp_path)
    assert native == wasm
    (module,) = native.values()
    assert module["num_cells_by_type"]["SB_LUT4"] > 0


@pytest.mark.parametrize(("target", "part", "lut4", "ff", "bsram"), [
    ("tangnano20k", "GW2AR-LV18QN88C8/I7", 20736, 15552, 46),
    ("tangnano9k", "GW1NR-LV9QN88PC6/I5", 8640, 6480, 26),
])
def test_the_gowin_build_counts_in_the_families_units(target: str, part: str, lut4: int, ff: int, bsram: int,
                                                      tmp_path: Path) -> None:
    """The Tang Nano 20K's GW2AR-18 and the Tang Nano 9K's GW1NR-9 as their data sheets rate them; six LEDs and the
    clock are seven IOBs, and the clock nextpnr names by an inner net is the design's clk port."""
    spec = load_spec(DEMO, target, build_root=tmp_path)
    assert spec.part == part
    outcome = run_build(spec, tool_environment())
    assert outcome.returncode == 0, outcome.log.read_text()[-3000:]
    assert outcome.bitstream is not None and outcome.bitstream.suffix == ".fs"
    assert outcome.bitstream.stat().st_size > 10_000
    (fmax,) = [r for r in outcome.records if r.resource == "fmax_mhz"]
    assert fmax.clock == "clk" and fmax.met
    placed = {r.native_name: r for r in outcome.records if r.tool == "nextpnr-himbaechel-gowin"}
    assert (placed["LUT4"].resource, placed["LUT4"].unit, placed["LUT4"].available) == ("logic", "LUT4", lut4)
    assert (placed["DFF"].resource, placed["DFF"].unit, placed["DFF"].available) == ("ff", "FF", ff)
    assert (placed["BSRAM"].resource, placed["BSRAM"].unit, placed["BSRAM"].used) == ("bram", "BSRAM", 0)
    assert placed["BSRAM"].available == bsram and placed["BSRAM"].capacity_source == "rated"
    assert (placed["IOB"].resource, placed["IOB"].used) == ("io", 7)
    assert (placed["ALU"].resource, placed["ALU"].unit) == ("carry", "ALU")
    synthesized = [r for r in outcome.records if r.tool == "yosys" and r.resource == "ff"]
    assert sum(r.used for r in synthesized) == placed["DFF"].used, "every flip-flop yosys mapped is placed"
    assert {r.family for r in outcome.records} == {"Gowin"}


def test_the_nexus_build_leaves_a_bitstream_for_the_lifcl_40(tmp_path: Path) -> None:
    """edalize's oxide tool on the LIFCL-40: the launcher repairs yosys' carry-ins for nextpnr-nexus, prjoxide (the
    nextpnr-nexus wheel's) packs the routed .fasm into a bitstream whose VERIFY_ID command (0xE2) carries the
    LIFCL-40's JTAG IDCODE, 0x110F1043 in openFPGALoader's device table; the counts are the family's: eight LEDs
    and the clock are nine SEIO33 pins, and every flip-flop yosys mapped is placed."""
    spec = load_spec(DEMO, "crosslink_nx_evn", build_root=tmp_path)
    assert (spec.part, spec.family) == ("LIFCL-40-9BG400C", "Nexus")
    assert spec.work_root.name == "crosslink_nx_evn-oxide", "fusesoc's own name: a build by hand shares it"
    outcome = run_build(spec, tool_environment())
    assert outcome.returncode == 0, outcome.log.read_text()[-3000:]
    assert outcome.bitstream is not None and outcome.bitstream.suffix == ".bit"
    assert describe(outcome).endswith(f"(LIFCL-40-9BG400C): {outcome.bitstream}")
    bitstream = outcome.bitstream.read_bytes()
    assert bitstream.startswith(b"LSCC") and bytes.fromhex("e2000000110f1043") in bitstream[:256]
    placed = {r.native_name: r for r in outcome.records if r.tool == "nextpnr-nexus"}
    assert (placed["OXIDE_COMB"].resource, placed["OXIDE_COMB"].unit) == ("logic", "LUT4")
    assert (placed["OXIDE_EBR"].resource, placed["OXIDE_EBR"].available, placed["OXIDE_EBR"].used) == ("bram", 84, 0)
    assert (placed["SEIO33_CORE"].resource, placed["SEIO33_CORE"].used) == ("io", 9)
    synthesized = [r for r in outcome.records if r.tool == "yosys" and r.resource == "ff"]
    assert sum(r.used for r in synthesized) == placed["OXIDE_FF"].used
    (fmax,) = [r for r in outcome.records if r.resource == "fmax_mhz"]
    assert fmax.clock == "clk" and fmax.met and fmax.constraint_mhz == 12.0
    assert {r.family for r in outcome.records} == {"Nexus"}
    timed = {r.tool for r in outcome.records if r.resource == "seconds"}
    assert timed == {"yosys", "nextpnr-nexus", "prjoxide"}


def test_the_gatemate_build_is_placed_and_packed_by_its_hooks(tmp_path: Path) -> None:
    """edalize's generic yosys flow and the board core's post-build hooks, which the launcher completes from the
    EDAM and runs on the GateMate wheel: pins left to the placer, nine GPIOs, the counts in GateMate's units, and a
    bitstream that gmunpack reads back to every setting nextpnr wrote (the settings that are not all zeros)."""
    spec = load_spec(DEMO, "gatemate", build_root=tmp_path)
    assert (spec.part, spec.family, spec.flow) == ("CCGM1A1", "GateMate", "gatemate")
    outcome = run_build(spec, tool_environment())
    assert outcome.returncode == 0, outcome.log.read_text()[-3000:]
    placed = {r.native_name: r for r in outcome.records if r.tool == "nextpnr-himbaechel-gatemate"}
    assert (placed["CPE_LT"].resource, placed["CPE_LT"].unit) == ("logic", "CPE_LT")
    assert (placed["RAM_HALF"].resource, placed["RAM_HALF"].available, placed["RAM_HALF"].used) == ("bram", 64, 0)
    assert (placed["GPIO"].resource, placed["GPIO"].used) == ("io", 9)
    synthesized = [r for r in outcome.records if r.tool == "yosys" and r.resource == "ff"]
    assert sum(r.used for r in synthesized) == placed["CPE_FF"].used
    (fmax,) = [r for r in outcome.records if r.resource == "fmax_mhz"]
    assert fmax.clock == "clk" and fmax.met and fmax.constraint_mhz == 25.0
    work = REPOSITORY / spec.work_root
    assert outcome.bitstream == work / "gatemate.bit"
    unpacked = subprocess.run([find_program("yowasp-gmunpack"), "gatemate.bit", "unpacked.config"], cwd=work,
                              capture_output=True, text=True, env=tool_environment())
    assert unpacked.returncode == 0, unpacked.stderr
    written = gatemate_settings((work / "gatemate.config").read_text())
    assert len(written) > 1000 and gatemate_settings((work / "unpacked.config").read_text()) == written


def gatemate_settings(config: str) -> set[tuple[str, ...]]:
    """A GateMate textual configuration's settings that are not all zeros, each with the section it sits in."""
    section: tuple[str, ...] = ()
    settings = set()
    for words in map(str.split, config.splitlines()):
        if words and words[0].startswith("."):
            section = tuple(words)
        elif len(words) == 2 and words[1].strip("0"):
            settings.add((*section, *words))
    return settings


def test_the_intel_estimate_counts_m9k_blocks_no_fewer_than_the_frame_needs(tmp_path: Path) -> None:
    """yosys synth_intel for the Cyclone 10 LP's fabric, memories matched to M9K blocks by yosys' rules: the
    one-camera follower keeps 320 x 240 pixels of 12 bits, three a 36-bit word, 921600 bits: at least 100 blocks
    of 9216 bits. Logic elements, flip-flops and pins in the family's units, rated against the 10CL080."""
    spec = load_spec("fpga-robotics:apps:follower_1cam", "c10lp_yosys", build_root=tmp_path)
    assert (spec.part, spec.family, spec.flow) == ("10CL080YF484I7G", "Cyclone 10 LP", "yosys-intel")
    outcome = run_build(spec, tool_environment())
    assert outcome.returncode == 0, outcome.log.read_text()[-3000:]
    cells = {r.native_name: r for r in outcome.records if r.tool == "yosys" and r.resource != "seconds"}
    m9k = cells["$__M9K_ALTSYNCRAM_SINGLEPORT_FULL"]
    assert (m9k.resource, m9k.unit, m9k.available) == ("bram", "M9K", 305) and 100 <= m9k.used <= 110
    assert (cells["cycloneive_lcell_comb"].resource, cells["cycloneive_lcell_comb"].unit) == ("logic", "LE")
    assert (cells["dffeas"].resource, cells["dffeas"].used > 0) == ("ff", True)
    # 14 inputs and 27 outputs; the SCCB data line (inout) stays a tristate cell, not a pin buffer, in yosys' map
    assert (cells["cycloneive_io_ibuf"].used, cells["cycloneive_io_obuf"].used) == (14, 27)
    assert cells["cycloneive_io_obuf"].available == 289, "the F484 package's user I/O"
