# SPDX-License-Identifier: MIT
"""The part a target builds for, read from its nextpnr options as nextpnr reads them (serv's servant.core has
every one of these forms): the ECP5's SERDES variants and speed, an iCE40 package nextpnr picks by default, and
the HX4K as the 8K die bonded to 4K."""

from __future__ import annotations

import pytest

from robobench.errors import RobobenchError
from robobench.flows import ecp5_part, ice40_part


@pytest.mark.parametrize(("options", "part"), [
    (["--85k", "--package", "CABGA381"], "LFE5U-85F-6BG381C"),
    (["--um-45k", "--package", "CABGA381", "--speed", "8"], "LFE5UM-45F-8BG381C"),
    (["--package", "CABGA381", "--um5g-85k"], "LFE5UM5G-85F-8BG381C"),  # the 5G parts come in speed 8 only
    (["--package", "CSFBGA285", "--25k"], "LFE5U-25F-6MG285C"),
])
def test_an_ecp5_part_from_its_options(options: list[str], part: str) -> None:
    assert ecp5_part({"nextpnr_options": options}) == part


@pytest.mark.parametrize(("options", "part"), [
    (["--hx1k", "--package", "tq144", "--freq", "32"], "iCE40HX1K-TQ144"),
    (["--up5k", "--freq", "16"], "iCE40UP5K-SG48"),  # nextpnr's default package for the UP5K
    (["--hx8k"], "iCE40HX8K-CT256"),
    (["--hx8k", "--package", "tq144:4k"], "iCE40HX4K-TQ144"),
])
def test_an_ice40_part_from_its_options(options: list[str], part: str) -> None:
    assert ice40_part({"nextpnr_options": options}) == part


def test_options_that_name_no_part_say_what_was_expected() -> None:
    with pytest.raises(RobobenchError, match=r"expected one of --12k, --25k, .*--um5g-85k and --package one of "):
        ecp5_part({"nextpnr_options": ["--package", "CABGA381"]})
    with pytest.raises(RobobenchError, match=r"icestorm nextpnr_options \[\]: expected one of --lp384, "):
        ice40_part({"nextpnr_options": []})
