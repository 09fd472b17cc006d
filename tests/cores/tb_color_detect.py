# SPDX-License-Identifier: MIT
"""cocotb bench for color_detect (through tests/cores/hdl/color_detect_bench.v): random scenes streamed pixel by
pixel, a pixel per clock from a word_player, results against models.vision."""

from __future__ import annotations

from pathlib import Path

import cocotb
import numpy as np
from bench_parameters import param, setting
from cocotb.clock import Clock
from cocotb.triggers import FallingEdge, ReadOnly, RisingEdge

from models import scenes, vision, word_player

WIDTH, HEIGHT = param("WIDTH"), param("HEIGHT")
# pixel_pass's thresholds and the proximity ones, where the test varies them (else the RTL's defaults).
HIGH, LOW = param("HIGH", vision.HIGH), param("LOW", vision.LOW)
THRESHOLDS = [param(f"PROX_T{k + 1}", t) for k, t in enumerate(vision.default_thresholds(WIDTH, HEIGHT))]
CENTER_SHIFT = param("CENTER_SHIFT", vision.CENTER_SHIFT)
SCENES = int(setting("SCENES"))
SEED = int(setting("SEED", "1"))
BW = (((WIDTH + 7) // 8) * HEIGHT).bit_length()
LATENCY = 10  # clock edges from the one that samples pix_eof to result_valid, as the module header states


XW = (WIDTH - 1).bit_length()  # color_detect's pix_x width, $clog2(WIDTH)
# A stream word of tests/cores/hdl/color_detect_bench.v: {pix_valid, pix_sof, pix_eof, pix_x, pix_rgb}.
VALID, SOF, EOF = (1 << (XW + 12 + k) for k in (2, 1, 0))


async def reset(dut) -> None:
    """Reset, the stream idle (the player's word starts zero)."""
    dut.rst.value = 1
    dut.play.value = 0
    dut.color.value = 0
    for _ in range(3):
        await FallingEdge(dut.clk)
    dut.rst.value = 0


def frame_words(pixels: np.ndarray, rng: np.random.Generator | None = None, eof: bool = True) -> list[int]:
    """The stream words of a (H, W) frame of 12-bit pixels, a word per clock, with a few idle cycles inside the
    frame when rng is given (an idle word repeats the word before it, not valid)."""
    width = pixels.shape[1]
    flat = pixels.reshape(-1).tolist()
    last = len(flat) - 1
    gaps = set(rng.integers(0, len(flat), size=len(flat) // 50).tolist()) if rng is not None else set()
    words: list[int] = []
    for index, value in enumerate(flat):
        if index in gaps:
            words.append(idle(words[-1] if words else 0))
        words.append(VALID | (SOF if index == 0 else 0) | (EOF if eof and index == last else 0)
                     | (index % width) << 12 | value)
    return words


def idle(word: int) -> int:
    return word & ~(VALID | SOF | EOF)


async def stream(dut, words: list[int]) -> None:
    """Play the words, then an idle one; return on the falling edge that puts the idle word on the pins, the first
    clock after the last word."""
    await word_player.play(Path("stream.hex"), [*words, idle(words[-1])], dut.play, dut.length, dut.busy)


async def result(dut, limit: int = 64) -> tuple[vision.Detection, int]:
    """Wait for result_valid; return the detection and the cycles waited after the frame."""
    for cycle in range(1, limit):
        await RisingEdge(dut.clk)
        await ReadOnly()
        if dut.result_valid.value:
            flat = int(dut.histogram.value)
            histogram = tuple((flat >> (k * BW)) & ((1 << BW) - 1) for k in range(8))
            found = vision.Detection(int(dut.count.value), histogram, int(dut.proximity.value),
                                     int(dut.centroid.value))
            await FallingEdge(dut.clk)
            return found, cycle
    raise AssertionError(f"no result_valid within {limit} cycles of the frame's end")


def expected(image: np.ndarray, color: int) -> vision.Detection:
    return vision.detect(vision.passes(vision.to_rgb444(image), color, HIGH, LOW), THRESHOLDS, CENTER_SHIFT)


@cocotb.test()
async def random_scenes_match_the_model(dut) -> None:
    """Every scene kind over the 7 colors (and off): count, histogram, proximity and centroid exact."""
    cocotb.start_soon(Clock(dut.clk, 10, unit="ns").start())
    rng = np.random.default_rng(SEED)
    dut._log.info("seed %d, %d scenes at %dx%d", SEED, SCENES, WIDTH, HEIGHT)
    await reset(dut)
    names = list(vision.COLORS)
    for number in range(SCENES):
        color_name = names[1 + number % 7] if number % 29 else "off"
        kind = scenes.KINDS[number % len(scenes.KINDS)] if number < 3 * len(scenes.KINDS) else "disc"
        image = scenes.scene(rng, WIDTH, HEIGHT, "red" if color_name == "off" else color_name, kind)
        dut.color.value = vision.COLORS[color_name]
        await stream(dut, frame_words(vision.pack444(vision.to_rgb444(image)), rng))
        found, cycles = await result(dut)
        want = expected(image, vision.COLORS[color_name])
        assert found == want, f"scene {number} ({color_name}, {kind}, seed {SEED}): {found} != {want}"
        assert cycles == LATENCY, f"result {cycles} cycles after the frame, want {LATENCY}"
        for _ in range(int(rng.integers(1, 20))):  # vertical blanking
            await FallingEdge(dut.clk)


@cocotb.test()
async def reset_and_cut_frames(dut) -> None:
    """Outputs are zero after reset; a frame without its last pixel gives no result, the next one does."""
    cocotb.start_soon(Clock(dut.clk, 10, unit="ns").start())
    rng = np.random.default_rng(SEED + 1)
    await reset(dut)
    await ReadOnly()
    assert (int(dut.count.value), int(dut.proximity.value), int(dut.centroid.value)) == (0, 0, 0)
    assert int(dut.result_valid.value) == 0
    await FallingEdge(dut.clk)
    image = scenes.scene(rng, WIDTH, HEIGHT, "green", "fill")
    dut.color.value = vision.COLORS["green"]
    pixels = vision.pack444(vision.to_rgb444(image))
    await stream(dut, frame_words(pixels[: HEIGHT // 2], eof=False))  # cut short: no eof
    for _ in range(40):
        await RisingEdge(dut.clk)
        await ReadOnly()
        assert not dut.result_valid.value, "a frame cut short produced a result"
    await FallingEdge(dut.clk)
    image = scenes.scene(rng, WIDTH, HEIGHT, "green", "left_edge")
    await stream(dut, frame_words(vision.pack444(vision.to_rgb444(image))))
    found, _ = await result(dut)
    assert found == expected(image, vision.COLORS["green"])
    # A reset in the middle of a frame: no result from it, and the outputs clear.
    await stream(dut, frame_words(pixels[: HEIGHT // 2], eof=False))
    dut.rst.value = 1
    await FallingEdge(dut.clk)
    dut.rst.value = 0
    await ReadOnly()
    assert (int(dut.count.value), int(dut.proximity.value), int(dut.centroid.value)) == (0, 0, 0)


@cocotb.test()
async def a_frame_starting_during_the_scan_abandons_it(dut) -> None:
    """A new frame's first pixel within the 10 cycles of the last frame's decision: that decision is abandoned (no
    result from it, the header's rule, however long the new frame takes), and the new frame's result is its own,
    exact: one result per pair of frames."""
    cocotb.start_soon(Clock(dut.clk, 10, unit="ns").start())
    rng = np.random.default_rng(SEED + 2)
    await reset(dut)
    pulses = []
    watching = cocotb.start_soon(_count_results(dut, pulses))
    dut.color.value = vision.COLORS["blue"]
    for gap in (0, 3, LATENCY - 2):  # cycles between the first frame's last pixel and the next frame's first
        first = scenes.scene(rng, WIDTH, HEIGHT, "blue", "disc")
        second = scenes.scene(rng, WIDTH, HEIGHT, "blue", "left_edge")
        ahead = frame_words(vision.pack444(vision.to_rgb444(first)))
        await stream(dut, ahead + [idle(ahead[-1])] * gap + frame_words(vision.pack444(vision.to_rgb444(second))))
        found, _ = await result(dut)
        assert found == expected(second, vision.COLORS["blue"]), f"gap {gap}: {found}"
        for _ in range(3 * LATENCY):
            await FallingEdge(dut.clk)
        assert len(pulses) == 1, f"gap {gap}: {len(pulses)} results for two frames, the first one's abandoned"
        pulses.clear()
    watching.cancel()


async def _count_results(dut, pulses: list[int]) -> None:
    while True:
        await RisingEdge(dut.result_valid)
        pulses.append(1)
