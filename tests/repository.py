# SPDX-License-Identifier: MIT
"""The repository the tests belong to: they read its cores, reports and fixtures, and run robobench in it."""

from pathlib import Path

REPOSITORY = Path(__file__).resolve().parents[1]
