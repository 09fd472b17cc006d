# SPDX-License-Identifier: MIT
"""cocotb bench for the dvi core (through tests/cores/hdl/dvi_bench.v): the vga core's screen sent over the four
TMDS lanes, recorded as serial bits, and received by models/tmds (the standard's decoding, not the encoder's code):
word boundaries found on the clock lane, data and control characters told apart, the syncs taken from lane 0's
control tokens. Over two frames the timing and the picture must be the vga bench's (screen_checks, the same
display model, each 4-bit channel widened to 8 bits), the data enable exactly the picture, lanes 1 and 2 carry
only the 00 token in blanking, and every lane's running disparity stays within the standard's bound."""

from __future__ import annotations

from pathlib import Path

import cocotb
import imageio.v3 as imageio
import numpy as np
from bench_parameters import param, setting
from screen_checks import check_frames, show_two_frames

from models import display, tmds

# FAST_NS: the period of the 5x clock the bench makes itself (8: 125 MHz)
NCAM, WIDTH, HEIGHT, ZOOM_SHIFT, PIXELS_PER_WORD, FAST_NS = (
    param(n) for n in ("NCAM", "WIDTH", "HEIGHT", "ZOOM_SHIFT", "PIXELS_PER_WORD", "FAST_NS"))
DUMP = Path(setting("DUMP"))
PICTURE = Path(setting("PICTURE"))  # the first decoded frame, as a PNG
LANES = 4


def lane_bits(dump: str) -> np.ndarray:
    """(LANES, bits) serial streams from the dump: two hex digits a fast clock, lane k's first bit at bit 2k."""
    values = np.frombuffer(bytes.fromhex(dump), dtype=np.uint8).astype(np.int64)
    pairs = (values[:, None] >> np.arange(2 * LANES)) & 1  # (clocks, 8): lane k's first bit, then its second
    return pairs.reshape(-1, LANES, 2).transpose(1, 0, 2).reshape(LANES, -1)


@cocotb.test()
async def two_frames_decoded_from_the_lanes(dut) -> None:
    content = await show_two_frames(dut, NCAM, WIDTH, HEIGHT, PIXELS_PER_WORD, 5 * FAST_NS)

    bits = lane_bits(DUMP.read_text().strip())
    phase = tmds.clock_phase(bits[3])
    words = [tmds.words_from_bits(bits[k], phase) for k in range(3)]
    de, control, data = zip(*(tmds.decode(w) for w in words), strict=True)
    assert (de[0] == de[1]).all() and (de[1] == de[2]).all(), "the three lanes leave the data period together"
    for k in (1, 2):
        assert set(control[k][~de[k]]) == {0}, f"lane {k}: DVI sends only C1 C0 = 00 on lanes 1 and 2"
    # A receiver holds the syncs through the data period at their last control value.
    last = np.maximum.accumulate(np.where(de[0], -1, np.arange(len(de[0]))))
    assert last[0] >= 0, "the recording starts in a data period: no syncs known"
    held = control[0][last]
    hsync, vsync = held & 1, held >> 1 & 1
    rgb = np.stack([np.where(de[2 - k], data[2 - k], 0) for k in range(3)], axis=1)  # red, green, blue
    expected = content.expected(ZOOM_SHIFT, 4) * 17  # a 4-bit channel n sent as the byte nn
    visible = check_frames(hsync, vsync, rgb, expected)
    shown = np.flatnonzero(visible)
    first = shown[: display.SCREEN_W * display.SCREEN_H]
    imageio.imwrite(PICTURE, rgb[first].reshape(display.SCREEN_H, display.SCREEN_W, 3).astype(np.uint8))
    span = slice(shown[0], shown[-1] + 1)
    assert (de[0][span] == visible[span]).all(), "the data enable is exactly the picture"

    for k in range(3):
        disparity = tmds.running_disparity(words[k], de[k])
        worst = int(np.abs(disparity).max())
        assert worst <= tmds.DISPARITY_BOUND, f"lane {k}: running disparity reached {worst}"
        assert worst > 0, f"lane {k}: never unbalanced: the picture does not exercise the balancing"
