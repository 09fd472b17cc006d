# SPDX-License-Identifier: MIT
"""uart_rx under Verilator at two clock/baud pairs (the Alhambra II's 12 MHz and the ULX3S's 25 MHz), behind a bench
that makes the clock."""

import pytest
from cocotb_run import BENCH_HDL, run_cocotb


@pytest.mark.parametrize(("clk_hz", "baud"), [(12_000_000, 115_200), (25_000_000, 9_600)])
def test_uart_rx(clk_hz: int, baud: int) -> None:
    run_cocotb("fpga-robotics:io:uart_rx", "uart_rx_bench", "tb_uart_rx", {"CLK_HZ": clk_hz, "BAUD": baud},
               extra_sources=[BENCH_HDL / "uart_rx_bench.v"])
