# SPDX-License-Identifier: MIT
"""Smoke test of the self_balancing app's top level: a recorded-style tilt trace sent over the serial line at the
configured baud makes both motors' direction and PWM duty follow the app's law (models/control.balance_law: the PD
law with the app's gains on a set point its speed loop leans, saturated at full PWM)."""

from __future__ import annotations

import cocotb
from bench_parameters import param
from cocotb.clock import Clock
from cocotb.triggers import ClockCycles, FallingEdge, ReadOnly, RisingEdge, Timer
from serial_line import send_byte

from models.control import balance_law
from models.imu_serial import balancing_trace

CLK_HZ, BAUD, PWM_HZ = param("CLK_HZ"), param("BAUD"), param("PWM_HZ")
KP, KD, SHIFT, SETPOINT = param("KP"), param("KD"), param("SHIFT"), param("SETPOINT")
SPEED_LOOP, SPEED_SHIFT, LEAN_SHIFT = param("SPEED_LOOP"), param("SPEED_SHIFT"), param("LEAN_SHIFT")
PERIOD = CLK_HZ // PWM_HZ


async def one_period(dut) -> tuple[list[int], list[int]]:
    """High cycles of each motor's PWM over one period, and each motor's direction at its end."""
    highs = [0, 0]
    for _ in range(PERIOD):
        await RisingEdge(dut.clk)
        await ReadOnly()
        pwm = int(dut.motor_pwm.value)
        highs[0] += pwm & 1
        highs[1] += pwm >> 1
    direction = int(dut.motor_dir.value)
    await FallingEdge(dut.clk)  # out of the read-only phase before the line is driven again
    return highs, [direction & 1, direction >> 1]


@cocotb.test()
async def drive_follows_the_pd_law(dut) -> None:
    cocotb.start_soon(Clock(dut.clk, 2 * round(1e12 / CLK_HZ / 2), unit="ps").start())
    dut.imu_rx.value = 1
    await ClockCycles(dut.clk, 10)
    byte_ns = round(10e9 / BAUD)
    trace = balancing_trace(40, seed=8)
    drives = balance_law(trace, SETPOINT, KP, KD, SHIFT, PERIOD, SPEED_SHIFT, LEAN_SHIFT, bool(SPEED_LOOP))
    assert min(drives) < 0 < max(drives), "the trace drives both ways"
    for (integer, decimal), drive in zip(trace, drives, strict=True):
        await Timer(4 * byte_ns, unit="ns")  # the silence between samples that frames them
        await send_byte(dut.imu_rx, integer, BAUD)
        await send_byte(dut.imu_rx, decimal, BAUD)
        await ClockCycles(dut.clk, 2 * PERIOD + 64)  # the new duty takes over at a period start
        highs, direction = await one_period(dut)
        assert highs == [min(abs(drive), PERIOD)] * 2, (integer, decimal, drive)
        assert direction == [int(drive >= 0)] * 2, (integer, decimal, drive)
