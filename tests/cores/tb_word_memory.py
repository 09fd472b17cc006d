# SPDX-License-Identifier: MIT
"""cocotb bench for word_memory, from its header's contract, against a dictionary of the words written: a read
returns the word last written at the address it presented one read-clock edge earlier, whichever row or the rest
holds it and whatever block was read the edge before; writes at or beyond WORDS are dropped and alias nothing."""

from __future__ import annotations

import random

import cocotb
from bench_parameters import param
from cocotb.clock import Clock
from cocotb.triggers import FallingEdge, ReadOnly, RisingEdge

WORDS, WIDTH = param("WORDS"), param("WIDTH")
ADDRESSES = 1 << max(1, (WORDS - 1).bit_length())  # every address the AW-bit ports can present


class Bench:
    def __init__(self, dut) -> None:
        self.dut = dut
        self.model: dict[int, int] = {}
        cocotb.start_soon(Clock(dut.wr_clk, 10, unit="ns").start())
        cocotb.start_soon(Clock(dut.rd_clk, 13, unit="ns").start())
        dut.wr_en.value = 0
        dut.wr_addr.value = 0
        dut.wr_data.value = 0
        dut.rd_addr.value = 0

    async def write(self, address: int, data: int) -> None:
        dut = self.dut
        await FallingEdge(dut.wr_clk)
        dut.wr_en.value, dut.wr_addr.value, dut.wr_data.value = 1, address, data
        await FallingEdge(dut.wr_clk)
        dut.wr_en.value = 0
        if address < WORDS:
            self.model[address] = data

    async def read_back(self, addresses: list[int]) -> int:
        """Present one address a read edge and check each word on the edge after; returns the words checked."""
        dut = self.dut
        checked = 0
        for address in addresses:
            await FallingEdge(dut.rd_clk)
            dut.rd_addr.value = address
            await RisingEdge(dut.rd_clk)
            await ReadOnly()
            assert int(dut.rd_data.value) == self.model[address], (
                f"word {address}: read {int(dut.rd_data.value):#x}, written {self.model[address]:#x}")
            checked += 1
        return checked


@cocotb.test()
async def every_word_reads_back_in_any_order(dut) -> None:
    rng = random.Random(WORDS * 1000 + WIDTH)
    bench = Bench(dut)
    for address in range(WORDS):
        await bench.write(address, rng.getrandbits(WIDTH))
    # Walking up, down and at random crosses every row boundary in both directions, and reads the same row twice.
    order = [*range(WORDS), *reversed(range(WORDS)), *(rng.randrange(WORDS) for _ in range(4 * WORDS))]
    assert await bench.read_back(order) == 6 * WORDS
    # Overwrite a third of the words, then read everything again.
    for address in rng.sample(range(WORDS), WORDS // 3):
        await bench.write(address, rng.getrandbits(WIDTH))
    assert await bench.read_back(rng.sample(range(WORDS), WORDS)) == WORDS


@cocotb.test()
async def writes_beyond_the_last_word_are_dropped(dut) -> None:
    rng = random.Random(WORDS)
    bench = Bench(dut)
    for address in range(WORDS):
        await bench.write(address, rng.getrandbits(WIDTH))
    beyond = range(WORDS, ADDRESSES)
    assert len(beyond) > 0, "the parameters leave no address beyond the last word"
    for address in beyond:
        await bench.write(address, (1 << WIDTH) - 1 - bench.model[address % WORDS])
    assert await bench.read_back(list(range(WORDS))) == WORDS
