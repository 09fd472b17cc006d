# SPDX-License-Identifier: MIT
"""The cocotb side of tests/cores/hdl/word_player.v: write a sequence of words to the player's FILE and play it."""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

from cocotb.triggers import FallingEdge, RisingEdge


async def play(file: Path, words: Iterable[int], play_pin, length_pin, busy_pin) -> None:
    """Write ``words`` (hex, a word a line) to ``file``, raise play with their count, and return on the falling
    edge that puts the last word on the pins."""
    lines = list(map("{:x}".format, words))
    file.write_text("\n".join(lines) + "\n")
    length_pin.value = len(lines)
    play_pin.value = 1
    await RisingEdge(busy_pin)
    play_pin.value = 0
    await FallingEdge(busy_pin)
