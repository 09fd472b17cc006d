# SPDX-License-Identifier: MIT
"""cocotb benches for the self-balancing chain's angle_rx (real serial streams: +-2 % baud error, glitches,
lost, corrupted and extra bytes; the samples out are known by construction) and pd_ctrl (a recorded-style
tilt trace against models/control.pd_law)."""

from __future__ import annotations

import random

import cocotb
from bench_parameters import param, setting
from cocotb.clock import Clock
from cocotb.triggers import ClockCycles, FallingEdge, ReadOnly, RisingEdge, Timer
from serial_line import send_byte

from models.control import pd_law
from models.imu_serial import balancing_trace

CLK_HZ = param("CLK_HZ", 12_000_000)
BAUD = param("BAUD", 115_200)
BIT_NS = 1e9 / BAUD
BYTE_NS = 10 * BIT_NS
SAMPLES = int(setting("SAMPLES", "240"))  # angle samples in the stream


async def clock(dut) -> None:
    cocotb.start_soon(Clock(dut.clk, 2 * round(1e12 / CLK_HZ / 2), unit="ps").start())


async def idle(rx, byte_times: float, glitch: bool = False) -> None:
    """Line high for a while, with an optional glitch shorter than half a bit in the middle of it."""
    if byte_times <= 0:
        return
    half = round(BYTE_NS * byte_times / 2)
    await Timer(half, unit="ns")
    if glitch:
        rx.value = 0
        await Timer(round(BIT_NS * 0.3), unit="ns")
        rx.value = 1
    await Timer(half, unit="ns")


@cocotb.test()
async def angle_stream_with_damage(dut) -> None:  # on angle_rx_bench, which makes its clock
    dut.rx.value = 1
    dut.rst.value = 1
    await ClockCycles(dut.clk, 3)
    dut.rst.value = 0
    received: list[tuple[int, int]] = []

    async def collect() -> None:
        while True:
            await RisingEdge(dut.angle_valid)
            await ReadOnly()
            received.append((int(dut.angle_int.value), int(dut.angle_dec.value)))

    cocotb.start_soon(collect())
    rng = random.Random(21)
    trace = balancing_trace(SAMPLES, seed=3)
    trace[:3] = [(0, 0), (255, 100), (100, 100)]  # the extremes, and an integer byte that looks decimal
    await send_byte(dut.rx, 45, BAUD)  # the tail of a sample cut by reset: needs a silence first, taken as nothing
    expected = []
    kinds = ["lost integer", "lost decimal", "bad stop", "decimal over 100", "extra byte"]
    damaged = set()
    for k, (integer, decimal) in enumerate(trace):
        rate_error = (-0.02, 0.0, 0.02)[k % 3]
        await idle(dut.rx, rng.uniform(3.6, 8), glitch=rng.random() < 0.3)
        damage = rng.choice(["none"] * 6 + kinds) if k > 3 else "none"
        damaged.add(damage)
        if damage != "lost integer":
            await send_byte(dut.rx, integer, BAUD, rate_error, stop=0 if damage == "bad stop" else 1)
        await idle(dut.rx, rng.choice([0, 0, 0.5, 1.0]))  # within a sample: back to back or nearly
        if damage != "lost decimal":
            second = rng.randrange(101, 256) if damage == "decimal over 100" else decimal
            await send_byte(dut.rx, second, BAUD, rate_error)
        if damage == "extra byte":
            await send_byte(dut.rx, rng.randrange(101), BAUD, rate_error)
        if damage in ("none", "extra byte"):
            expected.append((integer, decimal))
    await idle(dut.rx, 4)
    assert received == expected
    assert len(expected) > SAMPLES // 3 and damaged >= set(kinds), (len(expected), damaged)


def pd_model(trace: list[tuple[int, int]], setpoint: int, kp: int, kd: int) -> list[int]:
    limit = param("LIMIT", (1 << (param("OW", 16) - 1)) - 1)
    return pd_law(trace, setpoint, kp, kd, param("SHIFT", 4), limit)


async def pd_reset(dut) -> None:
    await FallingEdge(dut.clk)
    dut.rst.value = 1
    dut.angle_valid.value = 0
    await ClockCycles(dut.clk, 2)
    await FallingEdge(dut.clk)
    dut.rst.value = 0


async def pd_sample(dut, integer: int, decimal: int) -> int:
    """Present one sample; the output must come 2 * GW + 4 edges later; returns it."""
    await FallingEdge(dut.clk)
    dut.angle_int.value, dut.angle_dec.value, dut.angle_valid.value = integer, decimal, 1
    await FallingEdge(dut.clk)
    dut.angle_valid.value = 0
    dut.angle_int.value, dut.angle_dec.value = random.randrange(256), random.randrange(128)  # only sampled once
    await ClockCycles(dut.clk, 2 * param("GW", 12) + 4, rising=True)
    await ReadOnly()
    assert int(dut.u_valid.value) == 1, "u_valid not 2 * GW + 4 edges after the sample"
    return dut.u.value.to_signed()


@cocotb.test()
async def pd_follows_the_model(dut) -> None:
    await clock(dut)
    gain_bits = param("GW", 12)
    top = (1 << (gain_bits - 1)) - 1
    rng = random.Random(5)
    gains = [(top // 3, top // 2), (-top // 4, top), (top, -top - 1), (-top - 1, 0), (0, 0), (1, -1)]
    for run, (kp, kd) in enumerate(gains):
        await pd_reset(dut)
        setpoint = rng.choice([9000, 0, 25600, 65535, rng.randrange(65536)])
        dut.setpoint.value, dut.kp.value, dut.kd.value = setpoint, kp, kd
        trace = balancing_trace(120, seed=run)
        got = [await pd_sample(dut, *pair) for pair in trace]
        assert got == pd_model(trace, setpoint, kp, kd), (kp, kd, setpoint)


@cocotb.test()
async def pd_sample_during_computation_restarts(dut) -> None:
    """A sample arriving mid-computation replaces the old one: one output, for the new sample, whose D term
    is against the last completed sample."""
    await clock(dut)
    await pd_reset(dut)
    dut.setpoint.value, dut.kp.value, dut.kd.value = 9000, 37, 101
    first = await pd_sample(dut, 88, 50)
    await FallingEdge(dut.clk)
    dut.angle_int.value, dut.angle_dec.value, dut.angle_valid.value = 80, 0, 1
    await FallingEdge(dut.clk)
    dut.angle_valid.value = 0
    await ClockCycles(dut.clk, 7)
    outputs = []

    async def watch() -> None:
        while True:
            await RisingEdge(dut.u_valid)
            await ReadOnly()
            outputs.append(dut.u.value.to_signed())

    cocotb.start_soon(watch())
    second = await pd_sample(dut, 91, 25)
    await ClockCycles(dut.clk, 4 * param("GW", 12))
    assert outputs == [second]
    assert [first, second] == pd_model([(88, 50), (91, 25)], 9000, 37, 101)
