# SPDX-License-Identifier: MIT
"""detect_decide under Verilator, on its own, with its thresholds and centred tolerance varied: the published
160x120 set (128 doubling to 8192, CENTER_SHIFT 3) and an uneven one with two equal thresholds and a wide
tolerance (CENTER_SHIFT 1), narrower bins."""

import pytest
from cocotb_run import run_cocotb

SETS = {
    "published 160x120": {"BW": 12, "CW": 15, "CENTER_SHIFT": 3,
                          **{f"PROX_T{k + 1}": 128 << k for k in range(7)}},
    "uneven, wide tolerance": {"BW": 10, "CW": 13, "CENTER_SHIFT": 1,
                               **{f"PROX_T{k + 1}": t for k, t in enumerate((5, 9, 30, 31, 200, 200, 3000))}},
}


@pytest.mark.parametrize("name", SETS)
def test_detect_decide(name: str) -> None:
    run_cocotb("fpga-robotics:vision:detect_decide", "detect_decide", "tb_detect_decide", SETS[name])
