# SPDX-License-Identifier: MIT
"""A bench that fails on purpose, for the waveform a failing bench leaves (test_failure_waveform.py): cores/io/pwm
with duty 0 is low, and this bench expects it high at the rising edge at FAIL_AT_NS."""

from __future__ import annotations

import cocotb
from cocotb.clock import Clock
from cocotb.triggers import ReadOnly, RisingEdge, Timer

PERIOD_NS = 10
FAIL_AT_NS = 100


@cocotb.test()
async def expects_the_wrong_level(dut) -> None:
    dut.rst.value = 1
    dut.duty.value = 0
    cocotb.start_soon(Clock(dut.clk, PERIOD_NS, unit="ns").start())
    await Timer(FAIL_AT_NS - PERIOD_NS // 2, unit="ns")
    dut.rst.value = 0
    await RisingEdge(dut.clk)
    await ReadOnly()
    assert dut.pwm_out.value == 1, "pwm_out is low (this bench expects it high on purpose)"
