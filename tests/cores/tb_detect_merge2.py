# SPDX-License-Identifier: MIT
"""cocotb bench for detect_merge2: wide scenes split over two cameras; the merged result must equal
models.vision.merge_two of the two cameras' model detections, arriving in any order; the timeout; and a result
that arrives during the merge, which is merged instead."""

from __future__ import annotations

import cocotb
import numpy as np
from bench_parameters import param, setting
from cocotb.clock import Clock
from cocotb.triggers import ClockCycles, FallingEdge, ReadOnly, RisingEdge

from models import scenes, vision

WIDTH, HEIGHT = param("WIDTH"), param("HEIGHT")
SCENES, SEED = int(setting("SCENES")), int(setting("SEED", "3"))
TIMEOUT = param("TIMEOUT_CYCLES")
BW = (((WIDTH + 7) // 8) * HEIGHT).bit_length()
THRESHOLDS = vision.default_thresholds(WIDTH, HEIGHT)


def flat(histogram: tuple[int, ...]) -> int:
    return sum(count << (k * BW) for k, count in enumerate(histogram))


async def reset(dut) -> None:
    cocotb.start_soon(Clock(dut.clk, 10, unit="ns").start())
    dut.rst.value = 1
    dut.left_valid.value = 0
    dut.right_valid.value = 0
    await ClockCycles(dut.clk, 3)
    await FallingEdge(dut.clk)
    dut.rst.value = 0


async def send(dut, side: str, detection: vision.Detection) -> None:
    getattr(dut, f"{side}_histogram").value = flat(detection.histogram)
    getattr(dut, f"{side}_valid").value = 1
    await FallingEdge(dut.clk)
    getattr(dut, f"{side}_valid").value = 0


async def result(dut, limit: int) -> tuple[vision.Detection, int]:
    for _ in range(limit):
        await RisingEdge(dut.clk)
        await ReadOnly()
        if dut.result_valid.value:  # timed_out belongs to this result, in the same cycle (the header's promise)
            found = vision.Detection(int(dut.count.value), (), int(dut.proximity.value), int(dut.centroid.value))
            timed_out = int(dut.timed_out.value)
            await RisingEdge(dut.clk)
            await ReadOnly()
            assert int(dut.timed_out.value) == timed_out, "timed_out holds with the result after result_valid"
            await FallingEdge(dut.clk)
            return found, timed_out
    raise AssertionError(f"no result within {limit} cycles")


def camera(image: np.ndarray, color: int) -> vision.Detection:
    return vision.detect(vision.passes(vision.to_rgb444(image), color), THRESHOLDS)


def without_histogram(d: vision.Detection) -> vision.Detection:
    return vision.Detection(d.count, (), d.proximity, d.centroid)


@cocotb.test()
async def merged_scenes_match_the_model(dut) -> None:
    await reset(dut)
    rng = np.random.default_rng(SEED)
    dut._log.info("seed %d, %d wide scenes of 2 x %dx%d", SEED, SCENES, WIDTH, HEIGHT)
    names = [n for n in vision.COLORS if n != "off"]
    for number in range(SCENES):
        color = names[number % 7]
        kind = scenes.KINDS[number % len(scenes.KINDS)] if number < 2 * len(scenes.KINDS) else "disc"
        wide = scenes.scene(rng, 2 * WIDTH, HEIGHT, color, kind)
        left, right = camera(wide[:, :WIDTH], vision.COLORS[color]), camera(wide[:, WIDTH:], vision.COLORS[color])
        order = ["left", "right"] if rng.random() < 0.5 else ["right", "left"]
        await send(dut, order[0], left if order[0] == "left" else right)
        await ClockCycles(dut.clk, int(rng.integers(0, 30)), rising=False)
        await send(dut, order[1], left if order[1] == "left" else right)
        found, timed_out = await result(dut, 40)
        want = without_histogram(vision.merge_two(left, right, THRESHOLDS))
        assert found == want and not timed_out, f"scene {number} ({color}, {kind}, seed {SEED}): {found} != {want}"


async def alone(dut, side: str, rng: np.random.Generator) -> tuple[vision.Detection, vision.Detection]:
    """One camera reports an object at its outer edge and the other stays silent: after the timeout the result is
    the merge with an empty frame, with timed_out high. Returns (that result, the camera's detection)."""
    seen = camera(scenes.scene(rng, WIDTH, HEIGHT, "red", f"{side}_edge"), vision.COLORS["red"])
    empty = vision.Detection(0, (0,) * 8, 0, 0)
    await send(dut, side, seen)
    found, timed_out = await result(dut, TIMEOUT + 40)
    pair = (seen, empty) if side == "left" else (empty, seen)
    assert found == without_histogram(vision.merge_two(*pair, THRESHOLDS)) and timed_out == 1
    return found, seen


@cocotb.test()
async def a_silent_camera_times_out_as_empty(dut) -> None:
    await reset(dut)
    found, left = await alone(dut, "left", np.random.default_rng(SEED + 1))
    assert found.centroid == 0b0000_0001  # the left camera's outer edge is the merged view's bit 0
    await send(dut, "right", left)
    await send(dut, "left", left)
    _, timed_out = await result(dut, 40)
    assert timed_out == 0


@cocotb.test()
async def the_peak_is_the_highest_single_bin_not_the_highest_pair(dut) -> None:
    """The paper's rule on a case where it and pairing by sums disagree: one tall bin at the left camera's outer
    edge against two shorter neighbours in the right camera, whose sum is larger. The maximum is the tall bin."""
    await reset(dut)
    tall, short = 4 * THRESHOLDS[0], 5 * THRESHOLDS[0] // 2  # 2 * short > tall, all seen
    left = vision.Detection(tall, (tall, 0, 0, 0, 0, 0, 0, 0), 0, 0)
    right = vision.Detection(2 * short, (0, 0, short, short, 0, 0, 0, 0), 0, 0)
    await send(dut, "left", left)
    await send(dut, "right", right)
    found, _ = await result(dut, 40)
    assert found.centroid == 0b0000_0001, f"{found.centroid:08b}: the left edge's bin is the highest"
    assert found == without_histogram(vision.merge_two(left, right, THRESHOLDS))


@cocotb.test()
async def both_cameras_in_the_same_cycle_and_one_camera_twice(dut) -> None:
    """Both results valid in the same cycle make one result; a camera that reports twice before the other counts
    with its latest."""
    await reset(dut)
    rng = np.random.default_rng(SEED + 2)
    wide = scenes.scene(rng, 2 * WIDTH, HEIGHT, "green", "disc")
    left, right = camera(wide[:, :WIDTH], vision.COLORS["green"]), camera(wide[:, WIDTH:], vision.COLORS["green"])
    dut.left_histogram.value = flat(left.histogram)
    dut.right_histogram.value = flat(right.histogram)
    dut.left_valid.value = 1
    dut.right_valid.value = 1
    await FallingEdge(dut.clk)
    dut.left_valid.value = 0
    dut.right_valid.value = 0
    found, timed_out = await result(dut, 40)
    assert found == without_histogram(vision.merge_two(left, right, THRESHOLDS)) and not timed_out
    for _ in range(20):  # and only one
        await RisingEdge(dut.clk)
        await ReadOnly()
        assert not dut.result_valid.value, "one result for one pair"
    await FallingEdge(dut.clk)
    stale = camera(wide[:, WIDTH:][:, ::-1], vision.COLORS["green"])  # another picture, sent first
    await send(dut, "right", stale)
    await send(dut, "right", right)
    await send(dut, "left", left)
    found, _ = await result(dut, 40)
    assert found == without_histogram(vision.merge_two(left, right, THRESHOLDS)), "the latest right result"


@cocotb.test()
async def a_silent_left_camera_times_out_as_empty(dut) -> None:
    await reset(dut)
    found, _ = await alone(dut, "right", np.random.default_rng(SEED + 3))
    assert found.centroid == 0b1000_0000  # the right camera's outer edge is the merged view's bit 7


@cocotb.test()
async def a_result_during_the_merge_starts_it_again_with_the_latest(dut) -> None:
    """The merge takes eight cycles after the second camera's result: a newer result of either camera inside them
    is merged instead (the header's rule), and there is one result, not two."""
    await reset(dut)
    rng = np.random.default_rng(SEED + 4)
    wide = scenes.scene(rng, 2 * WIDTH, HEIGHT, "blue", "disc")
    left, right = camera(wide[:, :WIDTH], vision.COLORS["blue"]), camera(wide[:, WIDTH:], vision.COLORS["blue"])
    newer = camera(scenes.scene(rng, WIDTH, HEIGHT, "blue", "right_edge"), vision.COLORS["blue"])
    assert vision.merge_two(left, newer, THRESHOLDS) != vision.merge_two(left, right, THRESHOLDS), "a real change"
    for late in range(0, 8):  # cycles after the second result, each inside the merge
        await send(dut, "left", left)
        await send(dut, "right", right)
        await ClockCycles(dut.clk, late, rising=False)
        await send(dut, "right", newer)
        found, timed_out = await result(dut, 40)
        want = without_histogram(vision.merge_two(left, newer, THRESHOLDS))
        assert found == want and not timed_out, f"right again {late} cycles into the merge: {found} != {want}"
        for _ in range(30):
            await RisingEdge(dut.clk)
            await ReadOnly()
            assert not dut.result_valid.value, f"a second result ({late} cycles in)"
        await FallingEdge(dut.clk)
