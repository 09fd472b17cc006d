# SPDX-License-Identifier: MIT
"""cocotb bench for the vga core (through tests/cores/hdl/vga_bench.v): two full frames recorded from the pins,
every sync and porch edge counted against the 640x480@60 standard, and the picture, located by the syncs alone,
compared pixel for pixel with models/display.render of the same frame buffers and results."""

from __future__ import annotations

from pathlib import Path

import cocotb
import numpy as np
from bench_parameters import param, setting
from cocotb.clock import Clock
from cocotb.triggers import ClockCycles, FallingEdge, Timer

from models import display, frame_address
from models.scenes import scene
from models.vision import COLORS, pack444, to_rgb444

NCAM, WIDTH, HEIGHT, ZOOM_SHIFT, BPC, PIXELS_PER_WORD = (
    param(n) for n in ("NCAM", "WIDTH", "HEIGHT", "ZOOM_SHIFT", "BPC", "PIXELS_PER_WORD"))
DUMP = Path(setting("DUMP"))
FRAME = display.H_TOTAL * display.V_TOTAL
CLOCK_NS = 40  # the 25 MHz pixel clock


def edges(signal: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Indices where a 0/1 signal falls and rises."""
    step = np.diff(signal.astype(np.int8))
    return np.flatnonzero(step == -1) + 1, np.flatnonzero(step == 1) + 1


@cocotb.test()
async def two_frames_timing_and_picture(dut) -> None:
    rng = np.random.default_rng(9)
    names = ["red", "green", "blue"][:NCAM]
    buffers = [to_rgb444(scene(rng, WIDTH, HEIGHT, name)) for name in names]
    filtered = [k % 2 == 1 for k in range(NCAM)]  # original, filtered, original
    colors = [COLORS[name] for name in names]
    centroids = [0x01, 0x18, 0x80][:NCAM] if NCAM > 1 else [0x20]
    proximities = [7, 0, 3][:NCAM] if NCAM > 1 else [5]

    cocotb.start_soon(Clock(dut.clk, CLOCK_NS, unit="ns").start())
    dut.rst.value, dut.record.value, dut.wr_en.value = 1, 0, 0
    pack = lambda values, bits: sum(v << (bits * k) for k, v in enumerate(values))  # noqa: E731
    dut.filtered.value = pack([int(f) for f in filtered], 1)
    dut.color.value = pack(colors, 3)
    dut.centroid.value = pack(centroids, 8)
    dut.proximity.value = pack(proximities, 3)
    await ClockCycles(dut.clk, 3)
    for k, image in enumerate(buffers):  # load the frame buffers through their write ports
        words = pack444(image).ravel()
        for pixel, word in enumerate(words):  # in raster order, as a packed word's lanes must come
            await FallingEdge(dut.clk)
            address = frame_address.address(pixel, PIXELS_PER_WORD)
            dut.wr_en.value, dut.wr_cam.value, dut.wr_addr.value, dut.wr_data.value = 1, k, address, int(word)
    await FallingEdge(dut.clk)
    dut.wr_en.value = 0
    dut.rst.value = 0
    dut.record.value = 1
    await Timer((2 * FRAME + 4000) * CLOCK_NS, unit="ns")  # ClockCycles would wake Python every cycle
    dut.record.value = 0
    await ClockCycles(dut.clk, 4)

    table = np.loadtxt(DUMP, dtype=np.int64)
    hsync, vsync, rgb = table[:, 0], table[:, 1], table[:, 2:5]
    h_fall, h_rise = edges(hsync)
    v_fall, v_rise = edges(vsync)
    assert len(v_fall) == 2 and len(v_rise) == 2, "two whole vsync pulses in two frames"
    # Horizontal: an 800-clock line, 96 clocks of (negative) sync, every line of both frames.
    assert set(np.diff(h_fall)) == {display.H_TOTAL}
    pulse = h_rise[h_rise > h_fall[0]][: len(h_fall)] - h_fall[: len(h_rise[h_rise > h_fall[0]])]
    assert set(pulse) == {display.H_SYNC}
    # Vertical: 525 lines a frame, 2 lines of sync, edges on line boundaries of the horizontal timing.
    assert np.diff(v_fall)[0] == FRAME and np.diff(v_rise)[0] == FRAME
    assert set(v_rise - v_fall) == {display.V_SYNC * display.H_TOTAL}
    line_start = (h_rise[0] + display.H_BACK) % display.H_TOTAL  # first visible pixel of a line, by the standard
    assert all((v - line_start) % display.H_TOTAL == 0 for v in (*v_fall, *v_rise)), "vsync off the line grid"

    expected = display.render(buffers, filtered, colors, centroids, proximities, ZOOM_SHIFT, BPC)
    visible = np.zeros(len(hsync), dtype=bool)
    for frame_index, rise in enumerate(v_rise):
        first = rise + display.V_BACK * display.H_TOTAL  # back porch, then the picture
        lines = first + display.H_TOTAL * np.arange(display.SCREEN_H)[:, None] + np.arange(display.SCREEN_W)
        if lines.max() >= len(hsync):
            continue
        visible[lines.ravel()] = True
        picture = rgb[lines]
        assert picture.shape == expected.shape
        wrong = np.argwhere((picture != expected).any(axis=2))
        assert len(wrong) == 0, f"frame {frame_index}: {len(wrong)} pixels differ, first (y, x) {wrong[:5].tolist()}"
        assert (first - v_fall[frame_index]) % FRAME == (display.V_SYNC + display.V_BACK) * display.H_TOTAL
    assert visible.sum() >= display.SCREEN_W * display.SCREEN_H, "at least one whole picture was checked"
    one_frame = slice(v_rise[0], v_rise[0] + FRAME)  # from one vsync to the next: picture, porches, syncs
    assert not rgb[one_frame][~visible[one_frame]].any(), "color outside the picture (porches and syncs are black)"
    front = v_fall[1] - (v_rise[0] + display.V_BACK * display.H_TOTAL)
    assert front == (display.SCREEN_H + display.V_FRONT) * display.H_TOTAL, "480 lines then a 10-line front porch"
