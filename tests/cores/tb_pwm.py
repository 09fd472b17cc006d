# SPDX-License-Identifier: MIT
"""cocotb bench for cores/io/pwm. The expectations come from the module's contract, not its code:
each PERIOD-cycle period is high for exactly min(duty, PERIOD) cycles, high first, with duty sampled
at the start of the period; the output is low in reset and rises on the second edge after it."""

from __future__ import annotations

import random

import cocotb
from bench_parameters import param, setting
from cocotb.clock import Clock
from cocotb.triggers import FallingEdge, ReadOnly, RisingEdge

WIDTH, PERIOD = param("WIDTH"), param("PERIOD")
MAX_DUTY = (1 << WIDTH) - 1


def expected_high_cycles(duty: int) -> int:
    return min(duty, PERIOD)


async def reset(dut, duty: int, cycles: int = 3) -> None:
    """Hold reset for `cycles` edges with `duty` applied, then release it. Inputs change on falling
    edges, so each rising edge sees the value written before it."""
    await FallingEdge(dut.clk)
    dut.rst.value = 1
    dut.duty.value = duty
    for _ in range(cycles):
        await FallingEdge(dut.clk)
    dut.rst.value = 0


async def sample(dut, cycles: int) -> list[int]:
    """The output after each of the next `cycles` rising edges."""
    values = []
    for _ in range(cycles):
        await RisingEdge(dut.clk)
        await ReadOnly()
        values.append(int(dut.pwm_out.value))
    return values


def start_clock(dut) -> None:
    cocotb.start_soon(Clock(dut.clk, 10, unit="ns").start())


@cocotb.test()
async def reset_value(dut) -> None:
    """Low throughout reset even at 100 % duty; after release low for one edge, then high."""
    start_clock(dut)
    dut.rst.value = 1
    dut.duty.value = MAX_DUTY
    during_reset = await sample(dut, 5)
    assert during_reset == [0] * 5, f"output in reset: {during_reset}"
    await FallingEdge(dut.clk)
    dut.rst.value = 0
    after = await sample(dut, 3)
    assert after == [0, 1, 1], f"first edges after reset: {after}"


@cocotb.test()
async def exact_duty(dut) -> None:
    """For 0, 1, mid, max-1 and max: every period has exactly min(duty, PERIOD) high cycles, first."""
    start_clock(dut)
    for duty in sorted({0, 1, PERIOD // 2, MAX_DUTY - 1, MAX_DUTY}):
        await reset(dut, duty)
        await sample(dut, 1)  # the edge that starts the first period; the output follows one edge later
        trace = await sample(dut, 3 * PERIOD)
        high = expected_high_cycles(duty)
        for period in range(3):
            window = trace[period * PERIOD:(period + 1) * PERIOD]
            want = [1] * high + [0] * (PERIOD - high)
            assert window == want, f"duty {duty}, period {period}: {sum(window)} high of {PERIOD}, want {high}"


@cocotb.test()
async def duty_sampled_per_period(dut) -> None:
    """Duty changes at random cycles; each period shows the duty present at its start, no runt pulses."""
    start_clock(dut)
    seed = int(setting("SEED", "2026"))
    rng = random.Random(seed)
    dut._log.info("seed %s", seed)
    await reset(dut, 0)
    periods = 12
    duty_at_start = []
    outputs = []
    duty = 0
    # Edge 1 after reset starts period 0; period k starts at edge 1 + k*PERIOD; outputs lag one edge.
    for edge in range(1, periods * PERIOD + 2):
        if edge > 1:
            await FallingEdge(dut.clk)
        if rng.random() < 0.3:
            duty = rng.randint(0, MAX_DUTY)
            dut.duty.value = duty
        if (edge - 1) % PERIOD == 0:
            duty_at_start.append(duty)
        await RisingEdge(dut.clk)
        await ReadOnly()
        outputs.append(int(dut.pwm_out.value))
    for period in range(periods):
        window = outputs[1 + period * PERIOD:1 + (period + 1) * PERIOD]
        high = expected_high_cycles(duty_at_start[period])
        assert window == [1] * high + [0] * (PERIOD - high), (
            f"period {period}: duty {duty_at_start[period]} at its start, output {window}"
        )


@cocotb.test()
async def period_end_marks_each_edge_that_samples_duty(dut) -> None:
    """period_end is high before edge 1 after reset and every PERIOD edges after, the edges that start a period
    (when duty is sampled), and low before every other edge."""
    start_clock(dut)
    await reset(dut, 0)
    seen = []
    for _ in range(3 * PERIOD + 1):  # before edges 1 .. 3*PERIOD+1
        await ReadOnly()
        seen.append(int(dut.period_end.value))
        await RisingEdge(dut.clk)
        await FallingEdge(dut.clk)
    assert seen == [1 if k % PERIOD == 0 else 0 for k in range(3 * PERIOD + 1)], seen
