# SPDX-License-Identifier: MIT
"""cocotb bench for uart_rx: real 8N1 byte streams at the configured baud with +-2 % rate error, glitches
shorter than a bit, and framing errors; every byte received equals the byte sent."""

from __future__ import annotations

import random

import cocotb
from bench_parameters import param, setting
from cocotb.triggers import ClockCycles, ReadOnly, RisingEdge, Timer
from serial_line import send_byte

CLK_HZ, BAUD = param("CLK_HZ"), param("BAUD")
BIT_NS = 1e9 / BAUD


async def start(dut) -> list[tuple[str, int]]:
    dut.rx.value = 1  # uart_rx_bench makes the clock
    dut.rst.value = 1
    await ClockCycles(dut.clk, 3)
    dut.rst.value = 0
    seen: list[tuple[str, int]] = []

    async def watch(signal, kind: str) -> None:  # woken by the pulses only, not every clock
        while True:
            await RisingEdge(signal)
            await ReadOnly()
            seen.append((kind, int(dut.data.value) if kind == "byte" else 0))

    cocotb.start_soon(watch(dut.valid, "byte"))
    cocotb.start_soon(watch(dut.error, "error"))
    return seen


@cocotb.test()
async def bytes_at_rate_error(dut) -> None:
    seen = await start(dut)
    rng = random.Random(int(setting("SEED", "5")))
    sent = []
    for rate_error in (-0.02, 0.0, 0.02):
        for _ in range(40):
            byte = rng.randrange(256)
            sent.append(byte)
            await send_byte(dut.rx, byte, BAUD, rate_error)
            gap = rng.choice([0, 0.2, 1, 3])  # back to back, or a gap
            if gap:
                await Timer(round(BIT_NS * gap), unit="ns")
    await Timer(round(2 * BIT_NS), unit="ns")
    assert seen == [("byte", b) for b in sent]


@cocotb.test()
async def glitches_and_framing_errors(dut) -> None:
    seen = await start(dut)
    for width in (0.1, 0.3, 0.45):  # shorter than half a bit: not a start bit
        dut.rx.value = 0
        await Timer(round(BIT_NS * width), unit="ns")
        dut.rx.value = 1
        await Timer(round(2 * BIT_NS), unit="ns")
    assert seen == []
    await send_byte(dut.rx, 0x5A, BAUD, stop=0)  # a low stop bit
    await Timer(round(2 * BIT_NS), unit="ns")
    await send_byte(dut.rx, 0xA5, BAUD)
    await Timer(round(2 * BIT_NS), unit="ns")
    assert seen == [("error", 0), ("byte", 0xA5)]
    dut.rst.value = 1  # reset in the middle of a byte: nothing comes out of it
    await send_byte(dut.rx, 0x33, BAUD)
    dut.rst.value = 0
    await Timer(round(2 * BIT_NS), unit="ns")
    assert seen == [("error", 0), ("byte", 0xA5)] and int(dut.valid.value) == 0
