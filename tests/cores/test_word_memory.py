# SPDX-License-Identifier: MIT
"""word_memory under Verilator, on its own, in each of its layouts: rows of 9-bit slices with a full-width rest
(the 320x240 buffer's shape, scaled down), rows only in a width that is not a multiple of 9, and one memory of full
width. The rest alone is the 80x60 frame's layout (1600 words, less than a row), which test_vga reads back."""

import pytest
from cocotb_run import run_cocotb


@pytest.mark.parametrize("parameters", [
    {"WORDS": 100, "WIDTH": 36, "SLICE_WORDS": 16},
    {"WORDS": 48, "WIDTH": 20, "SLICE_WORDS": 16},
    {"WORDS": 40, "WIDTH": 12, "SLICE_WORDS": 0},
], ids=["rows and rest", "rows only, 20 bits", "one memory"])
def test_word_memory(parameters: dict[str, int]) -> None:
    run_cocotb("fpga-robotics:vision:frame_buffer", "word_memory", "tb_word_memory", parameters)
