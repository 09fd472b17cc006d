# SPDX-License-Identifier: MIT
"""Table 5 from the committed run: each cell is the family's own count as the results table has it (checked
against the result rows, and block RAM bits against the blocks times their size, by hand), a family or app with no
build says why, the synthesis estimate has numbers where it has builds and says it has no timing, and every build
that did not fit is a footnote with its verdict."""

from __future__ import annotations

import pandas as pd
import pytest

from repository import REPOSITORY
from robobench.family_table import long_table, render
from robobench.results import read_builds
from robobench.schema import RESULTS, read_table

COMMITTED = REPOSITORY / "reports" / "results.csv"
BUILDS = read_builds(COMMITTED)


@pytest.fixture(scope="module")
def results() -> pd.DataFrame:
    return read_table(COMMITTED, RESULTS)


@pytest.fixture(scope="module")
def table(results: pd.DataFrame) -> pd.DataFrame:
    return long_table(results, BUILDS)


def cell(table: pd.DataFrame, family: str, app: str, resource: str) -> pd.Series:
    (row,) = [r for _, r in table[(table["family"] == family) & (table["app"] == app)
                                  & (table["resource"] == resource)].iterrows()]
    return row


def result(results: pd.DataFrame, target: str, tool: str, native_name: str) -> pd.Series:
    rows = results[(results["design"] == "follower_1cam") & (results["target"] == target)
                   & (results["tool"] == tool) & (results["native_name"] == native_name)]
    assert len(rows) == 1, (target, native_name)
    return rows.iloc[0]


def test_each_family_counts_in_its_own_unit(table: pd.DataFrame, results: pd.DataFrame) -> None:
    for family, target, tool, native, unit in (("ECP5", "ulx3s_vga", "nextpnr-ecp5", "TRELLIS_COMB", "LUT4"),
                                               ("iCE40", "alhambra2", "nextpnr-ice40", "ICESTORM_LC", "LC"),
                                               ("Gowin", "tangnano20k", "nextpnr-himbaechel-gowin", "LUT4", "LUT4"),
                                               ("Lattice Nexus", "crosslink_nx_evn", "nextpnr-nexus", "OXIDE_COMB",
                                                "LUT4")):
        logic, placed = cell(table, family, "follower_1cam", "logic"), result(results, target, tool, native)
        assert (logic["unit"], logic["used"]) == (unit, placed["used"]), family
        assert logic["percent"] == pytest.approx(100 * placed["used"] / placed["available"], abs=0.01), family
    gowin = result(results, "tangnano20k", "nextpnr-himbaechel-gowin", "LUT4")
    assert gowin["available"] == 20736, "the GW2AR-18 as its data sheet rates it"
    dp16kd = cell(table, "ECP5", "follower_1cam", "block RAM")["used"]
    assert cell(table, "ECP5", "follower_1cam", "block RAM bits")["used"] == dp16kd * 18 * 1024
    assert cell(table, "Gowin", "follower_1cam", "IO")["used"] == 28, "27 IOB and the SCCB data line's IOBUF"
    assert cell(table, "Gowin", "follower_1cam", "frame")["text"] == "320x240"
    ebr = cell(table, "Lattice Nexus", "follower_1cam", "block RAM")
    placed_ebr = result(results, "crosslink_nx_evn", "nextpnr-nexus", "OXIDE_EBR")["used"]
    assert (ebr["unit"], ebr["used"]) == ("EBR", placed_ebr) and placed_ebr > 0
    assert ebr["percent"] == pytest.approx(100 * ebr["used"] / 84, abs=0.01), "the LIFCL-40's 84 EBR"
    for app in ("self_balancing", "follower_1cam", "follower_2cam", "tracker_3cam"):
        lt = results[(results["design"] == app) & (results["target"] == "gatemate")
                     & (results["native_name"] == "CPE_LT")]
        gatemate = cell(table, "GateMate", app, "logic")
        assert (gatemate["unit"], gatemate["used"]) == ("CPE_LT", lt["used"].item()) and lt["used"].item() > 0
    assert cell(table, "iCE40", "follower_1cam", "frame")["text"] == "320x240"


@pytest.mark.parametrize("family", ["Xilinx 7-series, estimate", "Cyclone 10 LP, estimate"])
def test_the_estimate_has_numbers_and_says_it_has_no_timing(table: pd.DataFrame, family: str) -> None:
    estimate = table[(table["family"] == family) & (table["app"] != "self_balancing")]
    counted = estimate[estimate["resource"] != "Fmax"]
    assert counted["missing"].isna().all() and (counted["used"].notna() | counted["text"].notna()).all()
    assert set(estimate[estimate["resource"] == "Fmax"]["missing"]) == {"synthesis only: no timing"}


def test_the_intel_estimate_counts_yosys_m9k_blocks(table: pd.DataFrame, results: pd.DataFrame) -> None:
    """Each M9K block yosys matched is one block of 9 Kbit, against the 10CL080's 305."""
    m9k = results[(results["design"] == "follower_1cam") & (results["target"] == "c10lp_yosys")
                  & (results["native_name"] == "$__M9K_ALTSYNCRAM_SINGLEPORT_FULL")]["used"].item()
    blocks = cell(table, "Cyclone 10 LP, estimate", "follower_1cam", "block RAM")
    assert (blocks["unit"], blocks["used"]) == ("M9K", m9k) and blocks["percent"] == pytest.approx(100 * m9k / 305,
                                                                                                  abs=0.01)
    assert cell(table, "Cyclone 10 LP, estimate", "follower_1cam", "block RAM bits")["used"] == m9k * 9216


def test_every_empty_cell_says_why_and_every_verdict_is_a_note(table: pd.DataFrame, results: pd.DataFrame) -> None:
    empty = table[table["used"].isna() & table["text"].isna()]
    assert empty["missing"].notna().all()
    assert cell(table, "Cyclone 10 LP, estimate", "self_balancing", "logic")["missing"] == "no target for this board"
    assert cell(table, "Gowin", "follower_2cam", "logic")["missing"] == "no target for this board"
    markdown = render(table, "md", BUILDS)
    # 320x240 x 12 bits is 921,600 bits: 50 blocks of 18 Kbit, the packed buffer's count; the GW2AR-18 has 46
    assert ("- follower_1cam for tangnano20k_vga (Gowin): does not fit, needs 50 of 46 BSRAM; fits at SCALE=4, "
            "160x120.") in markdown
    lut4 = result(results, "tangnano20k", "nextpnr-himbaechel-gowin", "LUT4")
    assert f"| logic (LUT4) |  | {lut4['used']:g} ({round(100 * lut4['used'] / 20736, 2):g} %) | not built (a) |" \
        in markdown
