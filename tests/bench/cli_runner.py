# SPDX-License-Identifier: MIT
"""`robobench ...` as a user runs it: a child process from the repository root, its output captured."""

from __future__ import annotations

import subprocess
import sys

from repository import REPOSITORY


def robobench(*args: str, timeout: float = 600) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "robobench.cli", *args], capture_output=True, text=True,
                          cwd=REPOSITORY, timeout=timeout)
