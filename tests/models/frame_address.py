# SPDX-License-Identifier: MIT
"""The frame buffer's address format, from its statement in cores/vision/frame_buffer/frame_address.vh: pixel p
of a buffer storing P pixels a word is lane p % P of word p // P, at address (word << ceil(log2 P)) | lane. The
RTL counts these addresses and never divides; this model divides."""

from __future__ import annotations

import numpy as np


def lane_bits(per_word: int) -> int:
    return (per_word - 1).bit_length()


def address(pixel: int, per_word: int) -> int:
    word, lane = divmod(pixel, per_word)
    return (word << lane_bits(per_word)) | lane


def per_word_default(processed_frame: int) -> int:
    """camera_line's and follower's default: a pixel a word with the paper's architecture, three without."""
    return 1 if processed_frame else 3


class FrameBuffer:
    """What a frame buffer holds after a sequence of writes, by the rule cores/vision/frame_buffer/frame_buffer.v
    states: a packed word is stored when its top lane (or the frame's last pixel) is written, and only if its lanes
    came in order from lane 0; until then nothing of it changes. With one pixel a word every write is stored."""

    def __init__(self, width: int, height: int, per_word: int) -> None:
        self.width, self.height, self.per_word = width, height, per_word
        self.pixels = np.zeros(width * height, dtype=np.uint16)
        self.held: dict[int, int] = {}  # lane -> pixel value, of held_word
        self.held_word: int | None = None
        self.filled = 0

    def write(self, pixel: int, value: int) -> None:
        word, lane = divmod(pixel, self.per_word)
        completes = lane == self.per_word - 1 or pixel == self.width * self.height - 1
        in_order = lane == 0 or (self.held_word == word and self.filled == lane)
        lanes = {**(self.held if self.held_word == word else {}), lane: value}
        if completes:
            if in_order:
                for held_lane, held_value in lanes.items():
                    self.pixels[word * self.per_word + held_lane] = held_value
            self.filled = 0
        else:
            self.held, self.held_word = lanes, word
            self.filled = lane + 1 if in_order else 0

    def write_rows(self, image: np.ndarray, rows: int | None = None, columns: int | None = None) -> None:
        """The camera's raster of ``image`` (H, W), cut to its first ``rows`` lines of ``columns`` pixels."""
        for y in range(self.height if rows is None else rows):
            for x in range(self.width if columns is None else columns):
                self.write(y * self.width + x, int(image[y, x]))

    def frame(self) -> np.ndarray:
        return self.pixels.reshape(self.height, self.width).copy()
