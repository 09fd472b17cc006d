# SPDX-License-Identifier: MIT
"""A design too big for its part is a result: `robobench run` exits 0, the build list says "does not fit" with
what nextpnr's own utilisation printed (checked against the block RAM cells yosys mapped), and, since the design's
frame size is the SCALE parameter, the largest frame that fits, found past a smaller frame that does not fit
either; the verdict reads from a real Gowin log too."""

from __future__ import annotations

import json
from pathlib import Path

from cli_runner import robobench

from robobench.build import FRAME_SIZES
from robobench.parsers.nextpnr import does_not_fit
from robobench.schema import BUILDS, read_table
from robobench.taxonomy import OPEN_FLOW

FIXTURES = Path(__file__).parents[1] / "fixtures" / "reports" / "nextpnr"
# A frame buffer of 12-bit pixels, 640x480 / SCALE squared, each read as it is rewritten, read out to one LED. In
# the Alhambra II's iCE40 (nextpnr places on a die of 32 RAM4K blocks, 4 Kbit each) 320x240 needs about 225 blocks
# and 160x120 57, so the search goes on to 80x60, 15 blocks. (On a Gowin part the frame that fits took nextpnr 15 to
# 20 s, routing its address nets over the long-wire segments; the iCE40 places and routes it in 2.)
RTL = """module frame_hog #(parameter integer SCALE = 2) (input wire clk, output wire [5:0] led);
    localparam integer DEPTH = (640 / SCALE) * (480 / SCALE);
    localparam integer AW = $clog2(DEPTH);
    reg [11:0] frame [0:DEPTH - 1];
    reg [AW-1:0] at = 0;
    reg [11:0] q = 0;
    always @(posedge clk) begin
        at <= at == DEPTH - 1 ? 0 : at + 1'b1;
        q <= frame[at];
        frame[at] <= at[11:0] ^ at[AW-1:AW-12];
    end
    assign led = {5'b0, ^q};
endmodule
"""
CORE = """CAPI=2:
name: me:demo:frame_hog:1.0.0
filesets:
  rtl:
    files: [frame_hog.v]
    file_type: verilogSource
  board:
    depend: [fpga-robotics:board:alhambra2]
targets:
  alhambra2:
    filesets: [rtl, board]
    toplevel: frame_hog
    parameters: [SCALE=2]
    flow: icestorm
    flow_options:
      nextpnr_options: [--hx4k, --package, tq144, --freq, "12"]
parameters:
  SCALE:
    datatype: int
    description: Frame size divider from 640x480
    paramtype: vlogparam
"""


def test_a_real_log_that_ran_out_of_bsram() -> None:
    """follower_1cam with its VGA view at 320x240 on the Tang Nano 20K (the tangnano20k_vga target): nextpnr
    printed 'BSRAM: 57/ 46 123%' and stopped with no BEL left for a 'DP' cell."""
    text = (FIXTURES / "nextpnr-himbaechel-gowin-0.11.1_gw2ar18_follower_1cam_vga_nextpnr.log").read_text()
    assert does_not_fit(text) == "needs 57 of 46 BSRAM"
    finished = (FIXTURES / "nextpnr-ecp5-0.11.1_lfe5u85f_fpga-robotics-2cam_nextpnr.log").read_text()
    assert does_not_fit(finished) is None, "a log that placed everything has no verdict"


def test_a_design_too_big_is_a_verdict_with_the_largest_frame_that_fits(tmp_path: Path) -> None:
    library = tmp_path / "mylib" / "frame_hog"
    library.mkdir(parents=True)
    (library / "frame_hog.core").write_text(CORE)
    (library / "frame_hog.v").write_text(RTL)
    reports = tmp_path / "reports"
    said = robobench("run", "--cores-root", str(tmp_path / "mylib"), "--core", "frame_hog", "--reports",
                     str(reports), "--store", str(reports / "store.csv"), "--rebuild", "--results-only")
    assert said.returncode == 0, said.stdout + said.stderr
    (build,) = read_table(reports / "builds.csv", BUILDS).itertuples(index=False)
    assert build.status == "does not fit", build
    stat = json.loads((Path(build.log).with_suffix("") / "yosys_stat.json").read_text())
    (cells,) = [module["num_cells_by_type"] for module in stat["modules"].values()]
    mapped = sum(count for cell, count in cells.items() if OPEN_FLOW.get(cell, ("",))[0] == "bram")
    assert mapped > 32, cells
    assert build.reason == f"needs {mapped} of 32 ICESTORM_RAM; fits at SCALE=8, {FRAME_SIZES[8]}"
    assert f"does not fit: frame_hog for alhambra2 (iCE40HX4K-TQ144) needs {mapped} of 32" in said.stdout
    assert "does not fit: frame_hog for alhambra2" in (reports / "results.md").read_text()
    work = Path(build.log).with_suffix("")
    halved = (work.parent / f"{work.name}_SCALE4" / "next.log").read_text()
    assert does_not_fit(halved) == "needs 57 of 32 ICESTORM_RAM", "160x120 was tried first, and did not fit"
    read = robobench("parse", str(work.relative_to(work.parents[2])))
    assert read.returncode == 0, read.stderr
    assert f"{work.name}: does not fit: needs {mapped} of 32 ICESTORM_RAM" in read.stderr, "a walk says so, no error"
    trial = robobench("parse", str(work.parent.relative_to(work.parents[2])))  # the trials' directories too
    assert trial.returncode == 0, trial.stderr
    assert f"{work.name}_SCALE4: does not fit: needs 57 of 32 ICESTORM_RAM" in trial.stderr
