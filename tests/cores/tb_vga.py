# SPDX-License-Identifier: MIT
"""cocotb bench for the vga core (through tests/cores/hdl/vga_bench.v): two full frames recorded from the pins,
every sync and porch edge counted against the 640x480@60 standard, and the picture, located by the syncs alone,
compared pixel for pixel with models/display.render of the same frame buffers and results (screen_checks)."""

from __future__ import annotations

from pathlib import Path

import cocotb
import numpy as np
from bench_parameters import param, setting
from screen_checks import check_frames, show_two_frames

# CLOCK_NS: the period of the pixel clock the bench makes itself (40: 25 MHz)
NCAM, WIDTH, HEIGHT, ZOOM_SHIFT, BPC, PIXELS_PER_WORD, CLOCK_NS = (
    param(n) for n in ("NCAM", "WIDTH", "HEIGHT", "ZOOM_SHIFT", "BPC", "PIXELS_PER_WORD", "CLOCK_NS"))
DUMP = Path(setting("DUMP"))


@cocotb.test()
async def two_frames_timing_and_picture(dut) -> None:
    content = await show_two_frames(dut, NCAM, WIDTH, HEIGHT, PIXELS_PER_WORD, CLOCK_NS)
    table = np.loadtxt(DUMP, dtype=np.int64)
    hsync, vsync, rgb = table[:, 0], table[:, 1], table[:, 2:5]
    check_frames(hsync, vsync, rgb, content.expected(ZOOM_SHIFT, BPC))
