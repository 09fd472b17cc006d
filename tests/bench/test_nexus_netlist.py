# SPDX-License-Identifier: MIT
"""The Nexus netlist repair: exactly the CCU2 carry-ins tied to a VLO are disconnected, nothing else changes."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from robobench.errors import RobobenchError
from robobench.toolchain.nexus_netlist import repaired


def _netlist() -> dict:
    # bit 2: a VLO's constant 0; bit 3: a VHI's 1; bit 9: a carry out. The chain head's CIN is the VLO's, the
    # second CCU2 takes the first's COUT, a third starts at 1 (VHI), and the VLO also drives a LUT input.
    cells = {
        "lo": {"type": "VLO", "port_directions": {"Z": "output"}, "connections": {"Z": [2]}},
        "hi": {"type": "VHI", "port_directions": {"Z": "output"}, "connections": {"Z": [3]}},
        "head": {"type": "CCU2", "port_directions": {"CIN": "input", "COUT": "output", "A0": "input"},
                 "connections": {"CIN": [2], "COUT": [9], "A0": [2]}},
        "next": {"type": "CCU2", "port_directions": {"CIN": "input"}, "connections": {"CIN": [9]}},
        "one": {"type": "CCU2", "port_directions": {"CIN": "input"}, "connections": {"CIN": [3]}},
        "lut": {"type": "LUT4", "port_directions": {"A": "input"}, "connections": {"A": [2]}},
    }
    return {"modules": {"top": {"attributes": {"top": "00000000000000000000000000000001"}, "cells": cells}}}


def test_only_the_carry_ins_tied_to_vlo_are_disconnected(tmp_path: Path) -> None:
    source = tmp_path / "design.json"
    source.write_text(json.dumps(_netlist()))
    fixed = repaired(source)
    assert fixed == tmp_path / "design.nexus.json"
    assert json.loads(source.read_text()) == _netlist(), "yosys' netlist stays as yosys wrote it"
    cells = json.loads(fixed.read_text())["modules"]["top"]["cells"]
    expected = _netlist()["modules"]["top"]["cells"]
    del expected["head"]["connections"]["CIN"], expected["head"]["port_directions"]["CIN"]
    assert cells == expected


def test_a_netlist_without_such_carry_ins_is_read_as_it_is(tmp_path: Path) -> None:
    netlist = _netlist()
    netlist["modules"]["top"]["cells"]["head"]["connections"]["CIN"] = [3]
    source = tmp_path / "design.json"
    source.write_text(json.dumps(netlist))
    assert repaired(source) == source and not (tmp_path / "design.nexus.json").exists()


def test_a_netlist_without_one_top_module_is_refused(tmp_path: Path) -> None:
    source = tmp_path / "design.json"
    source.write_text(json.dumps({"modules": {"a": {"cells": {}}, "b": {"cells": {}}}}))
    with pytest.raises(RobobenchError, match=r"design.json: expected one module with the top attribute, found 0"):
        repaired(source)
