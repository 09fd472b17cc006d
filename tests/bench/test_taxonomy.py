# SPDX-License-Identifier: MIT
"""The classification tables of robobench.taxonomy map every native name into one of its CLASSES."""

from __future__ import annotations

from robobench import taxonomy


def _tables() -> dict[str, dict[str, tuple[str, str]]]:
    return {name: value for name, value in vars(taxonomy).items()
            if isinstance(value, dict) and value and all(isinstance(v, tuple) and len(v) == 2
                                                         and all(isinstance(x, str) for x in v)
                                                         for v in value.values())}


def test_the_tables_are_found() -> None:
    assert {"OPEN_FLOW", "DIAMOND", "VIVADO", "QUARTUS", "GOWIN_EDA", "ISE", "NEXUS", "GATEMATE"} <= set(_tables())


def test_every_table_maps_into_the_classes() -> None:
    wrong = {(table, name, mapped[0]) for table, rows in _tables().items() for name, mapped in rows.items()
             if mapped[0] not in taxonomy.CLASSES}
    assert not wrong
