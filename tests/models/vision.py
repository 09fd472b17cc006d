# SPDX-License-Identifier: MIT
"""Reference model of color detection, written from the library's specification (docs/algorithms.md part A and
the module headers), not from the RTL: numpy over a whole frame."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

COLORS = {"off": 0b000, "blue": 0b001, "green": 0b010, "cyan": 0b011,
          "red": 0b100, "magenta": 0b101, "yellow": 0b110, "white": 0b111}
HIGH, LOW = 10, 5
CENTER_SHIFT = 3
CENTRE_OUT = (3, 4, 2, 5, 1, 6, 0, 7)


def to_rgb444(image: np.ndarray) -> np.ndarray:
    """(H, W, 3) 8-bit RGB -> (H, W, 3) 4-bit channels, as the camera's RGB444 or RGB565 output becomes."""
    return (image >> 4).astype(np.uint8)


def pack444(rgb4: np.ndarray) -> np.ndarray:
    """(H, W, 3) 4-bit channels -> (H, W) 12-bit words {r, g, b}."""
    rgb4 = rgb4.astype(np.uint16)
    return (rgb4[..., 0] << 8) | (rgb4[..., 1] << 4) | rgb4[..., 2]


def passes(rgb4: np.ndarray, color: int, high: int = HIGH, low: int = LOW) -> np.ndarray:
    """Boolean mask: selected channels >= high, the others <= low; color 0 (off) passes nothing."""
    if color == 0:
        return np.zeros(rgb4.shape[:2], dtype=bool)
    mask = np.ones(rgb4.shape[:2], dtype=bool)
    for channel, bit in enumerate((0b100, 0b010, 0b001)):
        values = rgb4[..., channel]
        mask &= (values >= high) if color & bit else (values <= low)
    return mask


def default_thresholds(width: int, height: int) -> list[int]:
    first = width * height // 150
    return [first << k for k in range(7)]


@dataclass(frozen=True)
class Detection:
    count: int
    histogram: tuple[int, ...]
    proximity: int
    centroid: int  # bit k = bin k, bit 0 leftmost


def detect_from_counts(histogram: list[int], thresholds: list[int], center_shift: int = CENTER_SHIFT) -> Detection:
    count = sum(histogram)
    proximity = sum(count >= t for t in thresholds)
    if proximity == 0:
        return Detection(count, tuple(histogram), 0, 0)
    # The most populated bin; of equal ones the nearest the centre, 3 before 4.
    peak = max(CENTRE_OUT, key=lambda k: (histogram[k], -CENTRE_OUT.index(k)))
    h3, h4 = histogram[3], histogram[4]
    if peak in (3, 4) and abs(h3 - h4) <= (h3 + h4) >> center_shift:
        return Detection(count, tuple(histogram), proximity, 0b0001_1000)
    return Detection(count, tuple(histogram), proximity, 1 << peak)


def detect(mask: np.ndarray, thresholds: list[int] | None = None, center_shift: int = CENTER_SHIFT) -> Detection:
    height, width = mask.shape
    thresholds = thresholds or default_thresholds(width, height)
    columns = mask.sum(axis=0)
    bins = [int(columns[k * width // 8:(k + 1) * width // 8].sum()) for k in range(8)]
    return detect_from_counts(bins, thresholds, center_shift)


def merge_two(left: Detection, right: Detection, thresholds: list[int], center_shift: int = CENTER_SHIFT) -> Detection:
    """Two side-by-side cameras as one, by the paper's rule: "the unified centroid comes from the maximum over both
    histograms". The 16 bins of the wider view (the left camera's first) map to the 8 output bits two by two, so
    the outer edge of either camera is the end bit on its side; the centroid is the output bit of the highest of
    the 16 bins (of maxima in several output bins, the one nearest the centre, as for one camera); the proximity
    counts both cameras' pixels. The centred rule is one camera's, on the highest bin each of output bits 3 and 4
    covers. The histogram returned is those 8 output values."""
    wide = list(left.histogram) + list(right.histogram)
    total = sum(wide)
    proximity = sum(total >= t for t in thresholds)
    outputs = [max(wide[2 * j], wide[2 * j + 1]) for j in range(8)]
    if proximity == 0:
        return Detection(total, tuple(outputs), 0, 0)
    highest = max(wide)
    holding = {k // 2 for k, value in enumerate(wide) if value == highest}
    peak = next(j for j in CENTRE_OUT if j in holding)
    m3, m4 = outputs[3], outputs[4]
    if peak in (3, 4) and abs(m3 - m4) <= (m3 + m4) >> center_shift:
        return Detection(total, tuple(outputs), proximity, 0b0001_1000)
    return Detection(total, tuple(outputs), proximity, 1 << peak)
