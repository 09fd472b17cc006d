# SPDX-License-Identifier: MIT
"""Two frames of a 640x480@60 screen, one sample a pixel clock, checked against the standard and a picture: every
sync and porch edge counted, the picture located by the syncs alone and compared pixel for pixel, black outside
it. The VGA bench reads the samples from the pins, the DVI bench from its decoded TMDS lanes; both show the same
content (show_two_frames) through the vga core."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from cocotb.triggers import ClockCycles, FallingEdge, Timer

from models import display, frame_address
from models.scenes import scene
from models.vision import COLORS, pack444, to_rgb444

FRAME = display.H_TOTAL * display.V_TOTAL


@dataclass
class ScreenContent:
    buffers: list[np.ndarray]
    filtered: list[bool]
    colors: list[int]
    centroids: list[int]
    proximities: list[int]

    def expected(self, zoom_shift: int, bpc: int) -> np.ndarray:
        return display.render(self.buffers, self.filtered, self.colors, self.centroids, self.proximities,
                              zoom_shift, bpc)


def screen_content(ncam: int, width: int, height: int) -> ScreenContent:
    """Scenes in each camera's buffer; camera 1 filtered, the others original; distinct bars."""
    rng = np.random.default_rng(9)
    names = ["red", "green", "blue"][:ncam]
    return ScreenContent(
        buffers=[to_rgb444(scene(rng, width, height, name)) for name in names],
        filtered=[k % 2 == 1 for k in range(ncam)],
        colors=[COLORS[name] for name in names],
        centroids=[0x01, 0x18, 0x80][:ncam] if ncam > 1 else [0x20],
        proximities=[7, 0, 3][:ncam] if ncam > 1 else [5])


async def show_two_frames(dut, ncam: int, width: int, height: int, pixels_per_word: int,
                          clock_ns: float) -> ScreenContent:
    """With dut.clk running: load the frame buffers through their write ports in reset, set the results, release
    reset and hold dut.record high for two frames and a little more."""
    content = screen_content(ncam, width, height)
    dut.rst.value, dut.record.value, dut.wr_en.value = 1, 0, 0
    pack = lambda values, bits: sum(v << (bits * k) for k, v in enumerate(values))  # noqa: E731
    dut.filtered.value = pack([int(f) for f in content.filtered], 1)
    dut.color.value = pack(content.colors, 3)
    dut.centroid.value = pack(content.centroids, 8)
    dut.proximity.value = pack(content.proximities, 3)
    await ClockCycles(dut.clk, 3)
    for k, image in enumerate(content.buffers):
        words = pack444(image).ravel()
        for pixel, word in enumerate(words):  # in raster order, as a packed word's lanes must come
            await FallingEdge(dut.clk)
            address = frame_address.address(pixel, pixels_per_word)
            dut.wr_en.value, dut.wr_cam.value, dut.wr_addr.value, dut.wr_data.value = 1, k, address, int(word)
    await FallingEdge(dut.clk)
    dut.wr_en.value = 0
    dut.rst.value = 0
    dut.record.value = 1
    await Timer((2 * FRAME + 4000) * clock_ns, unit="ns")  # ClockCycles would wake Python every cycle
    dut.record.value = 0
    await ClockCycles(dut.clk, 4)
    return content


def edges(signal: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Indices where a 0/1 signal falls and rises."""
    step = np.diff(signal.astype(np.int8))
    return np.flatnonzero(step == -1) + 1, np.flatnonzero(step == 1) + 1


def check_frames(hsync: np.ndarray, vsync: np.ndarray, rgb: np.ndarray, expected: np.ndarray) -> np.ndarray:
    """Assert the timing and the picture; returns the mask of the samples that are the picture."""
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
    return visible
