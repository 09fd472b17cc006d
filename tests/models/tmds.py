# SPDX-License-Identifier: MIT
"""A TMDS receiver's decoding, from DVI 1.0 section 3.2 (not from the encoder in cores/display/dvi): the four
control tokens, the data character's decoding (bit 9 set: bits 7:0 were inverted; bit 8 set: XOR chain, clear:
XNOR chain), word alignment on the clock lane, and the running disparity of what was sent."""

from __future__ import annotations

import numpy as np

# Control tokens as q_out[9:0] (the standard lists them q_out[0:9], bit 0 first), keyed by (C1, C0).
CONTROL_TOKENS = {0b1101010100: (0, 0), 0b0010101011: (0, 1), 0b0101010100: (1, 0), 0b1010101011: (1, 1)}
CLOCK_CHARACTER = 0b0000011111  # the clock lane: one pixel period, high for the first five bits
# The standard's balancing keeps the running disparity (ones minus zeros sent since the control period) within
# +-8: from 0, a character moves it by N1 - N0 of its 8 data bits (at most 8) only when it is 0, and otherwise
# toward zero or by less than it stands from the limit (the four cases of the algorithm's second stage).
DISPARITY_BOUND = 8


def words_from_bits(bits: np.ndarray, phase: int) -> np.ndarray:
    """10-bit characters from a lane's serial bits (first sent first) starting at ``phase``; bit 0 first sent."""
    usable = (len(bits) - phase) // 10 * 10
    chunks = bits[phase:phase + usable].reshape(-1, 10).astype(np.int64)
    return (chunks << np.arange(10)).sum(axis=1)


def clock_phase(clock_bits: np.ndarray) -> int:
    """The bit offset where the clock lane's characters are CLOCK_CHARACTER: the receiver's word boundary."""
    for phase in range(10):
        words = words_from_bits(clock_bits, phase)
        if len(words) and (words == CLOCK_CHARACTER).all():
            return phase
    raise AssertionError("no bit offset makes the clock lane a steady 0000011111 character")


def decode(words: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(de, control bits (C1 << 1 | C0, -1 in data periods), data byte (-1 in control periods)) per character."""
    control = np.full(len(words), -1, dtype=np.int64)
    for token, (c1, c0) in CONTROL_TOKENS.items():
        control[words == token] = c1 << 1 | c0
    de = control < 0
    q = np.where(words >> 9 & 1, words ^ 0xFF, words) & 0x1FF  # undo the inversion of bits 7:0
    bits = (q[:, None] >> np.arange(9)) & 1
    data = bits[:, 0].copy()
    xor_chain = bits[:, 8] == 1
    for i in range(1, 8):
        step = bits[:, i] ^ bits[:, i - 1]
        data |= np.where(xor_chain, step, 1 - step) << i
    return de, control, np.where(de, data, -1)


def running_disparity(words: np.ndarray, de: np.ndarray) -> np.ndarray:
    """Ones minus zeros sent since the last control character, after each character (0 in control periods)."""
    ones = ((words[:, None] >> np.arange(10)) & 1).sum(axis=1)
    total = np.cumsum(np.where(de, 2 * ones - 10, 0))
    last_control = np.maximum.accumulate(np.where(de, -1, np.arange(len(words))))
    return total - np.where(last_control >= 0, total[last_control.clip(0)], 0)
