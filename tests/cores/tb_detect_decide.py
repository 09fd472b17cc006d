# SPDX-License-Identifier: MIT
"""cocotb bench for detect_decide against models.vision.detect_from_counts (the header's rules, written from the
paper's description): counts one below and exactly at each proximity threshold, histograms one inside and one
outside the centred tolerance, ties between bins, random histograms; the result on the 9th edge after start; a
cancelled scan gives no result; reset clears the outputs."""

from __future__ import annotations

import random

import cocotb
from bench_parameters import param
from cocotb.clock import Clock
from cocotb.triggers import ClockCycles, FallingEdge, ReadOnly, RisingEdge

from models import vision

BW, CW, SHIFT = param("BW"), param("CW"), param("CENTER_SHIFT")
THRESHOLDS = [param(f"PROX_T{k}") for k in range(1, 8)]
BIN_MAX = (1 << BW) - 1


async def start(dut) -> None:
    cocotb.start_soon(Clock(dut.clk, 10, unit="ns").start())
    dut.rst.value = 1
    dut.start.value = 0
    dut.cancel.value = 0
    dut.histogram.value = 0
    dut.total.value = 0
    await ClockCycles(dut.clk, 3)
    await ReadOnly()
    assert (int(dut.result_valid.value), int(dut.count.value), int(dut.proximity.value),
            int(dut.centroid.value)) == (0, 0, 0, 0), "reset: no result, outputs zero"
    await FallingEdge(dut.clk)
    dut.rst.value = 0


async def decide(dut, histogram: list[int], total: int | None = None) -> vision.Detection:
    """Start a decision; the result must come on the 9th rising edge after the one that samples start."""
    total = sum(histogram) if total is None else total
    dut.histogram.value = sum(value << (k * BW) for k, value in enumerate(histogram))
    dut.total.value = total
    dut.start.value = 1
    await FallingEdge(dut.clk)
    dut.start.value = 0
    for edge in range(1, 12):
        await RisingEdge(dut.clk)
        await ReadOnly()
        if dut.result_valid.value:
            assert edge == 9, f"result on edge {edge} after start, the header says the 9th"
            found = vision.Detection(int(dut.count.value), tuple(histogram), int(dut.proximity.value),
                                     int(dut.centroid.value))
            await FallingEdge(dut.clk)
            return found
    raise AssertionError("no result_valid after start")


def spread(total: int, peak: int = 0) -> list[int]:
    """A histogram of `total` counts, as much as a bin holds in bin `peak`, the rest over the others."""
    bins = [0] * 8
    order = [peak] + [k for k in range(8) if k != peak]
    for k in order:
        bins[k] = min(BIN_MAX, total - sum(bins))
    assert sum(bins) == total, "the thresholds fit in eight bins"
    return bins


@cocotb.test()
async def proximity_one_below_and_at_each_threshold(dut) -> None:
    await start(dut)
    for threshold in THRESHOLDS:
        for total in (threshold - 1, threshold):
            histogram = spread(total, peak=1)
            found = await decide(dut, histogram)
            want = vision.detect_from_counts(histogram, THRESHOLDS, SHIFT)
            assert found == want, f"total {total} (threshold {threshold}): {found} != {want}"
            assert found.proximity == sum(total >= t for t in THRESHOLDS)


def centred_edges() -> list[tuple[int, int, bool]]:
    """(h3, h4, centred): pairs exactly at the tolerance |h3 - h4| == (h3 + h4) >> CENTER_SHIFT and one past it,
    with h3 the larger and h4 the larger."""
    found = []
    for h4 in range(40, 200):
        for h3 in range(h4, 4 * h4):
            gap, tolerance = h3 - h4, (h3 + h4) >> SHIFT
            if gap == tolerance and len([f for f in found if f[2]]) < 3:
                found.append((h3, h4, True))
            if gap == tolerance + 1 and len([f for f in found if not f[2]]) < 3:
                found.append((h3, h4, False))
    return found + [(h4, h3, centred) for h3, h4, centred in found]


@cocotb.test()
async def centred_exactly_at_the_tolerance_and_not_one_past_it(dut) -> None:
    await start(dut)
    edges = centred_edges()
    assert {centred for *_, centred in edges} == {True, False}
    for h3, h4, centred in edges:
        histogram = [1, 2, 3, h3, h4, 3, 2, 1]
        histogram = [*histogram[:-1], histogram[-1] + max(0, THRESHOLDS[0] - sum(histogram))]  # seen
        found = await decide(dut, histogram)
        assert found == vision.detect_from_counts(histogram, THRESHOLDS, SHIFT)
        assert (found.centroid == 0b0001_1000) == centred, f"h3 {h3}, h4 {h4}, shift {SHIFT}: {found.centroid:08b}"


@cocotb.test()
async def ties_go_to_the_bin_nearest_the_centre(dut) -> None:
    await start(dut)
    tall = THRESHOLDS[0] + 50
    for pair in ((0, 7), (1, 6), (2, 5), (6, 1), (3, 7), (0, 1)):
        histogram = [0] * 8
        for k in pair:
            histogram[k] = tall
        found = await decide(dut, histogram)
        assert found == vision.detect_from_counts(histogram, THRESHOLDS, SHIFT), (pair, found)


@cocotb.test()
async def random_histograms_match_the_model(dut) -> None:
    await start(dut)
    assert 8 * BIN_MAX < 1 << CW, "eight full bins fit the total"
    rng = random.Random(BW * 1000 + SHIFT)
    for number in range(150):
        histogram = [rng.randint(0, BIN_MAX) if rng.random() < 0.6 else 0 for _ in range(8)]
        found = await decide(dut, histogram)
        want = vision.detect_from_counts(histogram, THRESHOLDS, SHIFT)
        assert found == want, f"histogram {number} {histogram}: {found} != {want}"


@cocotb.test()
async def a_cancelled_scan_gives_no_result(dut) -> None:
    await start(dut)
    dut.histogram.value = THRESHOLDS[-1]
    dut.total.value = THRESHOLDS[-1]
    dut.start.value = 1
    await FallingEdge(dut.clk)
    dut.start.value = 0
    await ClockCycles(dut.clk, 4)
    await FallingEdge(dut.clk)
    dut.cancel.value = 1
    await FallingEdge(dut.clk)
    dut.cancel.value = 0
    for _ in range(12):
        await RisingEdge(dut.clk)
        await ReadOnly()
        assert not dut.result_valid.value, "a cancelled scan reports nothing"
