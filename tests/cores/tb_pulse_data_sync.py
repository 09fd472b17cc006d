# SPDX-License-Identifier: MIT
"""cocotb bench for pulse_data_sync, from its header's contract: each src_valid pulse arrives once as a dst_valid
pulse with the data it came with, when the data holds for 4 destination edges after it and pulses are that far
apart (tested at that spacing and above); after a reset of both sides nothing arrives; and the hazard the header
documents: a source reset alone flips the toggle back, which the destination takes for a pulse."""

from __future__ import annotations

import math
import random

import cocotb
from bench_parameters import param, setting
from cocotb.clock import Clock
from cocotb.triggers import ClockCycles, FallingEdge, ReadOnly, RisingEdge, Timer

BITS = param("BITS")
SRC_NS, DST_NS, SEED = (int(setting(name)) for name in ("SRC_NS", "DST_NS", "SEED"))
# The header's spacing, in source cycles: 4 destination edges, rounded up, plus the source edge of the pulse.
SPACING = math.ceil(4 * DST_NS / SRC_NS) + 1


class Bench:
    def __init__(self, dut) -> None:
        self.dut = dut
        cocotb.start_soon(Clock(dut.src_clk, SRC_NS, unit="ns").start())
        cocotb.start_soon(Clock(dut.dst_clk, DST_NS, unit="ns").start())
        self.arrived: list[int] = []
        dut.src_valid.value = 0
        dut.src_data.value = 0

    async def reset(self, source: bool = True, destination: bool = True) -> None:
        dut = self.dut
        dut.src_rst.value = int(source)
        dut.dst_rst.value = int(destination)
        await Timer(4 * max(SRC_NS, DST_NS), unit="ns")
        await FallingEdge(dut.src_clk)
        dut.src_rst.value = 0
        dut.dst_rst.value = 0

    async def watch(self) -> None:
        dut = self.dut
        while True:
            await RisingEdge(dut.dst_clk)
            await ReadOnly()
            if dut.dst_valid.value:
                self.arrived.append(int(dut.dst_data.value))

    async def pulse(self, data: int, hold_cycles: int) -> None:
        dut = self.dut
        await FallingEdge(dut.src_clk)
        dut.src_data.value = data
        dut.src_valid.value = 1
        await FallingEdge(dut.src_clk)
        dut.src_valid.value = 0
        await ClockCycles(dut.src_clk, hold_cycles)  # the data holds, then may change with the next pulse

    async def drain(self) -> None:
        await Timer(8 * DST_NS + 4 * SRC_NS, unit="ns")


@cocotb.test()
async def every_pulse_arrives_once_with_its_data(dut) -> None:
    bench = Bench(dut)
    await bench.reset()
    await bench.drain()
    assert int(dut.dst_valid.value) == 0 and int(dut.dst_data.value) == 0, "after reset: low, zero"
    cocotb.start_soon(bench.watch())
    rng = random.Random(SEED)
    sent = [rng.randrange(1 << BITS) for _ in range(60)]
    for index, data in enumerate(sent):
        await bench.pulse(data, SPACING if index % 3 == 0 else rng.randint(SPACING, 3 * SPACING))
    await bench.drain()
    assert bench.arrived == sent, f"sent {sent}, arrived {bench.arrived}"


@cocotb.test()
async def a_reset_of_both_sides_sends_nothing(dut) -> None:
    bench = Bench(dut)
    await bench.reset()
    cocotb.start_soon(bench.watch())
    await bench.pulse(0x5A, SPACING)  # the toggle is 1 now
    await bench.drain()
    await bench.reset()
    await bench.drain()
    assert bench.arrived == [0x5A], bench.arrived
    assert int(dut.dst_data.value) == 0, "the destination's data is cleared by its reset"


@cocotb.test()
async def a_source_reset_alone_is_taken_for_a_pulse(dut) -> None:
    """The documented hazard, so that a change to it is seen: after an odd number of pulses the toggle is 1 and a
    source reset alone brings it to 0, a change the destination reports; after an even number it is already 0."""
    bench = Bench(dut)
    await bench.reset()
    cocotb.start_soon(bench.watch())
    await bench.pulse(0x11, SPACING)
    await bench.pulse(0x22, SPACING)
    await bench.drain()
    await bench.reset(destination=False)  # even: no change of the toggle
    await bench.drain()
    assert bench.arrived == [0x11, 0x22], bench.arrived
    await bench.pulse(0x33, SPACING)
    await bench.drain()
    dut.src_data.value = 0x44
    await bench.reset(destination=False)  # odd: the toggle falls, the destination samples src_data
    await bench.drain()
    assert bench.arrived == [0x11, 0x22, 0x33, 0x44], bench.arrived
