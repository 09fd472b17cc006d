# SPDX-License-Identifier: MIT
"""cocotb bench for camera_line (through tests/cores/hdl/camera_line_bench.v): an OV7670 model plays scenes; the
frame buffer must hold the downscaled image exactly, and the detection results (in the system clock domain) must
equal models.vision."""

from __future__ import annotations

import cocotb
import numpy as np
from bench_parameters import param, setting
from cocotb.clock import Clock
from cocotb.triggers import FallingEdge, ReadOnly, RisingEdge, Timer

from models import frame_address, ov7670, scenes, vision

FORMAT = param("FORMAT")
SRC_W, SRC_H, SCALE = param("SRC_WIDTH"), param("SRC_HEIGHT"), param("SCALE")
PROCESSED_FRAME = param("PROCESSED_FRAME", 0)
PIXELS_PER_WORD = param("PIXELS_PER_WORD", frame_address.per_word_default(PROCESSED_FRAME))
SCENES = int(setting("SCENES", "0"))
SEED = int(setting("SEED", "7"))
WIDTH, HEIGHT = SRC_W // SCALE, SRC_H // SCALE
BW = (((WIDTH + 7) // 8) * HEIGHT).bit_length()
TIMING = ov7670.Timing() if SRC_W == 640 else ov7670.Timing.small()


class Bench:
    def __init__(self, dut) -> None:
        self.dut = dut
        self.camera = ov7670.Ov7670(dut.pclk, dut.play, dut.length, dut.busy, "camera.hex", FORMAT, TIMING)
        cocotb.start_soon(Clock(dut.sys_clk, 37, unit="ns").start())  # unrelated to pclk on purpose
        self.results: list[vision.Detection] = []

    async def start(self) -> None:
        dut = self.dut
        dut.pclk_rst.value = 1
        dut.sys_rst.value = 1
        dut.rd_addr.value = 0
        dut.show_processed.value = 0
        await Timer(400, unit="ns")
        dut.pclk_rst.value = 0
        dut.sys_rst.value = 0
        cocotb.start_soon(self._collect())

    async def _collect(self) -> None:
        dut = self.dut
        # Woken by result_valid's rising edge, not every sys_clk cycle (most of the bench's time otherwise),
        # then cycle by cycle while it stays high, so back-to-back results are each recorded.
        while True:
            await RisingEdge(dut.result_valid)
            await ReadOnly()
            while dut.result_valid.value:
                flat = int(dut.histogram.value)
                self.results.append(vision.Detection(
                    int(dut.count.value), tuple((flat >> (k * BW)) & ((1 << BW) - 1) for k in range(8)),
                    int(dut.proximity.value), int(dut.centroid.value)))
                await RisingEdge(dut.sys_clk)
                await ReadOnly()

    async def set_color(self, color: int) -> None:
        await FallingEdge(self.dut.sys_clk)
        self.dut.color.value = color
        await Timer(2000, unit="ns")  # the select crosses into pclk before the next frame

    async def read_frame(self) -> np.ndarray:
        """The frame buffer's content through its read port, pixel by pixel at the addresses of the buffer's
        format, as (H, W) 12-bit words."""
        dut = self.dut
        words = []
        await FallingEdge(dut.sys_clk)
        for pixel in range(WIDTH * HEIGHT):
            dut.rd_addr.value = frame_address.address(pixel, PIXELS_PER_WORD)
            await RisingEdge(dut.sys_clk)  # the registered read: rd_data is this address's word after it
            await ReadOnly()
            words.append(int(dut.rd_data.value))
            await FallingEdge(dut.sys_clk)
        return np.array(words, dtype=np.uint16).reshape(HEIGHT, WIDTH)

    async def settle(self) -> None:
        await Timer(3000, unit="ns")  # results cross into sys_clk a few cycles after the frame


def downscaled(image: np.ndarray) -> np.ndarray:
    return vision.pack444(vision.to_rgb444(image[::SCALE, ::SCALE]))


def processed(image: np.ndarray, color: int) -> np.ndarray:
    """The published designs' processed frame, from the model: a passing pixel as it is, the others black."""
    rgb4 = vision.to_rgb444(image[::SCALE, ::SCALE])
    return np.where(vision.passes(rgb4, color), vision.pack444(rgb4), 0).astype(np.uint16)


@cocotb.test()
async def the_processed_frame_holds_the_filtered_view(dut) -> None:
    """PROCESSED_FRAME = 1: the second buffer holds exactly the model's processed frame (passing pixels, the
    rest black) and show_processed switches the read port between the two; PROCESSED_FRAME = 0 ignores it."""
    bench = Bench(dut)
    await bench.start()
    rng = np.random.default_rng(SEED + 3)
    for color in ("red", "cyan"):
        image = scenes.scene(rng, SRC_W, SRC_H, color, "disc")
        await bench.set_color(vision.COLORS[color])
        await bench.camera.frame(image)
        await bench.settle()
        assert np.array_equal(await bench.read_frame(), downscaled(image)), "show_processed low: the original"
        dut.show_processed.value = 1
        want = processed(image, vision.COLORS[color]) if PROCESSED_FRAME else downscaled(image)
        if PROCESSED_FRAME:  # a scene whose filtered view differs from the picture, and is not all black
            assert want.any() and not np.array_equal(want, downscaled(image))
        assert np.array_equal(await bench.read_frame(), want), f"show_processed high ({color})"
        dut.show_processed.value = 0


@cocotb.test()
async def scenes_match_the_model(dut) -> None:
    """Random scenes over the 7 colors: detection exact, and the frame buffer exact for some of them."""
    bench = Bench(dut)
    await bench.start()
    rng = np.random.default_rng(SEED)
    dut._log.info("seed %d, %d scenes, %dx%d from %dx%d, format %d", SEED, SCENES, WIDTH, HEIGHT, SRC_W, SRC_H,
                  FORMAT)
    names = [n for n in vision.COLORS if n != "off"]
    for number in range(SCENES):
        color = names[number % 7]
        kind = scenes.KINDS[number % len(scenes.KINDS)] if number < 2 * len(scenes.KINDS) else "disc"
        image = scenes.scene(rng, SRC_W, SRC_H, color, kind)
        await bench.set_color(vision.COLORS[color])
        await bench.camera.frame(image)
        await bench.settle()
        want = vision.detect(vision.passes(vision.to_rgb444(image[::SCALE, ::SCALE]), vision.COLORS[color]))
        assert bench.results == [want], f"scene {number} ({color}, {kind}, seed {SEED}): {bench.results} != {want}"
        bench.results.clear()
        if number % 25 == 0:
            assert np.array_equal(await bench.read_frame(), downscaled(image)), f"frame buffer, scene {number}"


@cocotb.test()
async def faults_stay_inside_the_frame(dut) -> None:
    """Cut-short frames, extra lines, long and short lines and a missing VSYNC never write outside the
    frame or into the wrong place, give no result, and the next VSYNC resynchronizes."""
    bench = Bench(dut)
    await bench.start()
    rng = np.random.default_rng(SEED + 1)
    await bench.set_color(vision.COLORS["red"])
    a, b, c = (scenes.scene(rng, SRC_W, SRC_H, "red", "disc") for _ in range(3))
    stored = frame_address.FrameBuffer(WIDTH, HEIGHT, PIXELS_PER_WORD)  # what the buffer must hold, by its rule
    await bench.camera.frame(a)
    await bench.settle()
    stored.write_rows(downscaled(a))
    assert len(bench.results) == 1 and np.array_equal(await bench.read_frame(), downscaled(a))
    bench.results.clear()

    cut = SRC_H // 2  # frame b stops half-way: rows from b above, a below (but for a cut word), no result
    await bench.camera.frame(b, lines=cut)
    await bench.settle()
    stored.write_rows(downscaled(b), rows=(cut + SCALE - 1) // SCALE)
    expected = stored.frame()
    assert bench.results == [] and np.array_equal(await bench.read_frame(), expected)

    await bench.camera.frame(c, extra_lines=SRC_H // 3)  # extra lines are dropped, not wrapped to row 0
    await bench.settle()
    stored.write_rows(downscaled(c))
    assert len(bench.results) == 1 and np.array_equal(await bench.read_frame(), downscaled(c))
    bench.results.clear()

    await bench.camera.frame(a, vsync=False)  # no VSYNC: a's lines follow c's, beyond the frame
    await bench.settle()
    assert bench.results == [] and np.array_equal(await bench.read_frame(), downscaled(c))

    await bench.camera.frame(b, line_bytes=2 * SRC_W + 2 * SCALE * 3)  # long lines: extra pixels dropped
    await bench.settle()
    stored.write_rows(downscaled(b))
    assert np.array_equal(await bench.read_frame(), downscaled(b))
    assert bench.results == [vision.detect(vision.passes(vision.to_rgb444(b[::SCALE, ::SCALE]), 0b100))]
    bench.results.clear()

    short = 2 * (SRC_W // 2)  # short lines (half the pixels): the left half where it belongs, but for cut words
    await bench.camera.frame(a, line_bytes=short)
    await bench.settle()
    half = (SRC_W // 2 + SCALE - 1) // SCALE
    stored.write_rows(downscaled(a), columns=half)
    expected = stored.frame()  # the model against the guarantee frame_buffer.v states:
    assert np.array_equal(expected[:, half:], downscaled(b)[:, half:])  # nothing beyond the short lines, and
    kept = np.count_nonzero(expected[:, :half] != downscaled(a)[:, :half], axis=1)  # at each end of a line's
    assert (kept <= 2 * (PIXELS_PER_WORD - 1)).all()  # run at most P-1 pixels keep their old value
    assert bench.results == [] and np.array_equal(await bench.read_frame(), expected)


@cocotb.test()
async def reset_waits_for_vsync(dut) -> None:
    """After reset nothing is written until a VSYNC: a frame already running is ignored."""
    bench = Bench(dut)
    await bench.start()
    rng = np.random.default_rng(SEED + 2)
    await bench.set_color(vision.COLORS["blue"])
    first, second = (scenes.scene(rng, SRC_W, SRC_H, "blue", "fill") for _ in range(2))
    await bench.camera.frame(first)
    await bench.settle()
    dut.pclk_rst.value = 1  # both domains reset together, as pulse_data_sync asks
    dut.sys_rst.value = 1
    await Timer(400, unit="ns")
    dut.pclk_rst.value = 0
    dut.sys_rst.value = 0
    bench.results.clear()
    await bench.camera.frame(second, vsync=False)  # no VSYNC after the reset: dropped
    await bench.settle()
    assert np.array_equal(await bench.read_frame(), downscaled(first))
    assert bench.results == []


def two_balls() -> np.ndarray:
    """A grey room with a red ball on the left and a larger green one on the right: the two colors' detections
    differ in count, proximity and centroid."""
    image = np.full((SRC_H, SRC_W, 3), 120, dtype=np.uint8)
    scenes._paint_disc(image, 0.25 * SRC_W, 0.5 * SRC_H, 0.12 * SRC_W, np.array((230, 30, 20), dtype=np.uint8))
    scenes._paint_disc(image, 0.7 * SRC_W, 0.5 * SRC_H, 0.2 * SRC_W, np.array((25, 220, 30), dtype=np.uint8))
    return image


@cocotb.test()
async def a_color_change_during_a_frame_applies_from_the_next(dut) -> None:
    """The color select changed in the middle of a frame (at a few points of it): that frame is detected with
    the old color, whole, and the next with the new; never a mix of the two."""
    bench = Bench(dut)
    await bench.start()
    image = two_balls()
    red, green = vision.COLORS["red"], vision.COLORS["green"]
    detected = {color: vision.detect(vision.passes(vision.to_rgb444(image[::SCALE, ::SCALE]), color))
                for color in (red, green)}
    assert detected[red] != detected[green]
    await bench.set_color(red)
    started = cocotb.utils.get_sim_time("ns")
    await bench.camera.frame(image)
    duration = cocotb.utils.get_sim_time("ns") - started
    await bench.settle()
    bench.results.clear()
    old = red
    for fraction in (0.3, 0.5, 0.9):
        new = green if old == red else red
        playing = cocotb.start_soon(bench.camera.frame(image))
        await Timer(round(fraction * duration), unit="ns")
        dut.color.value = new
        await playing
        await bench.settle()
        assert bench.results == [detected[old]], f"changed at {fraction:.0%} of the frame: {bench.results}"
        bench.results.clear()
        await bench.camera.frame(image)
        await bench.settle()
        assert bench.results == [detected[new]], f"the frame after the change: {bench.results}"
        bench.results.clear()
        old = new


def line_starts(words: np.ndarray) -> np.ndarray:
    """The index of each line's first word (where HREF rises) in a frame's pin words."""
    href = (words & ov7670.HREF) != 0
    return np.flatnonzero(~href[:-1] & href[1:]) + 1


def href_glitch(words: np.ndarray) -> np.ndarray:
    """HREF low for three PCLKs in the middle of the frame's middle line."""
    lines = line_starts(words)
    start = lines[len(lines) // 2]
    edited = words.copy()
    edited[start + SRC_W: start + SRC_W + 3] &= np.uint16(~ov7670.HREF & 0xFFFF)
    return edited


def byte_lost(words: np.ndarray) -> np.ndarray:
    """One line one byte short (an odd byte count): the middle line loses its last byte to the blanking."""
    lines = line_starts(words)
    edited = words.copy()
    edited[lines[len(lines) // 2] + 2 * SRC_W - 1] &= np.uint16(~ov7670.HREF & 0xFFFF)
    return edited


def vsync_glitch(words: np.ndarray) -> np.ndarray:
    """VSYNC high for four PCLKs in the middle of the frame (between two of its lines)."""
    lines = line_starts(words)
    edited = words.copy()
    edited[lines[len(lines) // 2] - 6: lines[len(lines) // 2] - 2] |= ov7670.VSYNC
    return edited


@cocotb.test()
async def a_glitch_spoils_only_its_own_frame(dut) -> None:
    """An HREF glitch in mid-line, a line one byte short, a VSYNC glitch in mid-frame, a reset while HREF is high:
    no detection from that frame; PCLK stopping for a while in mid-frame: the frame is whole and detected. After
    each, the next whole frame's detection equals the model."""
    bench = Bench(dut)
    await bench.start()
    rng = np.random.default_rng(SEED + 5)
    await bench.set_color(vision.COLORS["red"])
    good = scenes.scene(rng, SRC_W, SRC_H, "red", "disc")
    want = vision.detect(vision.passes(vision.to_rgb444(good[::SCALE, ::SCALE]), vision.COLORS["red"]))
    started = cocotb.utils.get_sim_time("ns")
    await bench.camera.frame(good)
    duration = cocotb.utils.get_sim_time("ns") - started
    await bench.settle()
    assert bench.results == [want]
    bench.results.clear()

    async def then_a_good_frame(fault: str) -> None:
        await bench.camera.frame(good)
        await bench.settle()
        assert bench.results == [want], f"after {fault}: {bench.results}"
        bench.results.clear()

    for fault, edit in (("an HREF glitch", href_glitch), ("a lost byte", byte_lost), ("a VSYNC glitch", vsync_glitch)):
        await bench.camera.frame(good, edit=edit)
        await bench.settle()
        assert bench.results == [], f"{fault}: the frame gave {bench.results}"
        await then_a_good_frame(fault)

    playing = cocotb.start_soon(bench.camera.frame(good))  # a reset of both domains while a line is coming in
    await RisingEdge(dut.href)
    await Timer(SRC_W * 40, unit="ns")
    dut.pclk_rst.value = 1
    dut.sys_rst.value = 1
    await Timer(400, unit="ns")
    dut.pclk_rst.value = 0
    dut.sys_rst.value = 0
    await playing
    await bench.settle()
    assert bench.results == [], f"a reset in mid-line: the frame gave {bench.results}"
    await then_a_good_frame("a reset")

    playing = cocotb.start_soon(bench.camera.frame(good))  # PCLK stops for a fifth of a frame, then goes on
    await Timer(duration // 2, unit="ns")
    await bench.camera.stop_pclk(duration // 5)
    await playing
    await bench.settle()
    assert bench.results == [want], f"PCLK paused: the whole frame is detected, got {bench.results}"
    bench.results.clear()
    await then_a_good_frame("a pause of PCLK")
