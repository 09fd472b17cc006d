# SPDX-License-Identifier: MIT
"""EDALIZE_LAUNCHER: run an edalize tool command line with the PyPI build of that tool.

edalize's Makefiles call ``$(EDALIZE_LAUNCHER) [env K=V ...] TOOL ARGS...``. This maps TOOL:

- ``yosys``: the Tcl bridge (:mod:`robobench.toolchain.yosys`), since neither PyPI yosys has Tcl;
- ``nextpnr-*`` and the packers (``ecppack``, ``icepack``, ``prjoxide``, ``gmpack``, ...): the ``yowasp-*`` command
  of the same name (prjoxide comes in the nextpnr-nexus wheel, gmpack in the GateMate one), with
  ``--report nextpnr_report.json`` added to nextpnr so every build leaves a machine-readable report;
  ``nextpnr-himbaechel`` runs the wheel of the part's micro-architecture (``--device GW...``: the Gowin one);
  nextpnr-nexus reads the yosys netlist through :mod:`robobench.toolchain.nexus_netlist`'s one repair;
  a nextpnr given no ``--json`` (the GateMate post-build hook) is completed from the build's EDAM file;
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
from pathlib import Path

import yaml

from robobench.errors import RobobenchError
from robobench.flows import OPEN_NEXTPNR
from robobench.toolchain import nexus_netlist, yosys
from robobench.toolchain.environment import WHEEL_TOOLS, find_program

YOWASP_TOOLS = frozenset({*OPEN_NEXTPNR, *WHEEL_TOOLS})
# edalize calls every himbaechel micro-architecture nextpnr-himbaechel; the wheel is chosen by the part's prefix.
HIMBAECHEL_UARCHES = {"GW": "gowin", "CCGM": "gatemate"}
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


def load_edam(work_root: Path, purpose: str) -> tuple[Path, dict]:
    """The one EDAM file (``*.eda.yml``) of a fusesoc work root and what it holds; ``purpose`` says in the error
    what needed it."""
    edams = sorted(work_root.glob("*.eda.yml"))
    if len(edams) != 1:
        raise RobobenchError(f"{purpose} in {work_root.resolve()}: expected the one *.eda.yml of a fusesoc work root, "
                             f"found {len(edams)}")
    return edams[0], yaml.safe_load(edams[0].read_text())


def from_edam(args: Sequence[str], work_root: Path) -> list[str]:
    """A nextpnr hook's arguments completed as edalize's nextpnr tool would write them: the log, the device and
    nextpnr_options of the build's flow options and its yosys netlist, read from the work root's EDAM file."""
    path, edam = load_edam(work_root, "nextpnr without --json")
    options = edam.get("flow_options") or {}
    if not options.get("device"):
        raise RobobenchError(f"{path}: flow_options has no device for nextpnr --device")
    log = [] if {"-l", "--log"} & set(args) else ["-l", "next.log"]
    return [*log, "--device", str(options["device"]), *map(str, options.get("nextpnr_options") or []), *args,
            "--json", f"{edam['name']}.json"]


def command_for(tool: str, args: Sequence[str], work_root: Path = Path(".")) -> list[str]:
    """The command line that runs ``tool args`` with the PyPI tools, in the build's work root."""
    args = list(args)
    batch_nextpnr = tool.startswith("nextpnr-") and "--gui" not in args  # a GUI session is the user's, files and all
    if batch_nextpnr and "--json" not in args:
        args = from_edam(args, work_root)
    if tool == "nextpnr-himbaechel":
        tool = himbaechel_build(args)
    if tool == "nextpnr-nexus" and "--json" in args[:-1]:
        at = args.index("--json") + 1
        args[at] = str(nexus_netlist.repaired(work_root / args[at]))
    if tool in YOWASP_TOOLS:
        if batch_nextpnr:
            for option, output in (("--report", NEXTPNR_REPORT), ("--write", NEXTPNR_ROUTED)):
                if option not in args:
                    args += [option, output]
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
        status = yosys.run_cli(args, env) if tool == "yosys" else subprocess.call(command_for(tool, args), env=env)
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
