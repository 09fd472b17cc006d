# SPDX-License-Identifier: MIT
"""robobench.measure_seeds: a build's own place and route, run again with a seed, on the LED demo's ULX3S build."""

from __future__ import annotations

from pathlib import Path

import pytest

from robobench.errors import RobobenchError
from robobench.measure_seeds import figures, place, place_and_route_command, seeded_arguments


def test_a_seeded_run_is_the_builds_own_place_and_route(led_demo_build, tmp_path: Path) -> None:
    """The seeded run reads the build's netlist and constraints: nextpnr packs the same LUT4 and IO before it
    places (seed-independent), a seed gives the same figures twice, and the figures are named as the build's."""
    spec, outcome = led_demo_build.spec, led_demo_build
    twice = [place(spec, 7, into=tmp_path / f"seeds{n}") for n in (1, 2)]
    assert figures(twice[0]) == figures(twice[1])

    def packed(records: list) -> dict[str, float]:
        return {r.native_name: r.used for r in records if r.tool == "nextpnr-ecp5" and r.resource in ("logic", "io")
                and r.native_name != "SLICE"}
    assert packed(twice[0]) == packed(outcome.records) and packed(outcome.records)["TRELLIS_COMB"] > 0
    assert figures(twice[0]).keys() == figures(outcome.records).keys() == {"Fmax clk", "SLICE, packed"}


def test_the_seed_replaces_the_outputs_and_keeps_the_inputs() -> None:
    recipe = ("build-gui: a.json\n\t$(EDALIZE_LAUNCHER) nextpnr-ecp5 -l next.log --85k --json a.json --gui\n"
              "a.config: a.json\n\t$(EDALIZE_LAUNCHER) nextpnr-ecp5 -l next.log --85k --package CABGA381 --lpf "
              "src/board/ulx3s.lpf --json a.json --textcfg a.config --seed 3\n")
    tool, args = place_and_route_command(recipe, "Makefile")
    assert tool == "nextpnr-ecp5" and "--gui" not in args
    assert seeded_arguments(args, 5) == ["--85k", "--package", "CABGA381", "--lpf", "ulx3s.lpf", "--json", "a.json",
                                         "--seed", "5", "-l", "next.log", "--report", "nextpnr_report.json",
                                         "--write", "nextpnr_routed.json"]
    with pytest.raises(RobobenchError, match=r"^Makefile: expected a recipe that runs \$\(EDALIZE_LAUNCHER\) nextpnr"):
        place_and_route_command("all:\n\t$(EDALIZE_LAUNCHER) yosys -l yosys.log\n", "Makefile")
