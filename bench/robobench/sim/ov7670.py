# SPDX-License-Identifier: MIT
"""The OV7670's output, shared by the cocotb camera model (tests/models/ov7670.py) and the closed loop's harness:
the byte format of a pixel and the frame timing.

Per the data sheet's VGA timing, a line is 784 pixel times of which HREF is high for 640, a frame is 510
lines: VSYNC high for 3, 17 lines before the first HREF, 480 lines, 10 after. An RGB pixel is two bytes,
so two PCLKs.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

RGB565, RGB444 = 0, 1
SOURCE_WIDTH, SOURCE_HEIGHT = 640, 480


@dataclass(frozen=True)
class Timing:
    h_blank: int = 144  # pixel times of a line without HREF
    vsync_lines: int = 3
    back_porch_lines: int = 17
    front_porch_lines: int = 10

    @staticmethod
    def small() -> Timing:
        """Blanking for the small test frames and the closed loop: the same shape, a fraction of the length (the
        app benches run the capture RTL at it)."""
        return Timing(h_blank=6, vsync_lines=1, back_porch_lines=2, front_porch_lines=1)

    def frame_pclks(self, width: int = SOURCE_WIDTH, height: int = SOURCE_HEIGHT) -> int:
        lines = self.vsync_lines + self.back_porch_lines + height + self.front_porch_lines
        return 2 * (width + self.h_blank) * lines


DATASHEET = Timing()


def pixel_bytes(image: np.ndarray, fmt: int) -> np.ndarray:
    """(H, W, 3) 8-bit RGB -> (H, 2W) bytes in the sensor's output order."""
    r, g, b = (image[..., k].astype(np.uint16) for k in range(3))
    if fmt == RGB565:
        r5, g6, b5 = r >> 3, g >> 2, b >> 3
        first, second = (r5 << 3) | (g6 >> 3), ((g6 & 7) << 5) | b5
    else:  # RGB444, "xR GB"
        first, second = r >> 4, ((g >> 4) << 4) | (b >> 4)
    out = np.empty((image.shape[0], 2 * image.shape[1]), dtype=np.uint8)
    out[:, 0::2], out[:, 1::2] = first, second
    return out
