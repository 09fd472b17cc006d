# SPDX-License-Identifier: MIT
"""Timing summaries that no fixture holds, written here in the tools' layouts with hand-computed results."""

from __future__ import annotations

import pytest

from robobench.errors import ParseError
from robobench.parsers import quartus, vivado
from robobench.parsers.detect import parse_text

VIVADO_TIMING = """\
Copyright 1986-2022 Xilinx, Inc. All Rights Reserved.
---------------------------------------------------------------------------------
| Tool Version      : Vivado v.2023.1 (lin64) Build 3865809 Sun May  7 15:04:56 MDT 2023
| Date              : Tue Jan  9 10:00:00 2024
| Command           : report_timing_summary -file top_timing_summary_routed.rpt
| Design            : top
| Device            : 7a100t-csg324
---------------------------------------------------------------------------------

Timing Summary Report

------------------------------------------------------------------------------------------------
| Clock Summary
| -------------
------------------------------------------------------------------------------------------------

Clock       Waveform(ns)         Period(ns)      Frequency(MHz)
-----       ------------         ----------      --------------
sys_clk     {0.000 5.000}        10.000          100.000
pix_clk     {0.000 20.000}       40.000          25.000


------------------------------------------------------------------------------------------------
| Intra Clock Table
| -----------------
------------------------------------------------------------------------------------------------

Clock             WNS(ns)      TNS(ns)  TNS Failing Endpoints  TNS Total Endpoints      WHS(ns)
-----             -------      -------  ---------------------  -------------------      -------
sys_clk             2.500        0.000                      0                  102        0.059
pix_clk            -1.000       -3.000                      3                   40        0.100


------------------------------------------------------------------------------------------------
| Inter Clock Table
| -----------------
------------------------------------------------------------------------------------------------
"""


def test_vivado_fmax_is_one_over_period_minus_wns() -> None:
    records = {r.clock: r for r in parse_text(VIVADO_TIMING, "t.rpt")}
    # sys_clk: 1000 / (10 - 2.5) = 133.333 MHz, met; pix_clk: 1000 / (40 + 1) = 24.390 MHz, failed.
    assert (records["sys_clk"].fmax_mhz, records["sys_clk"].constraint_mhz, records["sys_clk"].met) == (
        133.333, 100.0, True)
    assert (records["pix_clk"].fmax_mhz, records["pix_clk"].constraint_mhz, records["pix_clk"].met) == (
        24.39, 25.0, False)
    assert records["sys_clk"].tool_version == "2023.1" and records["sys_clk"].date == "2024-01-09T10:00:00"


def test_vivado_timing_without_clocks_is_an_error() -> None:
    with pytest.raises(ParseError, match="Clock Summary"):
        vivado.parse_timing_summary(VIVADO_TIMING.split("| Clock Summary")[0], "t.rpt")



def without_clock_rows(report: str) -> str:
    """The report with its Clock Summary and Intra Clock Table emptied, as Vivado writes them for a design with
    no clock (the headers and rules stay)."""
    kept = [line for line in report.splitlines(keepends=True) if not line.startswith(("sys_clk", "pix_clk"))]
    return "".join(kept)


def test_vivado_timing_with_an_empty_clock_table_is_a_report_of_no_clocks() -> None:
    assert vivado.parse_timing_summary(without_clock_rows(VIVADO_TIMING), "t.rpt") == []


def test_vivado_timing_error_names_the_line_of_a_misaligned_value() -> None:
    # A WNS shifted right into the TNS column: the row is not the layout Vivado writes.
    broken = VIVADO_TIMING.replace("sys_clk             2.500", "sys_clk               2.500    ")
    line = next(n for n, x in enumerate(broken.splitlines(), 1) if x.startswith("sys_clk") and "2.500" in x)
    with pytest.raises(ParseError, match=rf"t\.rpt:{line}: expected values aligned under the columns"):
        vivado.parse_timing_summary(broken, "t.rpt")


def test_vivado_clock_of_the_intra_table_missing_from_the_summary_is_an_error_at_its_line() -> None:
    broken = VIVADO_TIMING.replace("pix_clk     {0.000 20.000}       40.000          25.000\n", "")
    line = next(n for n, x in enumerate(broken.splitlines(), 1) if x.startswith("pix_clk"))
    with pytest.raises(ParseError, match=rf"t\.rpt:{line}: expected a clock of the 'Clock Summary'"):
        vivado.parse_timing_summary(broken, "t.rpt")


def fmax_table(corner: str, mhz: float, restricted: float) -> str:
    return (f"+-----------------------------------------------------+\n"
            f"; {corner} Model Fmax Summary                       ;\n"
            f"+------------+-----------------+------------+------+\n"
            f"; Fmax       ; Restricted Fmax ; Clock Name ; Note ;\n"
            f"+------------+-----------------+------------+------+\n"
            f"; {mhz} MHz ; {restricted} MHz     ; clk        ;      ;\n"
            f"+------------+-----------------+------------+------+\n\n\n")


QUARTUS_STA = ("Timing Analyzer report for top\nMon Mar  2 10:00:00 2020\n"
               "Quartus Prime Version 18.1.1 Build 646 04/11/2019 SJ Lite Edition\n\n\n"
               + fmax_table("Slow 1200mV 85C", 121.5, 120.0)
               + fmax_table("Slow 1200mV 100C", 111.5, 110.0)
               + fmax_table("Slow 1200mV -40C", 131.5, 130.0)
               + fmax_table("Fast 1200mV 0C", 201.5, 200.0))


def test_quartus_fmax_comes_from_the_hottest_slow_corner_by_number() -> None:
    # As strings "85" > "100", so edalize's summary picks 85C; by number 100C is the hottest.
    (record,) = parse_text(QUARTUS_STA, "top.sta.rpt")
    assert (record.clock, record.fmax_mhz, record.native_name) == ("clk", 110.0, "Slow 1200mV 100C: clk")
    assert record.tool_version == "18.1.1"


def test_quartus_fmax_table_cut_short_is_an_error() -> None:
    with pytest.raises(ParseError, match="the end of the table 'Slow 1200mV 85C Model Fmax Summary'"):
        quartus.parse_timing_report(QUARTUS_STA[: QUARTUS_STA.index("; 121.5")], "x.sta.rpt")


# A Standard-edition report in the layout of real .sta.rpt files (Quartus 18.1 and 21.1 reports in public
# repositories): the summary names part, family and version; the Clocks table gives each clock's frequency, a PLL's
# output among them as a generated clock; the corner's setup summary says which clock met it.
QUARTUS_STA_PLL = """\
Timing Analyzer report for top
Thu Jul 20 10:00:00 2023
Quartus Prime Version 22.1std.2 Build 922 07/20/2023 SC Lite Edition


+---------------------------------------------------------------------------------+
; Timing Analyzer Summary                                                         ;
+-----------------------+---------------------------------------------------------+
; Quartus Prime Version ; Version 22.1std.2 Build 922 07/20/2023 SC Lite Edition  ;
; Timing Analyzer       ; Legacy Timing Analyzer                                  ;
; Revision Name         ; top                                                     ;
; Device Family         ; Cyclone 10 LP                                           ;
; Device Name           ; 10CL025YU256C8G                                         ;
; Timing Models         ; Final                                                   ;
+-----------------------+---------------------------------------------------------+


+----------------------------------------------------------------------------------------------+
; Clocks                                                                                       ;
+------------------------------------------+-----------+--------+------------+-------+--------+
; Clock Name                               ; Type      ; Period ; Frequency  ; Rise  ; Fall   ;
+------------------------------------------+-----------+--------+------------+-------+--------+
; clk12                                    ; Base      ; 83.333 ; 12.0 MHz   ; 0.000 ; 41.666 ;
; pll|altpll_component|auto_generated|pll1|clk[0] ; Generated ; 10.000 ; 100.0 MHz  ; 0.000 ; 5.000  ;
+------------------------------------------+-----------+--------+------------+-------+--------+


+--------------------------------------------------------------------------------------+
; Slow 1200mV 85C Model Fmax Summary                                                   ;
+------------+-----------------+-------------------------------------------------+------+
; Fmax       ; Restricted Fmax ; Clock Name                                      ; Note ;
+------------+-----------------+-------------------------------------------------+------+
; 95.2 MHz   ; 95.2 MHz        ; pll|altpll_component|auto_generated|pll1|clk[0] ;      ;
; 201.5 MHz  ; 201.5 MHz       ; clk12                                           ;      ;
+------------+-----------------+-------------------------------------------------+------+


+---------------------------------------------------------------------------+
; Slow 1200mV 85C Model Setup Summary                                       ;
+-------------------------------------------------+--------+----------------+
; Clock                                           ; Slack  ; End Point TNS  ;
+-------------------------------------------------+--------+----------------+
; pll|altpll_component|auto_generated|pll1|clk[0] ; -0.504 ; -3.012         ;
; clk12                                           ; 78.370 ; 0.000          ;
+-------------------------------------------------+--------+----------------+
"""


def test_quartus_fmax_of_a_pll_output_with_its_constraint_and_setup_verdict() -> None:
    records = {r.clock: r for r in parse_text(QUARTUS_STA_PLL, "top.sta.rpt")}
    pll = records["pll|altpll_component|auto_generated|pll1|clk[0]"]
    assert (pll.fmax_mhz, pll.constraint_mhz, pll.met) == (95.2, 100.0, False)  # slack -0.504 ns
    assert (records["clk12"].fmax_mhz, records["clk12"].constraint_mhz, records["clk12"].met) == (201.5, 12.0, True)
    assert (pll.device, pll.family, pll.tool_version) == ("10CL025YU256C8G", "Cyclone 10 LP", "22.1std.2")
