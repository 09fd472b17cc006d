# SPDX-License-Identifier: MIT
"""An OV7670 on its parallel bus, for cocotb: plays numpy images with the sensor's frame timing
(robobench.sim.ov7670: the byte format and the data sheet's timing). The sensor changes VSYNC, HREF and D after
PCLK's falling edge; the FPGA samples on the rising edge. Smaller frames scale the blanking down (the cores are
parameterized, so are the tests).

The pins are driven by tests/cores/hdl/word_player.v from a sequence this model computes a frame at a time (a
word per PCLK), so the bench pays for a frame in numpy rather than for every PCLK in Python.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np
from cocotb.clock import Clock
from cocotb.triggers import Timer

from models import word_player
from robobench.sim.ov7670 import DATASHEET, RGB444, RGB565, Timing, pixel_bytes

__all__ = ["HREF", "RGB444", "RGB565", "VSYNC", "Ov7670", "Timing", "bus_words", "pixel_bytes"]

VSYNC, HREF = 1 << 9, 1 << 8  # a player word: {vsync, href, d[7:0]}


def bus_words(data: np.ndarray, timing: Timing, held: int = 0, vsync: bool = True, lines: int | None = None,
              extra_lines: int = 0, line_bytes: int | None = None) -> np.ndarray:
    """The pins a PCLK at a time for one frame of (H, 2W) sensor bytes: VSYNC for its lines, the back porch, each
    line's bytes under HREF then its horizontal blanking, the front porch. D holds its last byte (``held`` before
    the first) while HREF is low. Faults for the tests: no VSYNC, only ``lines`` lines, ``extra_lines`` more lines
    (of the first row's data), lines of ``line_bytes`` bytes instead of two per pixel (a long line eats into the
    blanking, not past it)."""
    line_pclks = 2 * (data.shape[1] // 2 + timing.h_blank)
    words: list[np.ndarray] = []

    def idle(pclks: int, flags: int = 0) -> None:
        words.append(np.full(max(pclks, 0), flags | held, dtype=np.uint16))

    if vsync:
        idle(timing.vsync_lines * line_pclks, VSYNC)
    idle(timing.back_porch_lines * line_pclks)
    rows = list(data[: lines if lines is not None else len(data)]) + [data[0]] * extra_lines
    for row in rows:
        row = row[:line_bytes] if line_bytes is not None and line_bytes <= len(row) else (
            np.concatenate([row, row[: (line_bytes or len(row)) - len(row)]]))
        words.append(HREF | row.astype(np.uint16))
        held = int(row[-1])
        idle(max(line_pclks - len(row), 2))
    idle(timing.front_porch_lines * line_pclks)
    return np.concatenate(words)


class Ov7670:
    """Drives one word_player of {VSYNC, HREF, D} words: its PCLK (a clock of ``period_ns``), and ``play``,
    ``length`` and ``busy``; ``file`` is the player's FILE, in the simulator's working directory."""

    def __init__(self, pclk, play, length, busy, file: str, fmt: int, timing: Timing = DATASHEET,
                 period_ns: int = 40) -> None:
        self.pclk, self.play, self.length, self.busy = pclk, play, length, busy
        self.file, self.fmt, self.timing = Path(file), fmt, timing
        self.held = 0  # D after the last frame
        self.play.value = 0
        self.length.value = 0
        self.period_ns = period_ns
        self.clock = Clock(pclk, period_ns, unit="ns").start()

    async def stop_pclk(self, ns: int) -> None:
        """PCLK stops (low) for ``ns`` and starts again: a loose cable, or a sensor reset by a brown-out."""
        self.clock.cancel()
        self.pclk.value = 0
        await Timer(ns, unit="ns")
        self.clock = Clock(self.pclk, self.period_ns, unit="ns").start()

    async def frame(self, image: np.ndarray, vsync: bool = True, lines: int | None = None,
                    extra_lines: int = 0, line_bytes: int | None = None,
                    edit: Callable[[np.ndarray], np.ndarray] | None = None) -> None:
        """Play one frame (faults as bus_words takes them, or ``edit`` of its pin words: a glitch); return on its
        last PCLK."""
        words = bus_words(pixel_bytes(image, self.fmt), self.timing, self.held, vsync, lines, extra_lines,
                          line_bytes)
        words = edit(words) if edit is not None else words
        self.held = int(words[-1]) & 0xFF
        await word_player.play(self.file, words.tolist(), self.play, self.length, self.busy)
