# SPDX-License-Identifier: MIT
"""color_detect under Verilator: 300 random scenes at 64x48 and 10 at each real frame size (a sweep of
ten times as many with ROBOBENCH_SWEEP=1), and 60 at 64x48 with every threshold changed, results exactly equal to
the Python model."""

import pytest
from bench_parameters import SWEEP
from cocotb_run import BENCH_HDL, run_cocotb

BENCH = [BENCH_HDL / "word_player.v", BENCH_HDL / "color_detect_bench.v"]  # the stream played from a file


@pytest.mark.parametrize(("width", "height", "scenes"), [(64, 48, 300), (320, 240, 10), (160, 120, 10), (80, 60, 10)])
def test_color_detect(width: int, height: int, scenes: int) -> None:
    run_cocotb("fpga-robotics:vision:color_detect", "color_detect_bench", "tb_color_detect",
               {"WIDTH": width, "HEIGHT": height},
               settings={"SCENES": scenes * SWEEP, "SEED": width * 1000 + height}, extra_sources=BENCH)


def test_color_detect_with_its_thresholds_changed() -> None:
    """Another pixel rule (HIGH 12, LOW 3), uneven proximity thresholds and a wider centred tolerance: the core
    passes each to its parts, and the model with the same values agrees."""
    thresholds = {f"PROX_T{k + 1}": t for k, t in enumerate((3, 20, 21, 90, 300, 900, 2000))}
    run_cocotb("fpga-robotics:vision:color_detect", "color_detect_bench", "tb_color_detect",
               {"WIDTH": 64, "HEIGHT": 48, "GIVEN": 1, "HIGH": 12, "LOW": 3, "CENTER_SHIFT": 2, **thresholds},
               settings={"SCENES": 60 * SWEEP, "SEED": 4}, extra_sources=BENCH)
