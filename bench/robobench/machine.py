# SPDX-License-Identifier: MIT
"""The machine a measurement ran on, as the measurement scripts name it in what they commit."""

from __future__ import annotations

import os
import platform
from pathlib import Path


def cpu_model() -> str:
    for line in Path("/proc/cpuinfo").read_text().splitlines() if Path("/proc/cpuinfo").is_file() else []:
        if line.startswith("model name"):
            return line.split(":", 1)[1].strip()
    return platform.processor() or "unknown CPU"


def describe() -> str:
    """``host (CPU, N cores)``."""
    return f"{platform.node()} ({cpu_model()}, {os.cpu_count()} cores)"
