# SPDX-License-Identifier: MIT
"""The dvi core under Verilator behind the vga core, decoded from the serial TMDS lanes (tb_dvi): a 1-camera 80x60
screen zoomed x4, three pixels a word; the nightly run (ROBOBENCH_SWEEP=1) adds three 160x120 cameras (the vga
bench covers the layouts; this one, the link)."""

import os

import imageio.v3 as imageio
import numpy as np
import pytest
from cocotb_run import BENCH_HDL, SIM_BUILD, run_cocotb

from repository import REPOSITORY
from robobench.cores import hdl_sources

# The README's picture of the link: the first 1x80x60 case's decoded frame, which each run must reproduce exactly.
SHOWN = REPOSITORY / "docs" / "dvi_decoded_frame.png"


@pytest.mark.parametrize("parameters", [
    {"NCAM": 1, "WIDTH": 80, "HEIGHT": 60, "ZOOM_SHIFT": 2, "PIXELS_PER_WORD": 3, "FAST_NS": 8},
    *([{"NCAM": 3, "WIDTH": 160, "HEIGHT": 120, "ZOOM_SHIFT": 0, "PIXELS_PER_WORD": 3, "FAST_NS": 8}]
      if os.environ.get("ROBOBENCH_SWEEP") == "1" else []),
], ids=lambda p: f"{p['NCAM']}x{p['WIDTH']}x{p['HEIGHT']}-zoom{1 << p['ZOOM_SHIFT']}")
def test_dvi(parameters: dict[str, int]) -> None:
    dump = SIM_BUILD / "dvi_bench" / "_".join(f"{k}{v}" for k, v in sorted(parameters.items())) / "lanes.hex"
    dump.parent.mkdir(parents=True, exist_ok=True)
    picture = dump.with_name("decoded_frame.png")
    run_cocotb("fpga-robotics:display:vga", "dvi_bench", "tb_dvi", parameters,
               extra_sources=[*hdl_sources("fpga-robotics:vision:frame_buffer"),
                              *hdl_sources("fpga-robotics:display:dvi"),
                              BENCH_HDL / "buffered_screen.v", BENCH_HDL / "dvi_bench.v"],
               settings={"DUMP": dump, "PICTURE": picture}, plusargs=[f"+dvi_dump={dump}"])
    if parameters["NCAM"] == 1:
        assert np.array_equal(imageio.imread(picture), imageio.imread(SHOWN)), f"{SHOWN} is not this frame"
