# SPDX-License-Identifier: MIT
"""The vga core under Verilator with real frame buffers: three 160x120 cameras at 4 bits per color (the ULX3S
trackers) and one 80x60 camera zoomed x4 at 2 bits, both with three pixels a buffer word (the library's), and two
160x120 cameras zoomed x2 with a pixel a word (the paper's architecture). Widths 160 and 80 are not multiples of
three, so lines start mid-word."""

import pytest
from cocotb_run import BENCH_HDL, SIM_BUILD, run_cocotb

from robobench.cores import hdl_sources


@pytest.mark.parametrize("parameters", [
    {"NCAM": 3, "WIDTH": 160, "HEIGHT": 120, "ZOOM_SHIFT": 0, "BPC": 4, "PIXELS_PER_WORD": 3, "CLOCK_NS": 40},
    {"NCAM": 1, "WIDTH": 80, "HEIGHT": 60, "ZOOM_SHIFT": 2, "BPC": 2, "PIXELS_PER_WORD": 3, "CLOCK_NS": 40},
    {"NCAM": 2, "WIDTH": 160, "HEIGHT": 120, "ZOOM_SHIFT": 1, "BPC": 4, "PIXELS_PER_WORD": 1, "CLOCK_NS": 40},
], ids=["3x160x120-4bit-packed", "1x80x60-zoom4-2bit-packed", "2x160x120-zoom2-pixel-words"])
def test_vga(parameters: dict[str, int]) -> None:
    dump = SIM_BUILD / "vga_bench" / "_".join(f"{k}{v}" for k, v in sorted(parameters.items())) / "screen.txt"
    dump.parent.mkdir(parents=True, exist_ok=True)
    run_cocotb("fpga-robotics:display:vga", "vga_bench", "tb_vga", parameters,
               extra_sources=[*hdl_sources("fpga-robotics:vision:frame_buffer"),
                              BENCH_HDL / "buffered_screen.v", BENCH_HDL / "vga_bench.v"],
               settings={"DUMP": dump}, plusargs=[f"+vga_dump={dump}"])
