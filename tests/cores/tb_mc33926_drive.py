# SPDX-License-Identifier: MIT
"""cocotb bench for mc33926_drive: for signed commands across the range (0, +-1, +-full scale, beyond it, the most
negative), dir is the sign and every PWM period is high for min(|cmd|, PERIOD) cycles; reset stops the motor. A
reversal at any phase of a period is checked cycle by cycle against a model of the header's timing: dir changes
only where a period of the output begins, together with the duty of the new sign."""

from __future__ import annotations

import cocotb
from bench_parameters import param
from cocotb.clock import Clock
from cocotb.triggers import ClockCycles, FallingEdge, ReadOnly, RisingEdge

CLK_HZ, PWM_HZ, WIDTH = param("CLK_HZ"), param("PWM_HZ"), param("WIDTH")
PERIOD = CLK_HZ // PWM_HZ
LOWEST, HIGHEST = -(1 << (WIDTH - 1)), (1 << (WIDTH - 1)) - 1


async def high_cycles(dut, cycles: int) -> int:
    count = 0
    for _ in range(cycles):
        await RisingEdge(dut.clk)
        await ReadOnly()
        count += int(dut.pwm_out.value)
    return count


@cocotb.test()
async def commands_to_direction_and_duty(dut) -> None:
    cocotb.start_soon(Clock(dut.clk, 2 * round(1e12 / CLK_HZ / 2), unit="ps").start())
    dut.rst.value = 1
    dut.cmd.value = HIGHEST
    await ClockCycles(dut.clk, 3)
    await ReadOnly()
    assert (int(dut.pwm_out.value), int(dut.dir.value)) == (0, 1), "reset: stopped, forward"
    await FallingEdge(dut.clk)
    dut.rst.value = 0
    commands = [0, 1, -1, PERIOD // 3, -PERIOD // 2, PERIOD - 1, PERIOD, -PERIOD, HIGHEST, LOWEST, 0]
    for cmd in commands:
        await FallingEdge(dut.clk)
        dut.cmd.value = cmd
        await ClockCycles(dut.clk, 2 * PERIOD + 2)  # the new duty has taken a whole period
        await ReadOnly()
        assert int(dut.dir.value) == (1 if cmd >= 0 else 0), cmd
        assert await high_cycles(dut, PERIOD) == min(abs(cmd), PERIOD), cmd


class DriveModel:
    """The header's contract, cycle by cycle: the command is registered (duty and sign); the modulator samples
    both at the edge that ends a period and shows them from the edge after, when dir changes too."""

    def __init__(self) -> None:
        self.count, self.sampled, self.out = PERIOD - 1, 0, 0
        self.duty, self.forward, self.forward_sampled, self.dir = 0, 1, 1, 1

    def edge(self, cmd: int) -> tuple[int, int]:
        period_end = self.count == PERIOD - 1
        self.out, self.dir = int(self.count < self.sampled), self.forward_sampled
        if period_end:
            self.count, self.sampled, self.forward_sampled = 0, self.duty, self.forward
        else:
            self.count += 1
        self.duty, self.forward = min(abs(cmd), PERIOD), int(cmd >= 0)
        return self.dir, self.out


@cocotb.test()
async def a_reversal_never_drives_the_old_duty_the_new_way(dut) -> None:
    cocotb.start_soon(Clock(dut.clk, 2 * round(1e12 / CLK_HZ / 2), unit="ps").start())
    dut.rst.value = 1
    dut.cmd.value = 0
    await ClockCycles(dut.clk, 3)
    await FallingEdge(dut.clk)
    dut.rst.value = 0
    model = DriveModel()
    # Full speed forward, then a reversal to a third of full scale at several phases of a period, and back.
    schedule = [(PERIOD, 2 * PERIOD + 7), (-PERIOD // 3, 2 * PERIOD + PERIOD // 2), (PERIOD // 2, 3 * PERIOD - 1),
                (-PERIOD, 2 * PERIOD + 1), (0, 2 * PERIOD)]
    trace = []
    for cmd, cycles in schedule:
        for _ in range(cycles):
            dut.cmd.value = cmd
            await RisingEdge(dut.clk)
            await ReadOnly()
            seen = (int(dut.dir.value), int(dut.pwm_out.value))
            assert seen == model.edge(cmd), f"cycle {len(trace)} (command {cmd}): dir, pwm {seen}"
            trace.append(seen)
            await FallingEdge(dut.clk)
    # And so, as a property of the trace: within each period of the output, one direction.
    start = next(i for i, (_, out) in enumerate(trace) if out)  # the first period the output shows
    for first in range(start, len(trace) - PERIOD, PERIOD):
        assert len({d for d, _ in trace[first:first + PERIOD]}) == 1, f"dir changes inside the period at {first}"
