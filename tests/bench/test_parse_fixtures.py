# SPDX-License-Identifier: MIT
"""Every real report under tests/fixtures/reports: the headline numbers, read off each file by hand.

Counts are (used, available as the file prints it or as the part is rated); Fmax is (MHz, constraint, met).
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from repository import REPOSITORY
from robobench.errors import ParseError
from robobench.measure_readers import read_headlines
from robobench.parsers.builddir import read_build_directory
from robobench.parsers.common import ReportNote
from robobench.parsers.detect import parse_paths, parse_text
from robobench.taxonomy import device_key, family_of
from robobench.toolchain.launcher import NEXTPNR_REPORT, NEXTPNR_ROUTED

ISE_MRP = "ise/ise14.7_xc6slx9_adc_spartan6_top_map.mrp"
ISE_TWR = "ise/ise14.7_xc3s1200e_ov7670_vga_timing_synch.twr"
GOWIN_PNR = "gowin/gowin1.9.8.07_gw1nr9_tangnano9k_riscv_monitor.rpt.txt"
GOWIN_TIMING = "gowin/gowin1.9.8.07_gw1nr9_tangnano9k_riscv_monitor_tr_content.html"
GOWIN_PNR_112 = "gowin/gowin1.9.12.01_gw2ar18_tangnano20k_a2fpga.rpt.txt"
GOWIN_TIMING_112 = "gowin/gowin1.9.12.01_gw2ar18_tangnano20k_a2fpga_tr_content.html"
ICECUBE2_PLACER = "icecube2/icecube2-2020.12_ice40lp8k_fpga_led_display_sbtplacer.log"
ICECUBE2_SYNPLIFY = "icecube2/synplify-l2016.09l_ice40lp8k_fpga_led_display_template.srr"
ICECUBE2_REPORT = "icecube2/icecube2-2020.12_ice40lp8k_usb_cdc_loopback_sbt.rpt"
ICECUBE2_TIMER = "icecube2/icecube2-2020.12_ice40lp8k_usb_cdc_loopback_timing.rpt"
ICECUBE2_ROUTER = "icecube2/icecube2-2020.12_ice40lp8k_fpga_led_display_sbrouter.log"
RADIANT_TWR = "radiant/radiant2024.2_ice40up5k_lab3_sj_impl_1.twr"
ULTRASCALE = "vivado/vivado2024.1_xczu48dr_rfsoc_utilization_placed.rpt"
D = "diamond/"
HEADLINES: dict[str, dict] = {
    D + "diamond3.13_lfe5u85f_sdr_hls_top_impl.mrp": dict(
        device="LFE5U-85F-6BG381C", version="3.13.0.56.2", date="2024-10-31T10:27:27", counts={
            "Number of registers": (2584, 84255), "PFU registers": (2582, 83640), "Number of SLICEs": (1681, 41820),
            "Number of LUT4s": (2305, 83640), "Number used as ripple logic": (1946, None),
            "Number of PIO sites used": (22, 205), "Number of block RAMs": (1, 208), "MULT18X18D": (2, 156),
            "Number of PLLs": (1, 4)}),
    D + "diamond3.12.1_lfe5um45f_versa_ecp5_ae53.mrp": dict(
        device="LFE5UM-45F-8BG381C", version="3.12.1.454", counts={
            "Number of registers": (5622, 44457), "Number of SLICEs": (6150, 21924), "Number of LUT4s": (9152, 43848),
            "Number of PIO sites used": (8, 203), "Number of block RAMs": (12, 108), "MULT18X18D": (0, 72)}),
    D + "diamond3.8_lfe5u25f_reveal_ecp5_impl1.mrp": dict(  # CRLF line ends
        device="LFE5U-25F-6MG285I", version="3.8.0.115.3", counts={
            "Number of registers": (408, 24642), "Number of SLICEs": (434, 12144), "Number of LUT4s": (616, 24288),
            "Number of PIO sites used": (5, 118), "Number of block RAMs": (2, 56), "ALU54B": (0, None)}),
    D + "diamond3.9_lfe5u45f_tinyfpga_ex_diamond_impl.mrp": dict(
        device="LFE5U-45F-6MG285C", version="3.9.0.99.2", counts={
            "Number of registers": (497, 44202), "Number of SLICEs": (704, 21924), "Number of LUT4s": (1189, 43848),
            "Number of PIO sites used": (11, 118), "Number of block RAMs": (0, 108), "Number of PLLs": (1, 4)}),
    # MachXO2: "152 + 4(JTAG) out of 207 (75%)" is 156 sites (Diamond's 75 %), and its block RAM is the 9-Kbit EBR.
    D + "diamond3.14_lcmxo2-4000hc_sdram_controller_impl1.mrp": dict(
        device="LCMXO2-4000HC-4BG256C", family="MachXO2", version="3.14.0.75.2", date="2025-03-20T21:21:33", counts={
            "Number of registers": (131, 4941), "Number of SLICEs": (76, 2160), "Number of LUT4s": (151, 4320),
            "Number of PIO sites used": (156, 207), "Number of PIO sites used (JTAG)": (4, None),
            "Number of block RAMs": (0, 10), "Number of DCCA": (0, 8), "Number of PLLs": (0, 2), "EFB used": (0, 1)}),
    # MachXO3LF: its block RAM is the 9-Kbit EBR too (an SP8KC, 4096 x 1), 26 on the 6900.
    D + "diamond3.13_lcmxo3lf-6900c_iarpa_qmod.mrp": dict(
        device="LCMXO3LF-6900C-5BG256C", family="MachXO3", version="3.13.0.56.2", date="2024-07-05T17:16:18",
        counts={"Number of registers": (13, 7485), "PFU registers": (12, 6864), "Number of SLICEs": (11, 3432),
                "Number of LUT4s": (22, 6864), "Number used as ripple logic": (14, None),
                "Number of PIO sites used": (7, 207), "Number of block RAMs": (1, 26), "Number of DCCA": (0, 8),
                "Number of PLLs": (0, 2), "EFB used": (0, 1)},
        classes={"Number of block RAMs": ("bram", "EBR9K"), "Number used as ripple logic": ("carry", "LUT4")}),
    D + "diamond3.13_lfe5u85f_sdr_hls_top_impl.par": dict(
        device="LFE5U-85F-6BG381", version="3.13.0.56.2", counts={
            "PIO (prelim)": (22, 365), "PIO (prelim) bonded": (22, 205), "SLICE": (1681, 41820), "EBR": (1, 208),
            "PLL": (1, 4), "MULT18": (2, 156)}),
    D + "diamond3.12.1_lfe5um45f_versa_ecp5_ae53.par": dict(
        device="LFE5UM-45F-8BG381", version="3.12.1.454", counts={
            "PIO (prelim) bonded": (8, 203), "SLICE": (6150, 21924), "EBR": (12, 108)}),
    D + "diamond3.9_lfe5u45f_tinyfpga_ex_diamond_impl.par": dict(
        device="LFE5U-45F-6MG285", version="3.9.0.99.2", counts={
            "PIO (prelim) bonded": (11, 118), "SLICE": (704, 21924), "PLL": (1, 4)}),
    D + "diamond3.13_lfe5u85f_sdr_hls_top_impl.twr": dict(
        device="LFE5U-85F-6BG381", version="3.13.0.56.2", fmax={
            # its PORT "clk25_0__io" preference scores 0 items: the 200 MHz is a pad's pulse width, no Fmax
            'FREQUENCY NET "clk"': (44.111, 100.0, False)}),
    D + "diamond3.8_lfe5u25f_reveal_ecp5_impl1.twr": dict(
        device="LFE5U-25F-6MG285", version="3.8.0.115.3", fmax={'FREQUENCY NET "clk1"': (159.033, 77.5, True)}),
    "radiant/radiant2024.1_ice40up5k_lab7_impl_1.mrp": dict(
        device="iCE40UP5K-SG48", version="2024.1.0.34.2", counts={
            "Number of slice registers": (9, 5280), "Number of LUT4s": (21, 5280), "Number of IO sites used": (5, 39),
            "Number of EBRs": (0, 30), "Number of DSPs": (0, 8)}),
    "radiant/radiant2024.1_ice40up5k_lab7_impl_1.par": dict(
        device="iCE40UP5K-SG48", version="2024.1.0.34.2", counts={
            "SLICE (est.)": (12, 2640), "LUT": (21, 5280), "REG": (9, 5280), "EBR": (0, 30),
            "PIO bonded": (5, 36)}),  # the report's 36 PIO, not the 39 I/O the part is rated (3 are RGB drivers)
    # The internal oscillator's clock: Target 24.000 MHz, Actual (all paths) 25.859 MHz; the (MPW) row's 48.095 MHz
    # is the oscillator pin's minimum pulse width, not a path's Fmax.
    RADIANT_TWR: dict(
        device="iCE40UP5K-SG48", family="iCE40", version="2024.2.0.3.0", date="2025-09-15T10:41:44",
        fmax={'Clock "int_osc"': (25.859, 24.0, True)}),
    "vivado/vivado2014.4_xc7a100t_utilization_placed.rpt": dict(
        device="xc7a100t", version="2014.4", counts={
            "Slice LUTs": (925, 63400), "LUT as Logic": (801, 63400), "Slice Registers": (60, 126800),
            "Block RAM Tile": (0, 135), "DSPs": (0, 240), "Bonded IOB": (16, 210), "BUFGCTRL": (3, 32),
            "MMCME2_ADV": (1, 6)}),
    "vivado/vivado2015.1_xc7z010_utilization_placed.rpt": dict(
        device="xc7z010", version="2015.1", counts={
            "Slice LUTs": (1112, 17600), "Slice Registers": (1218, 35200), "Block RAM Tile": (0, 60), "DSPs": (0, 80),
            "Bonded IOB": (12, 100), "Bonded IOPADs": (130, 130), "BUFGCTRL": (2, 32)}),
    "vivado/vivado2023.1_xc7z010_post_place_util.rpt": dict(  # with the Prohibited column
        device="xc7z010clg400-1", version="2023.1", counts={
            "Slice LUTs": (5455, 17600), "Slice Registers": (2119, 35200), "Block RAM Tile": (0, 60),
            "DSPs": (0, 80), "Bonded IOB": (11, 100), "PLLE2_ADV": (1, 2)}),
    "vivado/vivado2025.2_xc7a100t_utilization_placed.rpt": dict(
        device="xc7a100tcsg324-1", version="2025.2", counts={
            "Slice LUTs": (87, 63400), "Slice Registers": (106, 126800), "Block RAM Tile": (0, 135),
            "DSPs": (0, 240), "Bonded IOB": (34, 210), "BUFGCTRL": (1, 32)}),
    "vivado/vivado2025.2_xc7a100t_utilization_synth.rpt": dict(  # "Slice LUTs*": synthesis estimate
        device="xc7a100tcsg324-1", version="2025.2", counts={
            "Slice LUTs": (93, 63400), "Slice Registers": (106, 126800), "Bonded IOB": (34, 210)}),
    # Setup WNS 8.939 and 3.941 ns on 13.474 and 10.105 ns periods: 1000 / 4.535 and 1000 / 6.164 MHz. The MMCM's
    # input sys_clk, its feedback and clk_out2 (one ODDR) have only pulse-width checks, so no Fmax.
    # 1000 / (10.000 - 2.621) and, the MMCM's output indented under its input, 1000 / (6.782 - 0.360); the RF data
    # converters' clocks and the MMCM's input have pulse-width checks only, or none at all: no Fmax.
    "vivado/vivado2024.1_xczu48dr_rfsoc_timing_summary_routed.rpt": dict(
        device="xczu48dr-ffvg1517", family="Zynq UltraScale+ RFSoC", version="2024.1", date="2024-12-10T11:21:39",
        fmax={"clk_pl_0": (135.52, 100.0, True), "clk_out1_design_1_clk_wiz_0_0": (155.715, 147.457, True)},
        absent=("RFADC2_CLK", "RFADC0_CLK", "design_1_i/clk_wiz_0/inst/clk_in1")),
    # A Spartan-7 camera design (Vivado 2025.1): its slices as placed, 50 block RAM tiles of 36 Kbit.
    "vivado/vivado2025.1_xc7s50_colortrace_post_place_util.rpt": dict(
        device="xc7s50csga324-1", family="Spartan-7", version="2025.1", date="2025-12-09T13:50:28", counts={
            "Slice LUTs": (6576, 32600), "Slice Registers": (4719, 65200), "Block RAM Tile": (50, 75),
            "RAMB18": (8, 150), "DSPs": (23, 120), "Bonded IOB": (72, 210), "MMCME2_ADV": (1, 5),
            "PLLE2_ADV": (1, 5), "Slice": (2018, 8150)}),
    # Its routed timing misses: the HDMI pixel clock, two levels under the board's clock, has setup WNS -7.626 ns on
    # 13.468 ns, 1000 / 21.094 = 47.407 MHz against 74.25 asked, not met; the camera's 1000 / (5.000 - 0.038).
    # The board clock, the TMDS clock and the feedback clocks have pulse-width checks only.
    "vivado/vivado2025.1_xc7s50_colortrace_post_route_timing_summary.rpt": dict(
        device="7s50-csga324", family="Spartan-7", version="2025.1", date="2025-12-09T13:51:16",
        fmax={"clk_pixel_cw_hdmi": (47.407, 74.25, False), "clk_camera_cw_fast": (201.532, 200.0, True)},
        absent=("gclk", "clk_100_cw_fast", "clk_tmds_cw_hdmi", "clkfbout_cw_hdmi", "clk_xc_cw_fast")),
    ULTRASCALE: dict(
        device="xczu48dr-ffvg1517-2-e", family="Zynq UltraScale+ RFSoC", version="2024.1", date="2024-12-10T11:19:10",
        counts={"CLB LUTs": (29992, 425280), "CLB Registers": (25689, 850560), "CARRY8": (91, 53160),
                "Block RAM Tile": (66.5, 1080), "URAM": (0, 80), "DSPs": (376, 4272), "Bonded IOB": (4, 347),
                "BUFGCE": (5, 216), "MMCM": (1, 8), "CLB": (6856, 53160)}),
    "vivado/vivado2018.2_xc7z020_top_timing_summary_routed.rpt": dict(
        device="7z020-clg484", family="Zynq-7000", version="2018.2", date="2020-03-08T18:41:04", fmax={
            "clk_out1_video_clock": (220.507, 74.219, True), "clk_out3_video_clock": (162.232, 98.958, True)},
        absent=("sys_clk", "clk_out2_video_clock", "clkfbout_video_clock")),
    # ISE 14.7 on a Spartan-6 LX9: totals, their breakdowns to three levels, and a name wrapped onto two lines.
    ISE_MRP: dict(
        device="xc6slx9tqg144-3", family="Spartan-6", version="14.7", date="2017-12-03T02:23:18", counts={
            "Number of Slice Registers": (33, 11440), "Number of Slice LUTs": (125, 5720),
            "Number used as logic": (120, 5720), "Number of occupied Slices": (46, 1430),
            "Number of MUXCYs used": (40, 2860), "Number of bonded IOBs": (20, 102), "Number of RAMB16BWERs": (0, 32),
            "Number of BUFG/BUFGMUXs": (1, 16), "Number of DSP48A1s": (0, 16), "Number of PLL_ADVs": (0, 2),
            "Number of slice register sites lost to control set restrictions": (7, 11440)}),
    # TS_clk: PERIOD 10 ns (100 MHz), minimum period 5.060 ns: 1000 / 5.06 = 197.628 MHz, as TRCE's own summary
    # says; the component switching limit check after it (a pulse-width check) gives none.
    ISE_TWR: dict(
        device="xc3s1200efg320-4", family="Spartan-3E", version="14.7", date="2026-03-27T17:11:44",
        fmax={"TS_clk": (197.628, 100.0, True)}),
    # No timing constraint: the Data Sheet's clock-to-setup delay of CLK to itself, 1.823 ns, 548.546 MHz.
    "ise/ise14.7_xc6slx9_adc_spartan6_top.twr": dict(
        device="xc6slx9tqg144-3", family="Spartan-6", version="14.7", date="2017-12-03T02:23:32",
        fmax={"Clock to Setup on destination clock CLK": (548.546, None, None)}),
    "quartus/quartus18.1.1_cyclone10lp_10cl025_cyc1000.fit.summary": dict(
        device="10CL025YU256C8G", version="18.1.1", date="2020-03-01T20:46:08", counts={
            "Total logic elements": (2541, 24624), "Total combinational functions": (2256, 24624),
            "Total registers": (1667, 24624), "Total pins": (41, 151), "Total memory bits": (352, 608256),
            "Embedded Multiplier 9-bit elements": (0, 132), "Total PLLs": (1, 4)}),
    "quartus/quartus18.1.1_cyclone10lp_10cl025_cyc1000.flow.rpt": dict(
        device="10CL025YU256C8G", version="18.1.1", counts={
            "Total logic elements": (2541, 24624), "Total pins": (41, 151), "Total memory bits": (352, 608256)}),
    # MAX 10: its user flash and ADC blocks, and its one PLL, all of it in use.
    "quartus/quartus17.1_max10_10m08_blinky.fit.summary": dict(
        device="10M08SAU169C8G", family="MAX 10", version="17.1.0", date="2018-01-24T14:45:14", counts={
            "Total logic elements": (41, 8064), "Total registers": (32, None), "Total pins": (10, 130),
            "Total memory bits": (0, 387072), "Total PLLs": (1, 1), "UFM blocks": (0, 1), "ADC blocks": (0, 1)},
        classes={"UFM blocks": ("other", "UFM"), "ADC blocks": ("other", "ADC")}),
    # TimeQuest (Quartus 17.1): the PLL's output, a generated clock at 20 MHz, has the Fmax; the 12 MHz input
    # clocks nothing but the PLL, so it has pulse-width slack only and no Fmax.
    "quartus/quartus17.1_max10_10m08_blinky.sta.rpt": dict(
        device="10M08SAU169C8G", family="MAX 10", version="17.1.0",
        fmax={"Slow 1200mV 85C: inst|altpll_component|auto_generated|pll1|clk[0]": (261.71, 20.0, True)},
        absent=("Slow 1200mV 85C: CLK12M",)),
    "quartus/quartus15.1_cycloneV_5ceba4_de0cv.fit.summary": dict(
        device="5CEBA4F23C7", version="15.1.0", counts={
            "Logic utilization (in ALMs)": (1288, 18480), "Total registers": (1409, None), "Total pins": (59, 224),
            "Total block memory bits": (78848, 3153920), "Total RAM Blocks": (14, 308),
            "Total DSP Blocks": (0, 66), "Total PLLs": (0, 4)},
        classes={"Total RAM Blocks": ("bram", "M10K"), "Logic utilization (in ALMs)": ("logic", "ALM")}),
    "quartus/quartus15.1_cycloneV_5ceba4_de0cv.flow.rpt": dict(
        device="5CEBA4F23C7", version="15.1.0", counts={
            "Logic utilization (in ALMs)": (1288, 18480), "Total pins": (59, 224),
            "Total block memory bits": (78848, 3153920)}),
    "quartus/quartusII13.0sp1_cycloneII_ep2c35_de2.fit.summary": dict(
        device="EP2C35F672C6", version="13.0.1", counts={
            "Total logic elements": (98, 33216), "Total registers": (62, None), "Total pins": (61, 475),
            "Total memory bits": (0, 483840), "Embedded Multiplier 9-bit elements": (0, 70)}),
    "quartus/quartusII13.0sp1_cycloneII_ep2c35_de2.flow.rpt": dict(
        device="EP2C35F672C6", version="13.0.1", counts={"Total logic elements": (98, 33216), "Total pins": (61, 475)}),
    "quartus/quartusII13.0sp1_cycloneII_ep2c35_de2.fit.rpt": dict(  # holds a Latin-1 byte
        device="EP2C35F672C6", version="13.0.1", counts={"Total logic elements": (98, 33216), "Total pins": (61, 475),
                                                         "M4Ks": (0, 105)}),  # from its Resource Usage Summary
    "yosys/yosys0.70_synth_ecp5_lfe5u85f_fpga-robotics-2cam_yosys.log": dict(  # two blocks, count-first layout
        device=None, family="ECP5", version="0.70", counts={
            "LUT4": (1546, None), "CCU2C": (449, None), "TRELLIS_FF": (959, None), "DP16KD": (60, None),
            "PFUMX": (198, None), "L6MUX21": (54, None), "EHXPLLL": (1, None), "$_TBUF_": (2, None)}),
    "yosys/yosys0.33_synth_ecp5_lfe5u25f_hub75_yosys.log": dict(
        device=None, family="ECP5", version="0.33", counts={
            "LUT4": (53, None), "CCU2C": (6, None), "TRELLIS_FF": (18, None), "DP16KD": (3, None)}),
    "yosys/yosys0.30+25_synth_ecp5_lfe5u25f_amaranth_top.rpt": dict(
        device=None, family="ECP5", version="0.30+25", counts={
            "LUT4": (66, None), "CCU2C": (40, None), "TRELLIS_FF": (68, None), "TRELLIS_IO": (4, None)}),
    # yosys 0.52's synth_xilinx: the count-last layout with port lines, and an "Estimated number of LCs" of 0 that
    # is yosys' estimate, not a cell (the INV is a LUT to Vivado).
    "yosys/yosys0.52+104_synth_xilinx_xc7a50t_blinky_yosys.log": dict(
        device=None, family="Xilinx 7-series", version="0.52+104", counts={
            "FDRE": (25, None), "CARRY4": (6, None), "IBUF": (1, None), "OBUF": (1, None), "BUFG": (1, None),
            "INV": (1, None)},
        classes={"FDRE": ("ff", "FF"), "CARRY4": ("carry", "CARRY4"), "IBUF": ("io", "IOB"),
                 "BUFG": ("clock_buffer", "BUFG"), "INV": ("logic", "INV")}),
    # yosys 0.7, in the layout a real 0.7 log prints (its stat block and closing lines; see SOURCES.tsv): a log
    # that begins at its statistics is still a yosys log, and its version is 0.7, not 0.70.
    "yosys/yosys0.7-layout_synth_ice40_documented_yosys.log": dict(
        device=None, family="iCE40", version="0.7", counts={"SB_CARRY": (23, None), "SB_DFF": (24, None),
                                                            "SB_LUT4": (7, None)}),
    "yosys/yosys0.9+4081_synth_ice40_up5k_picosoc_yosys.log": dict(
        device=None, family="iCE40", version="0.9+4081", counts={
            "SB_LUT4": (3351, None), "SB_CARRY": (770, None), "SB_DFFESR": (344, None), "SB_RAM40_4K": (4, None),
            "SB_SPRAM256KA": (4, None), "SB_IO": (4, None)}),
    "nextpnr/nextpnr-ecp5-0.11.1_lfe5u85f_fpga-robotics-2cam_nextpnr.log": dict(  # Fmax printed twice
        device=None, family="ECP5", counts={
            "TRELLIS_COMB": (2792, 83640), "TRELLIS_FF": (959, 83640), "DP16KD": (60, 208), "TRELLIS_IO": (58, 365)},
        fmax={"$glbnet$I_ov_display.clk": (58.46, 50.0, True)}),
    # 900 MHz asked of a 3-bit counter: 555.25 MHz after placement (an Info line), 583.43 MHz after routing, printed
    # as a Warning under --timing-allow-fail and as an ERROR without it. The final figure is the routed one.
    "nextpnr/nextpnr-ecp5-0.11.1_lfe5u85f_counter3_allow_fail_nextpnr.log": dict(
        device=None, family="ECP5", counts={"TRELLIS_COMB": (4, 83640), "TRELLIS_FF": (3, 83640)},
        fmax={"clk$TRELLIS_IO_IN": (583.43, 900.0, False)}),
    "nextpnr/nextpnr-ecp5-0.11.1_lfe5u85f_counter3_failed_nextpnr.log": dict(
        device=None, family="ECP5", counts={"TRELLIS_COMB": (4, 83640)},
        fmax={"clk$TRELLIS_IO_IN": (583.43, 900.0, False)}),
    "nextpnr/nextpnr-ecp5_lfe5u25f_hub75_nextpnr.log": dict(
        device=None, family="ECP5", counts={"TRELLIS_COMB": (75, 24288), "DP16KD": (3, 56), "TRELLIS_IO": (16, 197)},
        fmax={"$glbnet$clk$TRELLIS_IO_IN": (273.75, 25.0, True)}),
    "nextpnr/nextpnr-ice40_up5k_picosoc_nextpnr.log": dict(  # a clock name padded with a space
        device=None, family="iCE40", counts={"ICESTORM_LC": (4012, 5280), "ICESTORM_RAM": (4, 30), "SB_IO": (32, 96),
                                             "ICESTORM_SPRAM": (4, 4)},
        fmax={"display.refresh_tick": (131.94, 13.0, True), "clk$SB_IO_IN_$glb_clk": (14.75, 13.0, True)}),
    "nextpnr/nextpnr-ecp5-0.11.1_lfe5u85f_fpga-robotics-2cam_report.json": dict(
        device=None, family="ECP5", counts={"TRELLIS_COMB": (2792, 83640), "DP16KD": (60, 208), "EHXPLLL": (1, 4)},
        fmax={"$glbnet$I_ov_display.clk": (58.459, 50.0, True)}),
    # Packed slices, counted by hand from the cells' NEXTPNR_BEL: four COMBs and three FFs on the SLICEA sites
    # of X2/Y32, X2/Y33, X3/Y32 (a COMB and an FF each) and X60/Y66 (a COMB alone): 4 sites, not ceil(4/2) = 2.
    "nextpnr/nextpnr-ecp5-0.11.1_lfe5u85f_counter3_routed.json": dict(
        device=None, family="ECP5", version="0.11.1", counts={"SLICE": (4, None)}),
    "nextpnr/nextpnr-ecp5-0.11.1_lfe5u85f_pll_counter_report.json": dict(
        device=None, family="ECP5", counts={"TRELLIS_COMB": (5, 83640), "TRELLIS_FF": (3, 83640), "EHXPLLL": (1, 4)},
        fmax={"sys_clk": (566.251, 25.0, True)}),
    # By hand from NEXTPNR_BEL: five COMBs and three FFs on X2/Y4 SLICEB and SLICEC, X2/Y35, X3/Y35, X3/Y36 SLICEA.
    "nextpnr/nextpnr-ecp5-0.11.1_lfe5u85f_pll_counter_routed.json": dict(
        device=None, family="ECP5", version="0.11.1", counts={"SLICE": (5, None)}),
    "nextpnr/nextpnr-ice40-0.11.1_hx8k_pll_counter_report.json": dict(
        device=None, family="iCE40", counts={"ICESTORM_LC": (7, 7680), "ICESTORM_PLL": (1, 2), "SB_GB": (1, 8),
                                             "SB_IO": (4, 107)},
        fmax={"sys_clk": (474.608, 12.0, True)}),
    "nextpnr/nextpnr-ice40_hx1k_apio_nand2tetris_report.json": dict(
        device=None, family="iCE40", counts={"ICESTORM_LC": (209, 1280), "ICESTORM_RAM": (16, 16), "SB_IO": (10, 112)},
        fmax={"clk$SB_IO_IN_$glb_clk": (88.676, 12.0, True)}),
    # The headless follower on the Tang Nano 20K: 28 pins (27 IOB and the SCCB's IOBUF), no BSRAM, two MULT9X9.
    "nextpnr/nextpnr-himbaechel-gowin-0.11.1_gw2ar18_follower_1cam_report.json": dict(
        device=None, family="Gowin", counts={
            "LUT4": (1287, 20736), "DFF": (490, 15552), "ALU": (532, 15552), "IOB": (27, 384), "IOBUF": (1, 0),
            "MULT9X9": (2, 96), "BSRAM": (0, 46)}, absent=("VCC", "GND", "DUMMY_CELL"),
        fmax={"robot.cam_clk": (167.28, 27.0, True), "robot.cam_pclk": (147.427, 27.0, True)}),
    # The one-camera follower on the LIFCL-40 (routed by nextpnr-nexus): 50 EBR for the 320x240 frame, the LUT4 sites
    # nextpnr placed, 11 camera pins in the FMC's 1.8 V banks and 31 others; the log's final figures are the same.
    "nextpnr/nextpnr-nexus-0.11.1_lifcl40_follower_1cam_report.json": dict(
        device=None, family="Nexus", counts={
            "OXIDE_COMB": (2199, 32256), "OXIDE_FF": (745, 32256), "OXIDE_EBR": (50, 84), "SEIO18_CORE": (11, 74),
            "SEIO33_CORE": (31, 111), "MULT9_CORE": (3, 112), "DCC": (2, 62)},
        fmax={"camera[0].line.results.dst_clk$glb_clk": (97.847, 25.0, True)}),
    "nextpnr/nextpnr-nexus-0.11.1_lifcl40_follower_1cam_nextpnr.log": dict(
        device=None, family="Nexus", counts={"OXIDE_COMB": (2199, 32256), "OXIDE_EBR": (50, 84)},
        fmax={"camera[0].line.results.dst_clk$glb_clk": (97.85, 25.0, True),
              "camera[0].line.results.src_clk$glb_clk": (142.33, 25.0, True)}),
    # Two 3-bit counters on two clock pins (two_clocks.v): six flip-flops, eight pins (two clocks, six outputs).
    "nextpnr/nextpnr-himbaechel-gatemate-0.11.1_ccgm1a1_two_clocks_report.json": dict(
        device=None, family="GateMate", counts={"CPE_FF": (6, 40960), "GPIO": (8, 162), "GLBOUT": (1, 1)},
        fmax={"$iopadmap$clk_a": (394.477, 25.0, True), "$iopadmap$clk_b": (454.545, 25.0, True)}),
    # The balancer on the GateMate: the report JSON's counts are the final ones, after the CPE repacking; the log's
    # one utilisation block comes before it (1168 CPE_LT, no adders), read with a note (test below).
    "nextpnr/nextpnr-himbaechel-gatemate-0.11.1_ccgm1a1_self_balancing_report.json": dict(
        device=None, family="GateMate", counts={
            "CPE_LT": (856, 40960), "CPE_FF": (321, 40960), "CPE_ADDF2": (140, 0), "GPIO": (14, 162),
            "RAM_HALF": (0, 64)},
        fmax={"angle.clk": (49.164, 25.0, True)}),
    "nextpnr/nextpnr-himbaechel-gatemate-0.11.1_ccgm1a1_self_balancing_nextpnr.log": dict(
        device=None, family="GateMate", counts={"CPE_LT": (1168, 40960), "CPE_FF": (321, 40960)},
        fmax={"angle.clk": (49.16, 25.0, True)}, absent=("CPE_ADDF2",)),
    # The Cyclone 10 LP estimate's synthesis: yosys' M9K matches left unmapped, one block each.
    "yosys/yosys0.70_synth_intel_cycloneive_10cl080_follower_1cam_stat.json": dict(
        device=None, family="Cyclone IV E", version="0.70", counts={
            "$__M9K_ALTSYNCRAM_SINGLEPORT_FULL": (101, None), "cycloneive_lcell_comb": (1947, None),
            "dffeas": (724, None), "cycloneive_io_ibuf": (14, None), "cycloneive_io_obuf": (27, None)}),
    # GOWIN EDA 1.9.8.07 on a Tang Nano 9K: "Logic 320/8640" is 297 LUT + 23 ALU + 0 ROM16 sites.
    GOWIN_PNR: dict(
        device="GW1NR-LV9QN88PC6/I5", family="Gowin", version="1.9.8.07", date="2023-11-20T22:45:04", counts={
            "Logic": (320, 8640), "LUT": (297, 8640), "ALU": (23, 6480), "Register": (74, 6693),
            "Logic Register as FF": (73, 6480), "CLS": (179, 4320), "I/O Port": (16, None), "BSRAM": (0, 26),
            "PLL": (0, 2)}),
    # GOWIN EDA 1.9.12 on the Tang Nano 20K's GW2AR-18: the utilization in a column of its own, a fractional DSP
    # count (14.75 of 24 blocks: a 9x9 multiplier is a quarter of one), the BSRAM and DSP primitives under their
    # block, and the PLLs, which from 1.9.9 only the Clock Resource Usage Summary counts.
    GOWIN_PNR_112: dict(
        device="GW2AR-LV18QN88C8/I7", family="Gowin", version="1.9.12.01", date="2026-08-01T14:19:16", counts={
            "Logic": (13963, 20736), "LUT": (10882, 20736), "ALU": (1605, 15552), "SSRAM(RAM16)": (242, None),
            "Register": (7681, 15915), "Logic Register as FF": (7607, 15552), "CLS": (8770, 10368),
            "I/O Port": (45, 66), "BSRAM": (28, 46), "DPB": (18, 46), "DSP": (14.75, 24), "MULT9X9": (7, None),
            "rPLL": (2, 2), "CLKDIV": (1, 8)},
        classes={"DPB": ("bram", "BSRAM"), "MULTADDALU18X18": ("dsp", "MULTADDALU18X18"), "rPLL": ("pll", "PLL"),
                 "OSER10": ("other", "IO logic")}),
    # Its timing: four clocks with paths, each met; the 27 MHz input, the HDMI clock and the PLLs' unused outputs
    # ("No timing paths to get frequency of ...") have no Fmax.
    GOWIN_TIMING_112: dict(
        device="GW2AR-LV18QN88C8/I7", family="Gowin", version="1.9.12.01", date="2026-08-01T14:19:17", fmax={
            "spi_sclk": (166.978, 4.0, True), "clk_sdram": (114.252, 108.0, True), "clk_logic": (79.813, 54.0, True),
            "clk_pixel": (42.916, 27.0, True)},
        absent=("clk", "clk_hdmi", "clk_hdmi_inst/rpll_inst/CLKOUTD.default_gen_clk")),
    GOWIN_TIMING: dict(
        device="GW1NR-LV9QN88PC6/I5", family="Gowin", version="1.9.8.07", date="2023-11-20T22:45:04",
        fmax={"clk_27mhz": (83.6, 50.0, True)}),
    # nextpnr-ecp5 before its SLICE BEL was split: TRELLIS_SLICE is a slice of two LUT4s (Diamond's unit); the
    # Fmax is the one after routing, not the higher one after placement.
    "nextpnr/nextpnr-ecp5-slice-layout_lfe5u25f_documented_nextpnr.log": dict(
        device=None, family="ECP5", counts={"TRELLIS_SLICE": (118, 12144), "TRELLIS_IO": (11, 197)},
        classes={"TRELLIS_SLICE": ("logic", "SLICE")},
        fmax={"$glbnet$clk_25mhz$TRELLIS_IO_IN": (131.58, 25.0, True)}),
    # nextpnr-gowin before himbaechel: a SLICE is one LUT4 site with its flip-flop, logic in LUT4s, not an "other"
    # resource; its constant drivers are no resource; the two clocks after routing, one name padded with spaces.
    "nextpnr/nextpnr-gowin-legacy-layout_gw1nr9_documented_nextpnr.log": dict(
        device=None, family="Gowin", counts={"SLICE": (1361, 8640), "IOB": (22, 274), "MUX2_LUT5": (341, 4320)},
        classes={"SLICE": ("logic", "LUT4"), "IOB": ("io", "IOB")}, absent=("VCC", "GND"),
        fmax={"Frec.clk": (84.79, 27.0, True), "ctrl.state_DFFN_Q_CLK": (186.05, 27.0, True)}),
    # The iCE40 UltraPlus oscillator through both open tools: one HFOSC by either name, the unit Radiant's.
    "yosys/yosys0.70_synth_ice40_up5k_hfosc_yosys.log": dict(
        device=None, family="iCE40", version="0.70", counts={"SB_HFOSC": (1, None), "SB_DFF": (24, None)},
        classes={"SB_HFOSC": ("other", "HFOSC")}),
    "nextpnr/nextpnr-ice40-0.11.1_up5k_hfosc_nextpnr.log": dict(
        device=None, family="iCE40", counts={"ICESTORM_HFOSC": (1, 1), "ICESTORM_LC": (27, 5280)},
        classes={"ICESTORM_HFOSC": ("other", "HFOSC")}, fmax={"clk": (79.74, 12.0, True)}),
    # iCEcube2's placer on an iCE40LP8K-CM81: the final statistics, each block counted once under its summary row.
    ICECUBE2_PLACER: dict(
        device="iCE40LP8K-CM81", family="iCE40", version="2020.12.27943", counts={
            "LogicCells": (1030, 7680), "PLBs": (236, 960), "BRAMs": (24, 32), "IOs and GBIOs": (26, 63),
            "PLLs": (1, 1), "Number of LUTs": (986, 7680), "Number of DFFs": (513, 7680),
            "Number of Carrys": (120, 7680), "Number of RAMs": (24, 32), "Number of IOs": (26, None),
            "Number of GBs": (6, None)},
        classes={"LogicCells": ("logic", "LC"), "Number of LUTs": ("logic", "LUT4"), "BRAMs": ("bram", "RAM4K"),
                 "Number of DFFs": ("ff", "FF")}),
    # The same design's Synplify log: the mapper's cells, the constant drivers GND and VCC left out.
    ICECUBE2_SYNPLIFY: dict(
        device="iCE40LP8K-CM81", family="iCE40", version="L-2016.09L+ice40", counts={
            "Block Rams": (24, 32), "SB_RAM2048x2": (24, 32), "Total  LUTs": (674, 7680), "SB_LUT4": (674, 7680),
            "Register bits not including I/Os": (514, 7680), "SB_DFFER": (298, 7680), "SB_CARRY": (116, 7680),
            "SB_IO": (26, None), "SB_GB": (6, None), "SB_PLL40_CORE": (1, None)},
        classes={"SB_RAM2048x2": ("bram", "RAM4K"), "SB_DFFNER": ("ff", "FF"), "SB_PLL40_CORE": ("pll", "PLL")},
        absent=("GND", "VCC")),
    # iCEcube2's flow report after routing: 1156 logic cells of 7680 (752 combinational + 404 sequential), the LUT4s
    # in them, and the pins, printed by direction only: 1 input + 2 output + 2 inout = 5 of the CM81's 63.
    ICECUBE2_REPORT: dict(
        device="iCE40LP8K-CM81", family="iCE40", version="2020.12.27943", counts={
            "Total Logic Cells": (1156, 7680), "Combinational Logic Cells": (752, 7680), "LUTs": (1154, 7680),
            "Logic Tiles": (240, 960), "Logic Registers": (404, 7680), "IO Registers": (0, 1280),
            "Block RAMs": (0, 32), "Pins": (5, 63), "InOut Pins": (2, 63), "Global Buffers": (7, 8), "PLLs": (1, 1)},
        classes={"Total Logic Cells": ("logic", "LC"), "LUTs": ("logic", "LUT4"), "Logic Tiles": ("logic", "PLB"),
                 "Block RAMs": ("bram", "RAM4K"), "Pins": ("io", "PIO"), "Global Buffers": ("clock_buffer", "GB")}),
    # An iCE40 UltraPlus: its hard blocks (SPRAM, DSP, oscillators, the RGB driver) as rows of their own.
    "icecube2/icecube2-2020.12_ice40up5k_usb_cdc_soc_sbt.rpt": dict(
        device="iCE40UP5K-UWG30", family="iCE40", version="2020.12.27943", counts={
            "Total Logic Cells": (1384, 5280), "Block RAMs": (0, 30), "SPRAMs": (0, 4), "DSPs": (0, 8),
            "HFOSCs": (0, 1), "RGBA_DRVs": (1, 1), "Pins": (4, 21)},
        classes={"SPRAMs": ("bram", "SPRAM"), "DSPs": ("dsp", "MAC16"), "HFOSCs": ("other", "HFOSC"),
                 "RGBA_DRVs": ("other", "RGBA_DRV")}),
    # The timer's routed Fmax per clock against its target; the input clock and the PLL's PLLOUTCORE print N/A (no
    # timing path on them), so they have none.
    ICECUBE2_TIMER: dict(
        device="iCE40LP8K", family="iCE40", version="2020.12.27943",
        fmax={"clk_app": (209.05, 191.94, True), "clk_usb": (89.49, 48.01, True)},
        absent=("clk", "u_pll/PLLOUTCORE")),
    # The packer's one figure, the logic cells the placer's summary prints too (LogicCells 1030/7680).
    "icecube2/icecube2-2020.12_ice40lp8k_fpga_led_display_packer.log": dict(
        device="iCE40LP8K-CM81", family="iCE40", version="2020.12.27943",
        counts={"used logic cells": (1030, 7680)}, classes={"used logic cells": ("logic", "LC")}),
    # An UltraPlus' timer report prints its part as "5K" only: no part, and not "iCE405K".
    "icecube2/icecube2-2020.12_ice40up5k_usb_cdc_soc_timing.rpt": dict(
        device=None, family="iCE40", version="2020.12.27943",
        fmax={"clk_3mhz": (57.11, 3.0, True), "clk_app": (53.93, 12.0, True), "clk_usb": (51.36, 48.01, True)},
        absent=("clki",)),
    "icetime/icetime_hx4k_alhambra2_apio_hardware.rpt": dict(
        device=None, family="iCE40", fmax={"critical path": (85.67, None, None)}),
    "icetime/icetime_up5k_picosoc_hardware.rpt": dict(
        device=None, family="iCE40", fmax={"critical path": (14.65, None, None)}),
}


@pytest.mark.parametrize("relative", sorted(HEADLINES))
def test_headline_numbers(relative: str, fixture_text) -> None:
    text, path = fixture_text(relative)
    expected = HEADLINES[relative]
    records = {r.native_name: r for r in parse_text(text, path)}
    any_record = next(iter(records.values()))
    assert any_record.device == expected["device"]
    if "family" in expected:
        assert any_record.family == expected["family"]
    if "version" in expected:
        assert any_record.tool_version == expected["version"]
    if "date" in expected:
        assert any_record.date == expected["date"]
    for name, (used, available) in expected.get("counts", {}).items():
        assert (records[name].used, records[name].available) == (used, available), name
    for name, (resource, unit) in expected.get("classes", {}).items():
        assert (records[name].resource, records[name].unit) == (resource, unit), name
    for name, (fmax, constraint, met) in expected.get("fmax", {}).items():
        record = records[name]
        assert (record.fmax_mhz, record.constraint_mhz, record.met) == (fmax, constraint, met), name
    assert not set(expected.get("absent", ())) & set(records)


def test_the_gatemate_log_says_its_utilisation_precedes_the_repacking(fixture_text) -> None:
    text, path = fixture_text("nextpnr/nextpnr-himbaechel-gatemate-0.11.1_ccgm1a1_self_balancing_nextpnr.log")
    with pytest.warns(ReportNote, match=r"nextpnr\.log:54: utilisation before the CPE repacking at line 130, the only "
                                        r"one the log prints: the --report JSON has the final counts"):
        parse_text(text, path)


def test_every_fixture_is_covered(fixture_text) -> None:
    sources, _ = fixture_text("SOURCES.tsv")
    listed = {"/".join(line.split("\t")[:2]) for line in sources.splitlines()[1:] if line.strip()}
    corpus = {figure.file for figure in read_headlines(REPOSITORY / "tests" / "fixtures" / "reports" / "HEADLINES.tsv")}
    assert listed - set(HEADLINES) - corpus == set()


GOWIN_OUT_OF_BSRAM = "nextpnr/nextpnr-himbaechel-gowin-0.11.1_gw2ar18_follower_1cam_vga_nextpnr.log"
# An iCE40 routed netlist has no count of its own (packed SLICEs are ECP5's): it is read for its clocks.
ICE40_ROUTED = "nextpnr/nextpnr-ice40-0.11.1_hx8k_pll_counter_routed.json"
GATEMATE_ROUTED = "nextpnr/nextpnr-himbaechel-gatemate-0.11.1_ccgm1a1_two_clocks_routed.json"  # read for its clocks


def test_an_ice40_routed_netlist_gives_no_counts(fixture_text) -> None:
    assert parse_text(*fixture_text(ICE40_ROUTED)) == []


def test_a_place_and_route_that_stopped_is_read_for_its_utilisation(fixture_text) -> None:
    """Its verdict is tests/bench/test_does_not_fit.py's; its utilisation block is whole (57 of 46 BSRAM is what
    the placer needed), its Fmax lines are the placer's estimates: none is read, and the note says why."""
    text, path = fixture_text(GOWIN_OUT_OF_BSRAM)
    with pytest.warns(ReportNote, match=r"_vga_nextpnr\.log:132: the run stopped on \"Unable to place cell"):
        records = {r.native_name: r for r in parse_text(text, path)}
    assert (records["BSRAM"].used, records["BSRAM"].available) == (57, 46)
    assert not any(r.resource == "fmax_mhz" for r in records.values())
    cut = text[:text.index("ERROR: Unable to place")]  # the same log cut before nextpnr stopped: refused
    with pytest.raises(ParseError, match="expected nextpnr's closing"):
        parse_text(cut, path)



ALLOW_FAIL = "nextpnr/nextpnr-ecp5-0.11.1_lfe5u85f_counter3_allow_fail_nextpnr.log"


def test_a_log_cut_after_its_last_figure_is_read_with_a_note(fixture_text) -> None:
    text, path = fixture_text(ALLOW_FAIL)
    lines = text.splitlines(keepends=True)
    final = next(n for n, line in enumerate(lines) if line.startswith("Warning: Max frequency"))
    with pytest.warns(ReportNote, match=rf"{final + 3}: cut after its last figure"):
        records = {r.native_name: r for r in parse_text("".join(lines[:final + 3]), path)}
    assert records["clk$TRELLIS_IO_IN"].fmax_mhz == 583.43  # the routed figure, never the placed one
    assert records["TRELLIS_COMB"].used == 4


def test_a_log_cut_before_its_routed_figures_is_refused(fixture_text) -> None:
    text, path = fixture_text(ALLOW_FAIL)
    lines = text.splitlines(keepends=True)
    routed = next(n for n, line in enumerate(lines) if line.startswith("Info: Routing complete."))
    with pytest.raises(ParseError, match=rf"log:{routed + 5}: expected nextpnr's closing"):
        parse_text("".join(lines[:routed + 5]), path)

def test_radiant_timing_without_clock_constraints_is_a_report_of_no_clocks(fixture_text) -> None:
    assert parse_text(*fixture_text("radiant/radiant2024.1_ice40up5k_lab7_impl_1.twr")) == []


def test_radiant_timing_cut_before_its_clock_summary_ends_is_refused(fixture_text) -> None:
    text, path = fixture_text(RADIANT_TWR)
    with pytest.raises(ParseError, match=r"expected the 'Endpoint slacks' after the Clock Summary, found end of file"):
        parse_text(text[:text.index("\n2.2  Endpoint slacks") + 1], path)


def test_quartus_children_name_their_parent(fixture_text) -> None:
    text, path = fixture_text("quartus/quartus18.1.1_cyclone10lp_10cl025_cyc1000.fit.summary")
    records = {r.native_name: r for r in parse_text(text, path)}
    assert records["Dedicated logic registers"].parent == "Total logic elements"
    assert records["Total registers"].parent is None
    assert (records["Total logic elements"].resource, records["Total logic elements"].unit) == ("logic", "LE")


def test_machxo2_block_ram_and_clock_buffers_are_in_their_own_units(fixture_text) -> None:
    text, path = fixture_text(D + "diamond3.14_lcmxo2-4000hc_sdram_controller_impl1.mrp")
    records = {r.native_name: r for r in parse_text(text, path)}
    assert (records["Number of block RAMs"].resource, records["Number of block RAMs"].unit) == ("bram", "EBR9K")
    assert (records["Number of DCCA"].resource, records["Number of PIO sites used"].resource) == ("clock_buffer", "io")
    assert records["Number of PIO sites used (JTAG)"].parent == "Number of PIO sites used"


def test_diamond_dsp_components_name_the_sites_they_take(fixture_text) -> None:
    """Two MULT18X18D are the 4 MULT9 sites Diamond counts below them: the DSPs are counted once."""
    text, path = fixture_text(D + "diamond3.13_lfe5u85f_sdr_hls_top_impl.mrp")
    dsp = [r for r in parse_text(text, path) if r.resource == "dsp"]
    assert {(r.native_name, r.unit, r.used) for r in dsp if r.parent is None} == {
        ("Number of Used DSP MULT Sites", "MULT9 site", 4), ("Number of Used DSP ALU Sites", "ALU site", 0),
        ("Number of Used DSP PRADD Sites", "PRADD site", 0)}
    assert {r.parent for r in dsp if r.native_name == "MULT18X18D"} == {"Number of Used DSP MULT Sites"}


# Radiant's Design Summary of an iCE40UP5K design with carry chains, as a public README quotes it (no whole report
# with ripple logic was found): 1035 + 139 + 1 + 138 = 1313 LUT4s, the 138 being 69 ripple slices.
RADIANT_RIPPLE = """\
   Number of LUT4s:           1313 out of  5280 (25%)
      Number of logic LUT4s:             1035
      Number of inserted feedthru LUT4s: 139
      Number of replicated LUT4s:          1
      Number of ripple logic:             69 (138 LUT4s)
"""


def test_radiant_ripple_slices_are_not_lut4s(fixture_text) -> None:
    text, path = fixture_text("radiant/radiant2024.1_ice40up5k_lab7_impl_1.mrp")
    start, end = text.index("   Number of LUT4s:"), text.index("   Number of IO sites used:")
    records = parse_text(text[:start] + RADIANT_RIPPLE + text[end:], path)
    lut4 = {r.native_name: r.used for r in records if r.unit == "LUT4"}
    assert lut4.pop("Number of LUT4s") == 1313 == sum(lut4.values())
    ripple = next(r for r in records if r.native_name == "Number of ripple logic")
    assert (ripple.used, ripple.unit, ripple.parent) == (69, "ripple slice", "Number of LUT4s")


def test_quartus_standard_and_pro_versions_are_read_in_full(fixture_text) -> None:
    text, path = fixture_text("quartus/quartus18.1.1_cyclone10lp_10cl025_cyc1000.fit.summary")
    for printed in ("22.1std.2 Build 922 07/20/2023 SC Lite Edition", "21.4.0 Build 67 12/06/2021 SC Pro Edition"):
        edited = text.replace("18.1.1 Build 646 04/11/2019 SJ Lite Edition", printed)
        assert edited != text and {r.tool_version for r in parse_text(edited, path)} == {printed.split()[0]}


def test_a_timing_report_cut_between_its_tables_is_refused(fixture_text) -> None:
    # Cut before the corner's setup summary, the Fmax would lose its verdict: the Table of Contents lists it.
    text, path = fixture_text("quartus/quartus17.1_max10_10m08_blinky.sta.rpt")
    cut = text[: text.rindex("\n+", 0, text.index("; Slow 1200mV 85C Model Setup Summary")) + 1]
    assert cut.endswith("\n\n\n")
    with pytest.raises(ParseError, match=r"sta\.rpt:\d+: expected the table 'Slow 1200mV 85C Model Setup Summary' "
                                         r"its Table of Contents lists"):
        parse_text(cut, path)


def test_a_yosys_log_without_its_banner_cut_before_its_version_is_refused(fixture_text) -> None:
    # The property test's find: cut after "End of script.", the counts came without the version the whole log gives.
    text, path = fixture_text("yosys/yosys0.7-layout_synth_ice40_documented_yosys.log")
    cut = text[: text.index("Yosys 0.7 (")]
    with pytest.raises(ParseError, match=r"yosys\.log:24: expected the 'Yosys <version>' line yosys prints after "
                                         r"'End of script\.'"):
        parse_text(cut, path)


def test_a_capacity_the_report_prints_is_kept_and_a_rated_one_that_differs_is_a_note(fixture_text) -> None:
    text, path = fixture_text("radiant/radiant2024.1_ice40up5k_lab7_impl_1.par")
    with pytest.warns(ReportNote, match=r"\.par: PIO bonded: the report prints 36 available, the iCE40UP5K-SG48 is "
                                        r"rated 39: the report's is used"):
        bonded = next(r for r in parse_text(text, path) if r.native_name == "PIO bonded")
    assert (bonded.available, bonded.capacity_source) == (36, "tool")


def test_a_part_given_to_a_report_that_names_none_counts_against_the_part_as_sold(fixture_text) -> None:
    """nextpnr runs the Alhambra II's HX4K as the 8K die and prints the die's 7680 cells: the part has 3520."""
    _, path = fixture_text("nextpnr/nextpnr-ice40-0.11.1_hx8k_pll_counter_report.json")
    parsed = parse_paths([Path(path)], device="iCE40HX4K-TQ144")
    cells = next(r for r in parsed.records if r.native_name == "ICESTORM_LC")
    assert (cells.available, cells.capacity_source) == (3520, "rated")
    assert f"{path}: ICESTORM_LC: the report prints 7680 available, the iCE40HX4K-TQ144 is rated 3520: the part's " \
           f"rated is used" in parsed.notes


def test_ultrascale_names_have_their_classes(fixture_text) -> None:
    """A placed Zynq UltraScale+ RFSoC: CLB names, the 8-bit carry, UltraRAM, the UltraScale clock buffers."""
    records = {r.native_name: r for r in parse_text(*fixture_text(ULTRASCALE))}
    classes = {name: (r.resource, r.unit, r.used, r.available, r.parent) for name, r in records.items()}
    assert classes["CLB LUTs"] == ("logic", "LUT6", 29992, 425280, None)
    assert classes["LUT as Shift Register"] == ("lutram", "LUT6", 20647, None, "LUT as Memory")
    assert classes["CLB Registers"] == ("ff", "FF", 25689, 850560, None)
    assert classes["CARRY8"] == ("carry", "CARRY8", 91, 53160, None)
    assert classes["F9 Muxes"][:2] == ("logic", "MUXF9")
    assert classes["URAM"] == ("bram", "URAM288", 0, 80, None)  # UltraRAM is not a Block RAM Tile
    assert classes["Block RAM Tile"] == ("bram", "RAMB36 tile", 66.5, 1080, None)
    # one block, counted once: RAMB36E2 only is the same 66 as its RAMB36/FIFO
    assert classes["RAMB36E2 only"] == ("bram", "RAMB36", 66, None, "RAMB36/FIFO")
    assert classes["DSP48E2 only"] == ("dsp", "DSP48E2", 376, None, "DSPs")
    assert classes["DSPs"][:2] == ("dsp", "DSP48E2")  # UltraScale's slice, not the 7 series' DSP48E1
    assert classes["CLB"] == ("logic", "CLB", 6856, 53160, None)  # the packed unit: CLBs the placer filled
    assert classes["CLBM"] == ("logic", "CLB", 4759, None, "CLB")
    assert {name: classes[name][:3] for name in ("BUFGCE", "BUFG_GT", "BUFG_PS", "MMCM", "PLL")} == {
        "BUFGCE": ("clock_buffer", "BUFG", 5), "BUFG_GT": ("clock_buffer", "BUFG_GT", 1),
        "BUFG_PS": ("clock_buffer", "BUFG_PS", 1), "MMCM": ("pll", "MMCM", 1), "PLL": ("pll", "PLL", 0)}


@pytest.mark.parametrize(("part", "die", "family"), [
    ("xc7k325tffg900-2", "XC7K325T", "Kintex-7"), ("xc7s50csga324-1", "XC7S50", "Spartan-7"),
    ("xc7vx485tffg1761-2", "XC7VX485T", "Virtex-7"), ("xc7v2000tflg1925-1", "XC7V2000T", "Virtex-7"),
    ("xczu3egsbva484-1", "XCZU3EG", "Zynq UltraScale+"), ("xczu3eg-sbva484-1-e", "XCZU3EG", "Zynq UltraScale+"),
    ("xczu48dr-ffvg1517-2-e", "XCZU48DR", "Zynq UltraScale+ RFSoC"), ("zu9eg-ffvb1156", "XCZU9EG", "Zynq UltraScale+"),
    ("xcku040-ffva1156-2-e", "XCKU040", "Kintex UltraScale"), ("xcku5p-ffvb676-2-e", "XCKU5P", "Kintex UltraScale+"),
    ("xcvu9p-flga2104-2L-e", "XCVU9P", "Virtex UltraScale+"), ("xcau15p-ffvb676-2-e", "XCAU15P", "Artix UltraScale+"),
])
def test_xilinx_parts_name_their_family(part: str, die: str | None, family: str | None) -> None:
    assert (device_key(part)[0], family_of(part)) == (die, family)


def test_a_7_series_placed_report_gives_its_packed_slices(fixture_text) -> None:
    text, path = fixture_text("vivado/vivado2014.4_xc7a100t_utilization_placed.rpt")
    records = {r.native_name: r for r in parse_text(text, path)}
    assert [(records[n].unit, records[n].used, records[n].available, records[n].parent)
            for n in ("Slice", "SLICEL", "SLICEM")] == [("SLICE", 268, 15850, None), ("SLICE", 198, None, "Slice"),
                                                        ("SLICE", 70, None, "Slice")]


def test_ice40_ultraplus_blocks_have_their_classes(fixture_text) -> None:
    text, path = fixture_text("radiant/radiant2024.1_ice40up5k_lab7_impl_1.par")
    records = {r.native_name: r for r in parse_text(text, path)}
    assert (records["SRAM"].resource, records["SRAM"].unit, records["SRAM"].available) == ("bram", "SPRAM", 4)
    assert (records["DSP"].resource, records["HFOSC"].unit) == ("dsp", "HFOSC")


def test_a_gowin_fmax_row_short_of_its_cells_is_named_by_its_line(fixture_text) -> None:
    """A row of the Max Frequency Summary that lost its constraint and Fmax cells: the error names the row's line
    (found by the property test at 300 examples as an IndexError)."""
    text, path = fixture_text(GOWIN_TIMING)
    lines = text.splitlines(keepends=True)
    table = next(n for n, line in enumerate(lines) if '<a name="Max_Frequency_Report">' in line)
    row = next(n for n in range(table, len(lines)) if lines[n].strip() == "<td>clk_27mhz</td>") - 2  # its <tr>
    cut = "".join(lines[:row + 3] + lines[row + 7:])  # number and clock kept, the four cells after them gone
    with pytest.raises(ParseError, match=rf"tr_content\.html:{row + 1}: expected a row of four cells: number, clock, "
                                         r"constraint, actual Fmax, found 2 cells"):
        parse_text(cut, path)


def test_gowin_logic_is_counted_once_in_its_parts(fixture_text) -> None:
    records = parse_text(*fixture_text(GOWIN_PNR))
    logic = next(r for r in records if r.native_name == "Logic")
    parts = {r.native_name: r.used for r in records if r.parent == "Logic"}
    assert parts == {"LUT": 297, "ALU": 23, "ROM16": 0, "SSRAM(RAM16)": 0}
    assert logic.used == parts["LUT"] + parts["ALU"] + parts["ROM16"] == 320
    assert not any("," in r.native_name for r in records)  # the "--LUT,ALU,ROM16" row is not a second total


def test_gowin_logic_counts_its_ram16_as_six_lut4_sites(fixture_text) -> None:
    """GOWIN EDA 1.9.12's Logic total holds each SSRAM (RAM16) as six LUT4 sites, as the report's own numbers add
    up (13963 = 10882 + 1605 + 24 + 6 x 242), so the parts are read as printed and none is a second total."""
    records = parse_text(*fixture_text(GOWIN_PNR_112))
    logic = next(r for r in records if r.native_name == "Logic")
    parts = {r.native_name: r.used for r in records if r.parent == "Logic"}
    assert parts == {"LUT": 10882, "ALU": 1605, "ROM16": 24, "SSRAM(RAM16)": 242}
    assert logic.used == parts["LUT"] + parts["ALU"] + parts["ROM16"] + 6 * parts["SSRAM(RAM16)"] == 13963


def test_a_gowin_timing_report_cut_before_its_slack_summary_is_refused(fixture_text) -> None:
    # The property test's find: cut after the Fmax table, the clocks came without their verdicts.
    text, path = fixture_text(GOWIN_TIMING_112)
    cut = text[: text.index('<h2><a name="Total_Negative_Slack_Report">')]
    with pytest.raises(ParseError, match=r"tr_content\.html:\d+: expected the 'Total Negative Slack Summary' after "
                                         r"the Fmax table"):
        parse_text(cut, path)


def test_icecube2_statistics_name_the_summary_row_that_totals_them(fixture_text) -> None:
    """The placer prints its statistics three times (input, after packing, final): the final ones are read (986
    LUTs, not the input's 674), and a block the summary totals is counted once."""
    records = parse_text(*fixture_text(ICECUBE2_PLACER))
    parents = {r.native_name: r.parent for r in records}
    assert {name: parents[name] for name in ("Number of RAMs", "Number of ROMs", "Number of IOs", "Number of GBIOs",
                                            "Number of PLLs", "Number of LUTs")} == {
        "Number of RAMs": "BRAMs", "Number of ROMs": "BRAMs", "Number of IOs": "IOs and GBIOs",
        "Number of GBIOs": "IOs and GBIOs", "Number of PLLs": "PLLs", "Number of LUTs": None}
    assert [r.used for r in records if r.native_name == "Number of LUTs"] == [986]
    assert not any(r.resource == "fmax_mhz" for r in records)  # the placement estimate is not an Fmax


def test_synplify_cells_name_the_total_that_counts_them(fixture_text) -> None:
    records = parse_text(*fixture_text(ICECUBE2_SYNPLIFY))
    totals = {r.native_name: r.used for r in records if r.parent is None and r.resource in ("ff", "bram", "logic")}
    for total, used in totals.items():
        children = [r.used for r in records if r.parent == total]
        assert sum(children) == used or not children, total
    assert sum(r.used for r in records if r.native_name.startswith("SB_DFF")) == totals[
        "Register bits not including I/Os"] == 514
    lines = fixture_text(ICECUBE2_SYNPLIFY)[0].splitlines(keepends=True)
    mapped = next(n for n, line in enumerate(lines) if line.startswith("Mapper successful!"))
    with pytest.raises(ParseError, match=r"expected the mapper's closing 'Mapper successful!', found end of file"):
        parse_text("".join(lines[:mapped]), fixture_text(ICECUBE2_SYNPLIFY)[1])


def test_an_icecube2_placer_log_cut_after_its_summary_is_read_with_a_note(fixture_text) -> None:
    text, path = fixture_text(ICECUBE2_PLACER)
    lines = text.splitlines(keepends=True)
    summary_end = next(n for n, line in enumerate(lines) if line.startswith("####"))
    with pytest.warns(ReportNote, match=rf"sbtplacer\.log:{summary_end}: cut after its 'Device Utilization Summary'"):
        cut = parse_text("".join(lines[:summary_end]), path)
    assert cut == parse_text(text, path)
    statistics = next(n for n, line in enumerate(lines) if line.strip() == "Final Design Statistics")
    with pytest.raises(ParseError, match=rf"sbtplacer\.log:{statistics + 5}: expected the 'Device Utilization "
                                         r"Summary' after the 'Final Design Statistics', found end of file"):
        parse_text("".join(lines[:statistics + 4]), path)


def test_icecube2_report_parts_sum_to_the_total_that_names_them(fixture_text) -> None:
    records = parse_text(*fixture_text(ICECUBE2_REPORT))
    for total in ("Total Logic Cells", "Pins"):
        parts = [r.used for r in records if r.parent == total]
        assert len(parts) in (2, 3) and sum(parts) == next(r.used for r in records if r.native_name == total)
    assert not any(r.parent for r in records if r.native_name not in (
        "Combinational Logic Cells", "Sequential Logic Cells", "Input Pins", "Output Pins", "InOut Pins"))


@pytest.mark.parametrize("relative, cut_after", [
    (ICECUBE2_REPORT, "        Output Pins:"),  # an InOut pin short: the Pins total would be wrong
    (ICECUBE2_TIMER, "Clock: clk_usb"),  # one clock of the four printed
])
def test_an_icecube2_report_cut_inside_its_table_is_refused(fixture_text, relative: str, cut_after: str) -> None:
    text, path = fixture_text(relative)
    lines = text.splitlines(keepends=True)
    end = next(n for n, line in enumerate(lines) if line.startswith(cut_after)) + 1
    with pytest.raises(ParseError, match=rf"{relative.split('/')[1]}:{end + 1}: expected "):
        parse_text("".join(lines[:end]), path)


# The Clock Frequency Summary of another real iCEcube2 timer report, as pbozeman/vanilla-ice40's README quotes it
# (its report is committed gzipped): a port clock named top|port, and a PLL's two outputs, one without a path.
VANILLA_ICE40_CLOCKS = """\
Clock: CLK                                    | Frequency: 114.16 MHz  | Target: 100.00 MHz  |
Clock: adc_xy_vga_3to2_top|L_ADC_CLK_TO_FPGA  | Frequency: 210.61 MHz  | Target: 1.00 MHz    |
Clock: vga_pll_inst.pll_inst/PLLOUTCORE       | N/A                    | Target: 25.00 MHz   |
Clock: vga_pll_inst.pll_inst/PLLOUTGLOBAL     | Frequency: 187.86 MHz  | Target: 25.00 MHz   |
"""


def test_icecube2_clock_names_may_hold_the_bar_of_a_port_clock(fixture_text) -> None:
    text, path = fixture_text(ICECUBE2_TIMER)
    lines = text.splitlines(keepends=True)
    first = next(n for n, line in enumerate(lines) if line.startswith("Clock: "))
    swapped = "".join(lines[:first] + VANILLA_ICE40_CLOCKS.splitlines(keepends=True) + lines[first + 4:])
    fmax = {r.clock: (r.fmax_mhz, r.constraint_mhz, r.met) for r in parse_text(swapped, path)}
    assert fmax == {"CLK": (114.16, 100.0, True), "adc_xy_vga_3to2_top|L_ADC_CLK_TO_FPGA": (210.61, 1.0, True),
                    "vga_pll_inst.pll_inst/PLLOUTGLOBAL": (187.86, 25.0, True)}


def test_an_icecube2_router_log_is_refused_with_where_its_figures_are(fixture_text) -> None:
    """The router prints iterations, nets and its run time: no resource or timing figure to read."""
    with pytest.raises(ParseError, match=r"sbrouter\.log:4: expected a report with resource or timing figures "
                                         r"\(iCEcube2's router log prints none: the routed design's are in "
                                         r"sbt/outputs/<top>_sbt\.rpt and timer/<top>_timing\.rpt\), found the "
                                         r"router's log"):
        parse_text(*fixture_text(ICECUBE2_ROUTER))


def test_ise_breakdowns_name_the_total_they_break_down(fixture_text) -> None:
    parents = {r.native_name: r.parent for r in parse_text(*fixture_text(ISE_MRP))}
    assert parents["Number used as logic"] == "Number of Slice LUTs"
    assert parents["Number using O6 output only"] == "Number used as logic"  # two levels down
    assert parents["Number with same-slice carry load"] == "Number used exclusively as route-thrus"
    assert parents["Number of occupied Slices"] is None and parents["Number of bonded IOBs"] is None


def test_ise_timing_met_follows_the_setup_errors_and_a_cut_report_is_refused(fixture_text) -> None:
    text, path = fixture_text(ISE_TWR)
    failing = text.replace("0 timing errors detected. (0 setup errors,", "3 timing errors detected. (3 setup errors,")
    assert failing != text and [r.met for r in parse_text(failing, path)] == [False]
    with pytest.raises(ParseError, match=r"expected TRCE's closing 'Analysis completed \.\.\.', found end of file"):
        parse_text(text[:text.index("Analysis completed")], path)


def test_units_never_mix_lut4_with_alm_or_lut6(fixture_text) -> None:
    units = set()
    for relative in ("quartus/quartus15.1_cycloneV_5ceba4_de0cv.fit.summary",
                     "vivado/vivado2025.2_xc7a100t_utilization_placed.rpt",
                     "diamond/diamond3.13_lfe5u85f_sdr_hls_top_impl.mrp"):
        text, path = fixture_text(relative)
        units |= {r.unit for r in parse_text(text, path) if r.resource == "logic" and r.parent is None}
    assert {"ALM", "LUT6", "LUT4", "SLICE"} <= units


@pytest.mark.parametrize(("stem", "clocks"), [
    # the PLL's output (targets/ulx3s/sys_clock.v, instance clocks.pll)
    ("nextpnr-ecp5-0.11.1_lfe5u85f_pll_counter", {"sys_clk": "clocks.pll.CLKOP"}),
    # the global buffer nextpnr-ice40 puts on the PLL's output A, wired to it outside the netlist
    ("nextpnr-ice40-0.11.1_hx8k_pll_counter", {"sys_clk": "clocks.pll_pllout_a"}),
    # the port, through its IO and global buffer
    ("nextpnr-ecp5-0.11.1_lfe5u85f_counter3", {"$glbnet$clk$TRELLIS_IO_IN": "clk"}),
    # two pins through GateMate's one GLBOUT, side by side (its GLB0 from USR_GLB0, GLB1 from USR_GLB1)
    ("nextpnr-himbaechel-gatemate-0.11.1_ccgm1a1_two_clocks", {"$iopadmap$clk_a": "clk_a", "$iopadmap$clk_b": "clk_b"}),
])
def test_a_clock_is_named_by_its_source(stem: str, clocks: dict[str, str], fixture_text, tmp_path: Path) -> None:
    """A build directory's Fmax records name the clock by where it comes from, read from the routed netlist: a
    name the design's edits leave alone, so the gate compares the same clock run after run."""
    for kind, name in (("report", NEXTPNR_REPORT), ("routed", NEXTPNR_ROUTED)):
        relative = f"nextpnr/{stem}_{kind}.json"
        if (REPOSITORY / "tests" / "fixtures" / "reports" / relative).is_file():
            (tmp_path / name).write_text(fixture_text(relative)[0])
    if not (tmp_path / NEXTPNR_REPORT).is_file():  # counter3 has no report of its own: its clock's line
        (tmp_path / NEXTPNR_REPORT).write_text(json.dumps({"utilization": {}, "fmax": {
            "$glbnet$clk$TRELLIS_IO_IN": {"achieved": 300.0, "constraint": 25}}}))
    found = {r.native_name: r.clock for r in read_build_directory(tmp_path) if r.resource == "fmax_mhz"}
    assert found == clocks
