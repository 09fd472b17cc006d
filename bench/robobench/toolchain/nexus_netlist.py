# SPDX-License-Identifier: MIT
"""The one netlist repair the open Nexus flow needs between the PyPI yosys and nextpnr-nexus.

yosys 0.70's synth_nexus maps with abc9, which ties the carry-in of each carry chain's first CCU2 to a VLO cell's
constant 0 (yosys issue #4081); nextpnr-nexus 0.11 accepts a chain's CIN only from another CCU2 or unconnected,
where the carry-in is 0, and stops ("CIN net ... driven by non-CCU2 cell"). Disconnecting exactly those CINs gives
the netlist yosys wrote before abc9, with the same function. A CIN tied to VHI (carry-in 1) is left alone.
"""

from __future__ import annotations

import json
from pathlib import Path

from robobench.errors import RobobenchError
from robobench.fileio import write_atomically


def top_module(netlist: dict, path: Path) -> dict:
    tops = [m for m in netlist.get("modules", {}).values() if int(str(m.get("attributes", {}).get("top", 0)), 2)]
    if len(tops) != 1:
        raise RobobenchError(f"{path}: expected one module with the top attribute, found {len(tops)}")
    return tops[0]


def disconnect_constant_carry_ins(netlist: dict, path: Path) -> int:
    """Disconnect every CCU2 CIN driven by a VLO cell, in place; the number disconnected."""
    cells = top_module(netlist, path)["cells"].values()
    low = {bit for cell in cells if cell["type"] == "VLO" for bit in cell["connections"].get("Z", [])}
    tied = [cell for cell in cells if cell["type"] == "CCU2" and cell["connections"].get("CIN", [None])[0] in low]
    for cell in tied:
        del cell["connections"]["CIN"]
        cell.get("port_directions", {}).pop("CIN", None)
    return len(tied)


def repaired(path: Path) -> Path:
    """The netlist nextpnr-nexus can read: ``X.json`` itself, or ``X.nexus.json`` beside it with the carry-ins
    disconnected (the yosys netlist stays as yosys wrote it)."""
    netlist = json.loads(path.read_text())
    if not disconnect_constant_carry_ins(netlist, path):
        return path
    fixed = path.with_suffix(".nexus.json")
    write_atomically(fixed, json.dumps(netlist))
    return fixed
