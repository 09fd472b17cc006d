# SPDX-License-Identifier: MIT
"""An OV7670 on its parallel bus, for cocotb: plays numpy images with the sensor's frame timing
(robobench.sim.ov7670: the byte format and the data sheet's timing). The sensor changes VSYNC, HREF and D after
PCLK's falling edge; the FPGA samples on the rising edge. Smaller frames scale the blanking down (the cores are
parameterized, so are the tests).
"""

from __future__ import annotations

import numpy as np
from cocotb.clock import Clock
from cocotb.triggers import ClockCycles, FallingEdge

from robobench.sim.ov7670 import DATASHEET, RGB444, RGB565, Timing, pixel_bytes

__all__ = ["RGB444", "RGB565", "Ov7670", "Timing", "pixel_bytes"]


class Ov7670:
    """Drives pclk, vsync, href and d of a DUT."""

    def __init__(self, pclk, vsync, href, d, fmt: int, timing: Timing = DATASHEET, period_ns: int = 40) -> None:
        self.pclk, self.vsync, self.href, self.d = pclk, vsync, href, d
        self.fmt, self.timing = fmt, timing
        self.vsync.value = 0
        self.href.value = 0
        self.d.value = 0
        self.clock = Clock(pclk, period_ns, unit="ns").start()

    async def _idle(self, pclks: int) -> None:
        self.href.value = 0
        if pclks > 0:
            await ClockCycles(self.pclk, pclks, rising=False)

    async def _line(self, row: np.ndarray) -> None:
        self.href.value = 1
        d, falling = self.d, FallingEdge(self.pclk)
        for value in row.tolist():
            d.value = value
            await falling
        self.href.value = 0

    async def frame(self, image: np.ndarray, vsync: bool = True, lines: int | None = None,
                    extra_lines: int = 0, line_bytes: int | None = None) -> None:
        """Play one frame. Faults for the tests: no VSYNC, only `lines` lines, `extra_lines` more lines
        (of the first row's data), lines of `line_bytes` bytes instead of two per pixel."""
        t = self.timing
        data = pixel_bytes(image, self.fmt)
        line_pclks = 2 * (data.shape[1] // 2 + t.h_blank)
        await FallingEdge(self.pclk)
        if vsync:
            self.vsync.value = 1
            await self._idle(t.vsync_lines * line_pclks)
            self.vsync.value = 0
        await self._idle(t.back_porch_lines * line_pclks)
        rows = list(data[: lines if lines is not None else len(data)]) + [data[0]] * extra_lines
        for row in rows:
            row = row[:line_bytes] if line_bytes is not None and line_bytes <= len(row) else (
                np.concatenate([row, row[: (line_bytes or len(row)) - len(row)]]))
            await self._line(row)
            await self._idle(max(line_pclks - len(row), 2))  # a long line eats into the blanking, not past it
        await self._idle(t.front_porch_lines * line_pclks)
