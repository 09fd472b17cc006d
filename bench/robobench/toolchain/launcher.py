# SPDX-License-Identifier: MIT
"""EDALIZE_LAUNCHER: run an edalize tool command line with the PyPI build of that tool.

edalize's Makefiles call ``$(EDALIZE_LAUNCHER) [env K=V ...] TOOL ARGS...``. This maps TOOL:

- ``yosys``: the Tcl bridge (:mod:`robobench.toolchain.yosys`), since neither PyPI yosys has Tcl;
- ``nextpnr-*``, ``ecppack``, ``icepack``, ...: the ``yowasp-*`` command of the same name, with
  ``--report nextpnr_report.json`` added to nextpnr so every build leaves a machine-readable report;
  ``nextpnr-himbaechel`` runs the wheel of the part's micro-architecture (``--device GW...``: the Gowin one);
- anything else (verilator, make, vendor tools): run as given, found on PATH.

When ``ROBOBENCH_STAGES`` names a file (``robobench run`` sets it to ``stages.jsonl`` in the build directory),
each command's wall time, peak memory (the operating system's rusage of its processes) and exit status are
appended to it: one line per stage (synthesis, place and route, bitstream).
"""

from __future__ import annotations

import json
import os
import resource
import subprocess
import sys
import time
from collections.abc import Sequence

from robobench.errors import RobobenchError
from robobench.toolchain import yosys
from robobench.toolchain.environment import find_program

YOWASP_TOOLS = frozenset({
    "nextpnr-ecp5", "nextpnr-ice40", "nextpnr-himbaechel-gowin",
    "ecppack", "ecpbram", "ecppll", "ecpunpack", "ecpmulti",
    "icepack", "icebram", "icepll", "iceunpack", "icemulti",
})
# edalize calls every himbaechel micro-architecture nextpnr-himbaechel; the wheel is chosen by the part's prefix.
HIMBAECHEL_UARCHES = {"GW": "gowin"}
NEXTPNR_REPORT = "nextpnr_report.json"
NEXTPNR_ROUTED = "nextpnr_routed.json"  # the routed netlist: packed SLICEs (ECP5), clock sources
STAGES = "stages.jsonl"
STAGES_VARIABLE = "ROBOBENCH_STAGES"


def split_env_prefix(argv: Sequence[str]) -> tuple[dict[str, str], list[str]]:
    """Split ``env K=V ... TOOL ARGS`` (edalize's form for per-command variables)."""
    words = list(argv)
    assignments: dict[str, str] = {}
    if words and words[0] == "env":
        words.pop(0)
        while words and "=" in words[0] and not words[0].startswith("-"):
            key, _, value = words.pop(0).partition("=")
            assignments[key] = value
    return assignments, words


def himbaechel_build(args: Sequence[str]) -> str:
    """nextpnr-himbaechel's PyPI build for the part after ``--device``: one wheel per micro-architecture."""
    words = list(args)
    device = words[words.index("--device") + 1] if "--device" in words[:-1] else ""
    uarch = next((name for prefix, name in HIMBAECHEL_UARCHES.items() if device.upper().startswith(prefix)), None)
    if uarch is None:
        raise RobobenchError(f"nextpnr-himbaechel --device {device or '(none)'}: expected a part starting with "
                             f"one of {', '.join(HIMBAECHEL_UARCHES)}")
    return f"nextpnr-himbaechel-{uarch}"


def command_for(tool: str, args: Sequence[str]) -> list[str]:
    """The command line that runs ``tool args`` with the PyPI tools."""
    args = list(args)
    if tool == "nextpnr-himbaechel":
        tool = himbaechel_build(args)
    if tool in YOWASP_TOOLS:
        if tool.startswith("nextpnr-") and "--report" not in args and "--gui" not in args:
            args += ["--report", NEXTPNR_REPORT]
        if tool in ("nextpnr-ecp5", "nextpnr-ice40") and "--write" not in args and "--gui" not in args:
            args += ["--write", NEXTPNR_ROUTED]
        return [find_program(f"yowasp-{tool}"), *args]
    return [find_program(tool), *args]


def main(argv: Sequence[str]) -> int:
    assignments, words = split_env_prefix(argv)
    if not words:
        print("robobench.toolchain: usage: python -m robobench.toolchain TOOL [ARGS...]", file=sys.stderr)
        return 2
    env = {**os.environ, **assignments}
    tool, args = words[0], words[1:]
    start = time.monotonic()
    try:
        command = None if tool == "yosys" else command_for(tool, args)
        status = yosys.run_cli(args, env) if command is None else subprocess.call(command, env=env)
    except RobobenchError as error:
        print(f"robobench: {error}", file=sys.stderr)
        status = 2
    if env.get(STAGES_VARIABLE):
        record_stage(env[STAGES_VARIABLE], tool, time.monotonic() - start, status)
    return status


def record_stage(path: str, tool: str, seconds: float, status: int) -> None:
    """Append this stage's measurements; ru_maxrss of the children is the largest one's peak, in KiB on Linux."""
    peak_kib = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    line = {"stage": tool, "seconds": round(seconds, 3), "peak_memory_mb": round(peak_kib / 1024, 1),
            "exit": status}
    with open(path, "a") as stages:
        stages.write(json.dumps(line) + "\n")
