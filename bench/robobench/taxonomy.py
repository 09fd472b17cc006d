# SPDX-License-Identifier: MIT
"""Native resource names -> normalized classes, and the devices' rated capacities.

Classes: ``logic`` (LUT4, LC, LUT6, LE, ALM, SLICE: compared only within one unit), ``ff``, ``carry``,
``bram``, ``lutram``, ``dsp``, ``io``, ``pll``, ``clock_buffer``, ``other``; Fmax records use ``fmax_mhz``.

This file is the one table. To read a new tool's names, add them to the tool's map below (``OPEN_FLOW`` for
yosys cells and nextpnr BELs, ``DIAMOND``, ``VIVADO``, ``QUARTUS``). To rate a new part, add its die to
``DIES`` (capacities by (class, unit), from the vendor's family data sheet) and its user I/O per package to
``PACKAGE_IO``; :func:`device_key` splits a part name into (die, package).

A capacity a report prints for its own part is the report's (``capacity_source == "tool"``); the rated table
fills only what it leaves out, and a disagreement between the two is a note (``robobench.parsers.common``). A
report that names no part (nextpnr, yosys), given the part it was built for, counts against the part as sold:
nextpnr places an iCE40HX4K on the 8K die and reports 7680 logic cells, while the HX4K is sold as 3520; the
note says so.
"""

from __future__ import annotations

import re

ClassUnit = tuple[str, str]
# Every resource class a table below maps a name to (tests/bench/test_taxonomy.py holds each table to it).
CLASSES = ("logic", "ff", "carry", "bram", "lutram", "dsp", "io", "pll", "clock_buffer", "other")

# The constant drivers a vendor's synthesis report (Synplify) or nextpnr's Gowin utilisation lists as cells: no
# hardware, so their readers drop them. (yosys' cell counts keep them, as its own 'Number of cells' does.)
CONSTANT_DRIVERS = frozenset({"GND", "VCC"})

# Yosys cell types and nextpnr BEL types, ECP5 and iCE40.
OPEN_FLOW: dict[str, ClassUnit] = {
    # ECP5, yosys cells
    "LUT4": ("logic", "LUT4"),
    "PFUMX": ("logic", "PFUMX"),
    "L6MUX21": ("logic", "L6MUX21"),
    "CCU2C": ("carry", "CCU2C"),
    "TRELLIS_FF": ("ff", "FF"),
    "TRELLIS_DPR16X4": ("lutram", "DPR16X4"),
    "DP16KD": ("bram", "DP16KD"),
    "PDPW16KD": ("bram", "DP16KD"),
    "MULT18X18D": ("dsp", "MULT18X18D"),
    "ALU54B": ("dsp", "ALU54B"),
    "TRELLIS_IO": ("io", "PIO"),
    "EHXPLLL": ("pll", "PLL"),
    "DCCA": ("clock_buffer", "DCCA"),
    # ECP5, nextpnr BELs (a TRELLIS_COMB is one LUT4 site, carry halves included)
    "TRELLIS_COMB": ("logic", "LUT4"),
    "TRELLIS_RAMW": ("lutram", "RAMW"),
    "SLICE": ("logic", "SLICE"),  # packed SLICE sites, counted from nextpnr's routed netlist
    # nextpnr-ecp5 before its SLICE BEL was split into TRELLIS_COMB / TRELLIS_FF: one SLICE site of two
    # LUT4s and two flip-flops, the unit Diamond counts
    "TRELLIS_SLICE": ("logic", "SLICE"),
    # iCE40, yosys cells
    "SB_LUT4": ("logic", "LUT4"),
    "SB_CARRY": ("carry", "SB_CARRY"),
    "SB_RAM40_4K": ("bram", "RAM4K"),
    "SB_SPRAM256KA": ("bram", "SPRAM"),
    "SB_MAC16": ("dsp", "MAC16"),
    "SB_IO": ("io", "PIO"),
    "SB_GB": ("clock_buffer", "GB"),
    "SB_GB_IO": ("clock_buffer", "GB"),
    # iCE40, nextpnr BELs
    "ICESTORM_LC": ("logic", "LC"),
    "ICESTORM_RAM": ("bram", "RAM4K"),
    "ICESTORM_DSP": ("dsp", "MAC16"),
    "ICESTORM_SPRAM": ("bram", "SPRAM"),
    "ICESTORM_PLL": ("pll", "PLL"),
    # iCE40 UltraPlus oscillators, yosys cells and nextpnr BELs, in the unit Radiant's reports count them in
    "SB_HFOSC": ("other", "HFOSC"),
    "ICESTORM_HFOSC": ("other", "HFOSC"),
    "SB_LFOSC": ("other", "LFOSC"),
    "ICESTORM_LFOSC": ("other", "LFOSC"),
}
# Xilinx 7-series, yosys synth_xilinx cells (the synthesis estimate): a LUTk is one LUT6 site, as Vivado's "Slice
# LUTs" counts them (so LUT4 here is not the ECP5's LUT4); shift registers are LUTs too (Vivado's "LUT as Memory").
YOSYS_XC7: dict[str, ClassUnit] = {
    **{f"LUT{k}": ("logic", "LUT6") for k in range(1, 7)},
    **{name: ("ff", "FF") for name in ("FDRE", "FDSE", "FDCE", "FDPE", "LDCE", "LDPE")},
    **{name: ("io", "IOB") for name in ("IBUF", "IBUFG", "OBUF", "OBUFT", "IOBUF")},
    "MUXF7": ("logic", "MUXF7"),
    "MUXF8": ("logic", "MUXF8"),
    "CARRY4": ("carry", "CARRY4"),
    "SRL16E": ("lutram", "LUT6"),
    "SRLC32E": ("lutram", "LUT6"),
    "RAMB18E1": ("bram", "RAMB18"),
    "RAMB36E1": ("bram", "RAMB36"),
    "DSP48E1": ("dsp", "DSP48E1"),
    "BUFG": ("clock_buffer", "BUFG"),
    "BUFGCTRL": ("clock_buffer", "BUFG"),
    "MMCME2_BASE": ("pll", "MMCM"),
    "MMCME2_ADV": ("pll", "MMCM"),
    "PLLE2_BASE": ("pll", "PLL"),
    "INV": ("logic", "INV"),  # folded into the LUTs by Vivado
}
# Intel Cyclone IV E (the Cyclone 10 LP's fabric), yosys synth_intel cells.
YOSYS_INTEL: dict[str, ClassUnit] = {
    "cycloneive_lcell_comb": ("logic", "LE"),
    "dffeas": ("ff", "FF"),
    "altsyncram": ("bram", "M9K"),
    # yosys' own M9K matches (brams_m9k.txt), left unmapped by the estimate's synthesis: one block each
    "$__M9K_ALTSYNCRAM_SINGLEPORT_FULL": ("bram", "M9K"),
    "cycloneive_io_ibuf": ("io", "pin"),
    "cycloneive_io_obuf": ("io", "pin"),
    "cycloneive_pll": ("pll", "PLL"),
}
# Gowin LittleBee/Arora (GW1N, GW2A), yosys synth_gowin cells and nextpnr-himbaechel-gowin BELs, which keep the
# cells' names. A BSRAM is one 18 Kbit block whatever its port shape; multipliers keep their own widths. The
# nextpnr-gowin of before himbaechel has a SLICE BEL per LUT4 with its flip-flop (its gowin/arch.cc, "common LUT+DFF
# code": 8640 on the GW1NR-9, its 8640 LUT4s), so a SLICE counts LUT4 sites, as GOWIN EDA's "Logic" does.
GOWIN_FLIP_FLOPS = tuple(f"DFF{edge}{kind}" for edge in ("", "N") for kind in ("", "E", "S", "SE", "R", "RE",
                                                                                 "P", "PE", "C", "CE"))
# GOWIN's primitives, by the names both yosys/nextpnr and GOWIN EDA's breakdown rows (1.9.9 on) give them.
GOWIN_BSRAM = ("SP", "SPX9", "SDP", "SDPX9", "SDPB", "SDPX9B", "DP", "DPX9", "DPB", "DPX9B", "ROM", "ROMX9", "pROM",
               "pROMX9", "BSRAM")
GOWIN_DSP = ("MULT9X9", "MULT12X12", "MULT18X18", "MULT36X36", "MULTALU18X18", "MULTALU36X18", "MULTADDALU18X18",
             "ALU54D")
GOWIN_IO_LOGIC = ("ODDR", "ODDRC", "IDDR", "IDDRC")
# Only GOWIN EDA's rows name these: nextpnr's report lists its unused pre-adder BELs, which as DSPs would be rows.
GOWIN_EDA_DSP = ("PADD9", "PADD18")
GOWIN_EDA_IO_LOGIC = ("OSER4", "OSER8", "OSER10", "OVIDEO", "IDES4", "IDES8", "IDES10", "IVIDEO")
GOWIN_PLLS = ("rPLL", "PLLVR", "PLL", "PLLA")
GOWIN: dict[str, ClassUnit] = {
    **{f"LUT{k}": ("logic", "LUT4") for k in range(1, 5)},
    **{f"MUX2_LUT{k}": ("logic", "MUX2") for k in range(5, 9)},
    **{name: ("ff", "FF") for name in GOWIN_FLIP_FLOPS},
    "SLICE": ("logic", "LUT4"),
    "ALU": ("carry", "ALU"),
    **{name: ("bram", "BSRAM") for name in GOWIN_BSRAM},
    **{name: ("lutram", "RAM16") for name in ("RAM16S1", "RAM16S2", "RAM16S4", "RAM16SDP1", "RAM16SDP2",
                                               "RAM16SDP4", "RAMW")},
    **{name: ("dsp", name) for name in GOWIN_DSP},
    **{name: ("io", "IOB") for name in ("IBUF", "OBUF", "IOBUF", "TBUF", "IOB", "ELVDS_OBUF", "TLVDS_OBUF")},
    **{name: ("other", "IO logic") for name in GOWIN_IO_LOGIC},
    **{name: ("pll", "PLL") for name in GOWIN_PLLS},
    "BUFG": ("clock_buffer", "BUFG"),
    "DQCE": ("clock_buffer", "DQCE"),
    "DCS": ("clock_buffer", "DCS"),
}

# Lattice Nexus (CrossLink-NX, Certus-NX), yosys synth_nexus cells and nextpnr-nexus BELs. An OXIDE_COMB is one
# LUT4 site, as on the ECP5; an EBR is an 18-Kbit block (DP16K and its one-port and pseudo-dual-port shapes), an
# LRAM a 512-Kbit one. nextpnr places a multiplier as pieces of the DSP slices: the multipliers are the DSP count,
# their pre-adders, registers and accumulators (PREADD9_CORE, REG18_CORE, ACC54_CORE) parts of the same slices.
NEXUS_FLIP_FLOPS = tuple(f"{prefix}FD1P3{kind}" for prefix in ("", "I", "O") for kind in ("BX", "DX", "IX", "JX"))
NEXUS: dict[str, ClassUnit] = {
    "LUT4": ("logic", "LUT4"),
    "WIDEFN9": ("logic", "WIDEFN9"),
    "INV": ("logic", "INV"),
    "OXIDE_COMB": ("logic", "LUT4"),
    "CCU2": ("carry", "CCU2"),
    **{name: ("ff", "FF") for name in (*NEXUS_FLIP_FLOPS, "OXIDE_FF")},
    **{name: ("bram", "EBR") for name in ("DP16K", "PDP16K", "PDPSC16K", "SP16K", "OXIDE_EBR")},
    **{name: ("bram", "LRAM") for name in ("DPSC512K", "PDPSC512K", "SP512K", "LRAM_CORE")},
    **{name: ("lutram", name) for name in ("DPR16X4", "SPR16X4", "RAMW")},
    **{name: ("dsp", name) for name in ("MULT9X9", "MULT18X18", "MULT18X36", "MULT36X36", "MULTPREADD9X9",
                                         "MULTPREADD18X18", "MULTADDSUB18X18", "MULTADDSUB36X36", "MULT9_CORE",
                                         "MULT18_CORE", "MULT18X36_CORE", "MULT36_CORE")},
    **{name: ("other", "DSP part") for name in ("PREADD9_CORE", "REG18_CORE", "ACC54_CORE")},
    **{name: ("io", "IO") for name in ("IB", "OB", "BB", "OBZ", "SEIO33_CORE", "SEIO18_CORE", "DIFFIO18_CORE")},
    **{name: ("other", "IO logic") for name in ("ODDRX1", "IDDRX1", "SIOLOGIC", "IOLOGIC")},
    **{name: ("pll", "PLL") for name in ("PLL", "PLL_CORE")},
    "DCC": ("clock_buffer", "DCC"),
}
# Cologne Chip GateMate, yosys synth_gatemate cells and nextpnr-himbaechel-gatemate BELs. A CPE (programmable
# element) holds two LUT-tree halves (CPE_LT) and two flip-flops, so nextpnr's logic count is in halves; a RAM_HALF
# is one 20-Kbit half of a 40-Kbit block (yosys' CC_BRAM_40K takes two).
GATEMATE: dict[str, ClassUnit] = {
    **{name: ("logic", "LUT cell") for name in ("CC_LUT1", "CC_LUT2", "CC_LUT3", "CC_LUT4", "CC_L2T4", "CC_L2T5",
                                                "CC_MX2", "CC_MX4", "CC_MX8")},
    "CPE_LT": ("logic", "CPE_LT"),
    **{name: ("carry", name) for name in ("CC_ADDF", "CPE_ADDF", "CPE_ADDF2")},
    **{name: ("ff", "FF") for name in ("CC_DFF", "CC_DLT", "CPE_FF")},
    "CC_BRAM_20K": ("bram", "RAM_HALF"),
    "CC_BRAM_40K": ("bram", "RAM40K"),
    "RAM_HALF": ("bram", "RAM_HALF"),
    "CC_MULT": ("dsp", "CC_MULT"),  # a soft multiplier: yosys maps it into CPEs, nextpnr places no DSP
    **{name: ("io", "GPIO") for name in ("CC_IBUF", "CC_OBUF", "CC_IOBUF", "CC_TOBUF", "GPIO")},
    **{name: ("clock_buffer", "BUFG") for name in ("CC_BUFG", "GLBOUT")},
    **{name: ("pll", "PLL") for name in ("CC_PLL", "PLL")},
}

# GOWIN EDA's place-and-route report (Resource Usage Summary). "Logic" counts LUT4 sites (LUTs, ALUs and ROM16s
# together); a CLS is a slice of two of them.
GOWIN_EDA: dict[str, ClassUnit] = {
    "Logic": ("logic", "LUT4"),
    "LUT": ("logic", "LUT4"),
    "ALU": ("carry", "ALU"),
    "ROM16": ("logic", "ROM16"),
    "SSRAM(RAM16)": ("lutram", "RAM16"),
    "Register": ("ff", "FF+IO register"),
    "Logic Register as FF": ("ff", "FF"),
    "Logic Register as Latch": ("ff", "latch"),
    "I/O Register as FF": ("ff", "IO register"),
    "I/O Register as Latch": ("ff", "IO latch"),
    "CLS": ("logic", "CLS"),
    "I/O Port": ("io", "port"),
    "I/O Buf": ("io", "IOB"),
    "Input Buf": ("io", "IOB"),
    "Output Buf": ("io", "IOB"),
    "Inout Buf": ("io", "IOB"),
    "DSP": ("dsp", "DSP"),
    "DCS": ("clock_buffer", "DCS"),
    "DQCE": ("clock_buffer", "DQCE"),
    "CLKDIV": ("clock_buffer", "CLKDIV"),
    # the BSRAM row and, 1.9.9 on, its and the DSP row's primitives (each under the count it makes up), the IO
    # logic, the PLLs and the rest of the Clock Resource Usage Summary
    **{name: ("bram", "BSRAM") for name in GOWIN_BSRAM},
    **{name: ("dsp", name) for name in GOWIN_DSP + GOWIN_EDA_DSP},
    "IOLOGIC": ("other", "IO logic"),
    **{name: ("other", "IO logic") for name in GOWIN_IO_LOGIC + GOWIN_EDA_IO_LOGIC},
    **{name: ("pll", "PLL") for name in GOWIN_PLLS},
    "PRIMARY": ("clock_buffer", "PRIMARY"),
    "LW": ("clock_buffer", "LW"),
    "GCLK_PIN": ("io", "GCLK pin"),
    # GOWIN EDA 1.8's names: plurals, "CFU Logics" for the LUTs and ALUs together, DSP macros (two a DSP block)
    "CFU Logics": ("logic", "LUT4"),
    "LUTs": ("logic", "LUT4"),
    "ALUs": ("carry", "ALU"),
    "Registers": ("ff", "FF+IO register"),
    "Logic Registers": ("ff", "FF"),
    "I/O Registers": ("ff", "IO register"),
    "CLSs(used)": ("logic", "CLS"),
    "CLSs(ideal)": ("other", "CLS (ideal)"),
    "I/O Ports": ("io", "port"),
    "I/O Bufs": ("io", "IOB"),
    "Input Bufs": ("io", "IOB"),
    "Output Bufs": ("io", "IOB"),
    "Inout Bufs": ("io", "IOB"),
    "Iologics": ("other", "IO logic"),
    "BSRAMs": ("bram", "BSRAM"),
    "DSP macros": ("dsp", "DSP macro"),
    "PLLs": ("pll", "PLL"),
    "DLLs": ("other", "DLL"),
    "DCSs": ("clock_buffer", "DCS"),
    "DQCEs": ("clock_buffer", "DQCE"),
}

# iCE40 flip-flops come in a dozen flavours (SB_DFF, SB_DFFE, SB_DFFESR, ...), PLLs in five: one rule each.
OPEN_FLOW_PREFIXES: dict[str, ClassUnit] = {"SB_DFF": ("ff", "FF"), "SB_PLL40": ("pll", "PLL")}

# Lattice Diamond (ECP5) map and par reports, and Radiant (iCE40UP), which shares the layout.
DIAMOND: dict[str, ClassUnit] = {
    "Number of registers": ("ff", "PFU+PIO register"),  # Diamond counts the I/O cells' registers too
    "PFU registers": ("ff", "FF"),
    "PIO registers": ("ff", "PIO register"),
    "Number of slice registers": ("ff", "FF"),
    "Number of I/O registers": ("ff", "PIO register"),
    "Number of SLICEs": ("logic", "SLICE"),
    "SLICEs as Logic/ROM": ("logic", "SLICE"),
    "SLICEs as RAM": ("lutram", "SLICE"),
    "SLICEs as Carry": ("carry", "SLICE"),
    "Number of LUT4s": ("logic", "LUT4"),
    "Number used as logic LUTs": ("logic", "LUT4"),
    "Number of logic LUT4s": ("logic", "LUT4"),
    "Number used as distributed RAM": ("lutram", "LUT4"),
    "Number used as ripple logic": ("carry", "LUT4"),
    "Number of ripple logic": ("carry", "ripple slice"),  # Radiant: a slice of two LUT4s and their carry
    "Number of ripple logic (LUT4s)": ("carry", "LUT4"),
    "Number of inserted feedthru LUT4s": ("logic", "LUT4"),
    "Number of replicated LUT4s": ("logic", "LUT4"),
    "Number used as shift registers": ("logic", "LUT4"),
    "Number of PIO sites used": ("io", "PIO"),
    "Number of external PIOs": ("io", "PIO"),  # MachXO
    "Number of PFU registers": ("ff", "FF"),  # MachXO: no PIO registers
    "Total number of LUT4s": ("logic", "LUT4"),  # Diamond 1 and 2: the total after its breakdown
    "Number of IO sites used": ("io", "PIO"),
    "Number of block RAMs": ("bram", "DP16KD"),
    "Number of EBRs": ("bram", "RAM4K"),
    "Number of PLLs": ("pll", "PLL"),
    "Number of DCC": ("clock_buffer", "DCC"),
    "Number of DCCA": ("clock_buffer", "DCCA"),
    "EFB used": ("other", "EFB"),  # MachXO2/3's embedded function block (I2C, SPI, timer, flash): "Yes" is 1 of 1
    "Number of PIO sites used (JTAG)": ("io", "PIO"),  # "152 + 4(JTAG)": the JTAG pins, part of the total
    "Number of DSPs": ("dsp", "MAC16"),
    "MULT18X18D": ("dsp", "MULT18X18D"),
    "MULT9X9D": ("dsp", "MULT9X9D"),
    "ALU54B": ("dsp", "ALU54B"),
    "ALU24B": ("dsp", "ALU24B"),
    "PRADD18A": ("dsp", "PRADD18A"),
    "PRADD9A": ("dsp", "PRADD9A"),
    "Number of Used DSP MULT Sites": ("dsp", "MULT9 site"),
    "Number of Used DSP ALU Sites": ("dsp", "ALU site"),
    "Number of Used DSP PRADD Sites": ("dsp", "PRADD site"),
    # par "Device utilization summary"
    "SLICE": ("logic", "SLICE"),
    "SLICE (est.)": ("logic", "SLICE"),
    "LUT": ("logic", "LUT4"),
    "REG": ("ff", "FF"),
    "PIO (prelim)": ("io", "PIO site"),  # the die's pad sites; the "bonded" line under it is the package's
    "PIO": ("io", "PIO site"),
    "PIO (prelim) bonded": ("io", "PIO"),
    "PIO bonded": ("io", "PIO"),
    "EBR": ("bram", "DP16KD"),  # on ECP5; Radiant's iCE40 EBR is a RAM4K (see parsers.lattice)
    # iCE40 UltraPlus (Radiant): single-port RAM, DSP and the oscillators
    "Number of SRAMs": ("bram", "SPRAM"),
    "SRAM": ("bram", "SPRAM"),
    "Number of High Speed OSCs": ("other", "HFOSC"),
    "Number of Low Speed OSCs": ("other", "LFOSC"),
    "HFOSC": ("other", "HFOSC"),
    "LFOSC": ("other", "LFOSC"),
    "PLL": ("pll", "PLL"),
    "MULT18": ("dsp", "MULT18X18D"),
    "DSP": ("dsp", "MAC16"),
}

# Lattice iCEcube2's placer (iCE40): the Device Utilization Summary's totals, and the final statistics, which count
# the same blocks as the total named here (RAMs and ROMs are the BRAMs). A logic cell (LC) is a LUT4, a flip-flop
# and a carry; a PLB is eight of them.
ICECUBE2_SUMMARY: dict[str, ClassUnit] = {
    "LogicCells": ("logic", "LC"), "PLBs": ("logic", "PLB"), "BRAMs": ("bram", "RAM4K"),
    "IOs and GBIOs": ("io", "PIO"), "PLLs": ("pll", "PLL"), "I2Cs": ("other", "I2C"), "SPIs": ("other", "SPI"),
    "DSPs": ("dsp", "MAC16"), "SBIOODs": ("io", "SB_IO_OD"), "RGBADRVs": ("other", "RGBA_DRV"),
    "LEDDAIPs": ("other", "LEDDA_IP"), "LFOSCs": ("other", "LFOSC"), "HFOSCs": ("other", "HFOSC"),
    "SPRAMs": ("bram", "SPRAM"), "FILTER50NSs": ("other", "FILTER_50NS"),
}
ICECUBE2_TOTALLED_BY = {
    "Number of RAMs": "BRAMs", "Number of ROMs": "BRAMs", "Number of IOs": "IOs and GBIOs",
    "Number of GBIOs": "IOs and GBIOs", "Number of FILTER_50NSs": "FILTER50NSs",
    **{f"Number of {total}": total for total in ("PLLs", "I2Cs", "SPIs", "DSPs", "SBIOODs", "LEDDAIPs", "RGBADRVs",
                                               "LFOSCs", "HFOSCs", "SPRAMs")},
}
ICECUBE2: dict[str, ClassUnit] = {
    **ICECUBE2_SUMMARY,
    **{statistic: ICECUBE2_SUMMARY[total] for statistic, total in ICECUBE2_TOTALLED_BY.items()},
    "Number of LUTs": ("logic", "LUT4"),
    "Number of DFFs": ("ff", "FF"),
    "Number of DFFs packed to IO": ("ff", "PIO register"),
    "Number of Carrys": ("carry", "SB_CARRY"),
    "Number of GBs": ("clock_buffer", "GB"),
    "Number of WarmBoot": ("other", "WARMBOOT"),
}

# iCEcube2's flow report (<top>_sbt.rpt): its Logic Resource Utilization rows, by the names it prints; the
# packer's one count.
ICECUBE2_REPORT: dict[str, ClassUnit] = {
    **{name: ICECUBE2_SUMMARY[name] for name in ("SPIs", "I2Cs", "HFOSCs", "LFOSCs", "DSPs", "SPRAMs", "PLLs")},
    "Total Logic Cells": ("logic", "LC"), "used logic cells": ("logic", "LC"),
    "Combinational Logic Cells": ("logic", "LC"), "Sequential Logic Cells": ("logic", "LC"),
    "Logic Tiles": ("logic", "PLB"), "LUTs": ("logic", "LUT4"),
    "Logic Registers": ("ff", "FF"), "IO Registers": ("ff", "PIO register"), "Block RAMs": ("bram", "RAM4K"),
    "Warm Boots": ("other", "WARMBOOT"), "RGBA_DRVs": ("other", "RGBA_DRV"), "LEDDA_IPs": ("other", "LEDDA_IP"),
    "FILTER_50NSs": ("other", "FILTER_50NS"), "Pins": ("io", "PIO"), "Input Pins": ("io", "PIO"),
    "Output Pins": ("io", "PIO"), "InOut Pins": ("io", "PIO"), "Global Buffers": ("clock_buffer", "GB"),
}

# Synplify Pro for iCE40 (iCEcube2): its totals, and the RAM primitives of iCEcube2's library, each a RAM4K block
# in one of its aspect ratios (the other cells are the open flow's names).
SYNPLIFY_ICE40: dict[str, ClassUnit] = {
    "Block Rams": ("bram", "RAM4K"),
    "Register bits not including I/Os": ("ff", "FF"),
    "I/O Register bits": ("ff", "PIO register"),
    "Total  LUTs": ("logic", "LUT4"),
    **{f"SB_RAM{shape}{edges}": ("bram", "RAM4K") for shape in ("256x16", "512x8", "1024x4", "2048x2")
       for edges in ("", "NR", "NW", "NRNW")},
}

# Vivado report_utilization (7 series names; UltraScale's CLB names too).
VIVADO: dict[str, ClassUnit] = {
    "Slice LUTs": ("logic", "LUT6"),
    "CLB LUTs": ("logic", "LUT6"),
    "LUT as Logic": ("logic", "LUT6"),
    "LUT as Memory": ("lutram", "LUT6"),
    "LUT as Distributed RAM": ("lutram", "LUT6"),
    "LUT as Shift Register": ("lutram", "LUT6"),
    "Slice Registers": ("ff", "FF"),
    "CLB Registers": ("ff", "FF"),
    "Register as Flip Flop": ("ff", "FF"),
    "Register as Latch": ("ff", "latch"),
    "Block RAM Tile": ("bram", "RAMB36 tile"),
    "RAMB36/FIFO": ("bram", "RAMB36"),
    "RAMB18": ("bram", "RAMB18"),
    "DSPs": ("dsp", "DSP48E1"),  # the 7 series' slice; UltraScale's is the DSP48E2 (the reader says which)
    "Bonded IOB": ("io", "IOB"),
    "BUFGCTRL": ("clock_buffer", "BUFG"),
    "BUFG": ("clock_buffer", "BUFG"),
    "MMCME2_ADV": ("pll", "MMCM"),
    "PLLE2_ADV": ("pll", "PLL"),
    "F7 Muxes": ("logic", "MUXF7"),
    "F8 Muxes": ("logic", "MUXF8"),
    # The sites the placer filled (Slice Logic Distribution): a 7-series slice of 4 LUT6s, an UltraScale CLB of 8
    "Slice": ("logic", "SLICE"),
    "SLICEL": ("logic", "SLICE"),
    "SLICEM": ("logic", "SLICE"),
    "CLB": ("logic", "CLB"),
    "CLBL": ("logic", "CLB"),
    "CLBM": ("logic", "CLB"),
    # the same blocks again, by primitive, under the count they make up
    **{f"RAMB{size}E{series} only": ("bram", f"RAMB{size}") for size in (18, 36) for series in (1, 2)},
    **{f"DSP48E{series} only": ("dsp", f"DSP48E{series}") for series in (1, 2)},
    # UltraScale and UltraScale+: CLB names, the 8-bit carry, UltraRAM (a 288-Kbit block of its own) and clocking
    "F9 Muxes": ("logic", "MUXF9"),
    "CARRY4": ("carry", "CARRY4"),
    "CARRY8": ("carry", "CARRY8"),
    "URAM": ("bram", "URAM288"),
    "MMCM": ("pll", "MMCM"),
    "MMCME3_ADV": ("pll", "MMCM"),
    "MMCME4_ADV": ("pll", "MMCM"),
    "PLL": ("pll", "PLL"),
    "PLLE3_ADV": ("pll", "PLL"),
    "PLLE4_ADV": ("pll", "PLL"),
    "GLOBAL CLOCK BUFFERs": ("clock_buffer", "BUFG"),
    "BUFGCE": ("clock_buffer", "BUFG"),
    "BUFGCE_DIV": ("clock_buffer", "BUFG"),
    "BUFG_GT": ("clock_buffer", "BUFG_GT"),
    "BUFG_PS": ("clock_buffer", "BUFG_PS"),
}

# Xilinx ISE map reports (Spartan-6 names; Spartan-3's "4 input LUTs" and "Slice Flip Flops" too).
ISE: dict[str, ClassUnit] = {
    "Number of Slice Registers": ("ff", "FF"),
    "Number used as Flip Flops": ("ff", "FF"),
    "Number used as Latches": ("ff", "latch"),
    "Number of Slice Flip Flops": ("ff", "FF"),
    "Number of Slice LUTs": ("logic", "LUT6"),
    "Number used as logic": ("logic", "LUT6"),
    "Number used as Memory": ("lutram", "LUT6"),
    "Number of 4 input LUTs": ("logic", "LUT4"),
    "Number of occupied Slices": ("logic", "SLICE"),
    "Number of MUXCYs used": ("carry", "MUXCY"),
    "Number of LUT Flip Flop pairs used": ("logic", "LUT-FF pair"),
    "Number of bonded IOBs": ("io", "IOB"),
    "Number of RAMB16BWERs": ("bram", "RAMB16"),
    "Number of RAMB8BWERs": ("bram", "RAMB8"),
    "Number of RAMB16s": ("bram", "RAMB16"),
    "Number of BUFG/BUFGMUXs": ("clock_buffer", "BUFG"),
    "Number of BUFGMUXs": ("clock_buffer", "BUFG"),
    "Number of DCM/DCM_CLKGENs": ("pll", "DCM"),
    "Number of DCMs": ("pll", "DCM"),
    "Number of PLL_ADVs": ("pll", "PLL"),
    "Number of DSP48A1s": ("dsp", "DSP48A1"),
    "Number of MULT18X18SIOs": ("dsp", "MULT18X18"),
    "Number of Slices": ("logic", "SLICE"),
    "Number of Slice LUTS": ("logic", "LUT6"),  # PAR's spelling on Virtex-5
    "Number of Slice LUT-Flip Flop pairs": ("logic", "LUT-FF pair"),
    "Number of External IOBs": ("io", "IOB"),
    "Number of RAMB36E1/FIFO36E1s": ("bram", "RAMB36E1"),
    "Number of RAMB18E1/FIFO18E1s": ("bram", "RAMB18E1"),
    "Number of BlockRAM/FIFO": ("bram", "RAMB36"),  # Virtex-5's 36-kbit block
    "Number of RAMB36_EXPs": ("bram", "RAMB36"),
    "Number of BRAMs": ("bram", "RAMB16"),  # XST on Spartan-3
    "Number of DSP48E1s": ("dsp", "DSP48E1"),
    "Number of DSP48Es": ("dsp", "DSP48E"),
    "Number of BUFG/BUFGCTRLs": ("clock_buffer", "BUFG"),
    "Number of BUFG/BUFGCTRL/BUFHCEs": ("clock_buffer", "BUFG"),
    "Number of BUFGs": ("clock_buffer", "BUFG"),
    "Number of GCLKs": ("clock_buffer", "BUFG"),
    "Number of DCM_ADVs": ("pll", "DCM"),
    "Number of PLLE2_ADVs": ("pll", "PLL"),
    "Number of MMCME2_ADVs": ("pll", "MMCM"),
}

# Quartus fitter and flow summaries.
QUARTUS: dict[str, ClassUnit] = {
    "Total logic elements": ("logic", "LE"),
    "Total combinational functions": ("logic", "LE"),
    "Dedicated logic registers": ("ff", "FF"),
    "Logic utilization (in ALMs)": ("logic", "ALM"),
    "Total registers": ("ff", "FF"),
    "Total dedicated logic registers": ("ff", "FF"),  # Quartus Prime Pro
    "Total pins": ("io", "pin"),
    "Total memory bits": ("bram", "bit"),
    "Total block memory bits": ("bram", "bit"),
    "Total RAM Blocks": ("bram", "RAM block"),
    "M4Ks": ("bram", "M4K"),
    "M9Ks": ("bram", "M9K"),
    "M10K blocks": ("bram", "M10K"),
    "M20K blocks": ("bram", "M20K"),
    "M144Ks": ("bram", "M144K"),
    "Embedded Multiplier 9-bit elements": ("dsp", "9-bit multiplier"),
    "Total DSP Blocks": ("dsp", "DSP block"),
    "Total PLLs": ("pll", "PLL"),
    "UFM blocks": ("other", "UFM"),  # MAX 10's user flash
    "ADC blocks": ("other", "ADC"),  # MAX 10's analog-to-digital converters
}


def classify(native_name: str, table: dict[str, ClassUnit] = OPEN_FLOW) -> ClassUnit:
    """(class, unit) of a native resource name; unknown names are ``other`` in their own unit."""
    if native_name in table:
        return table[native_name]
    # iCE40 cell names mean the same in every report that prints them (yosys', Synplify's).
    for prefix, class_unit in OPEN_FLOW_PREFIXES.items():
        if native_name.startswith(prefix):
            return class_unit
    return ("other", native_name)


# Rated capacities per die, by (class, unit), from the vendors' family data sheets.
DIES: dict[str, dict[ClassUnit, int]] = {
    "LFE5U-25F": {("logic", "LUT4"): 24288, ("ff", "FF"): 24288, ("logic", "SLICE"): 12144,
                  ("carry", "CCU2C"): 12144, ("bram", "DP16KD"): 56, ("dsp", "MULT18X18D"): 28, ("pll", "PLL"): 2},
    "LFE5U-45F": {("logic", "LUT4"): 43848, ("ff", "FF"): 43848, ("logic", "SLICE"): 21924,
                  ("carry", "CCU2C"): 21924, ("bram", "DP16KD"): 108, ("dsp", "MULT18X18D"): 72, ("pll", "PLL"): 4},
    "LFE5U-85F": {("logic", "LUT4"): 83640, ("ff", "FF"): 83640, ("logic", "SLICE"): 41820,
                  ("carry", "CCU2C"): 41820, ("bram", "DP16KD"): 208, ("dsp", "MULT18X18D"): 156,
                  ("dsp", "ALU54B"): 78, ("pll", "PLL"): 4},
    "iCE40HX1K": {("logic", "LC"): 1280, ("logic", "LUT4"): 1280, ("ff", "FF"): 1280,
                  ("carry", "SB_CARRY"): 1280, ("bram", "RAM4K"): 16, ("pll", "PLL"): 1},
    "iCE40HX4K": {("logic", "LC"): 3520, ("logic", "LUT4"): 3520, ("ff", "FF"): 3520,
                  ("carry", "SB_CARRY"): 3520, ("bram", "RAM4K"): 20, ("pll", "PLL"): 2, ("clock_buffer", "GB"): 8},
    "iCE40HX8K": {("logic", "LC"): 7680, ("logic", "LUT4"): 7680, ("ff", "FF"): 7680,
                  ("carry", "SB_CARRY"): 7680, ("bram", "RAM4K"): 32, ("pll", "PLL"): 2, ("clock_buffer", "GB"): 8},
    # iCE40 LP/HX family data sheet: the LP8K has the HX8K's 7680 logic cells and 32 RAM4K; its PLLs depend on
    # the package (the CM81 has one), so no count is rated here.
    "iCE40LP8K": {("logic", "LC"): 7680, ("logic", "LUT4"): 7680, ("ff", "FF"): 7680,
                  ("carry", "SB_CARRY"): 7680, ("bram", "RAM4K"): 32},
    "iCE40UP5K": {("logic", "LC"): 5280, ("logic", "LUT4"): 5280, ("ff", "FF"): 5280,
                  ("bram", "RAM4K"): 30, ("bram", "SPRAM"): 4, ("dsp", "MAC16"): 8, ("pll", "PLL"): 1},
    "XC7A100T": {("logic", "LUT6"): 63400, ("ff", "FF"): 126800, ("bram", "RAMB36 tile"): 135,
                 ("bram", "RAMB18"): 270, ("dsp", "DSP48E1"): 240},
    "XC7Z010": {("logic", "LUT6"): 17600, ("ff", "FF"): 35200, ("bram", "RAMB36 tile"): 60,
                ("bram", "RAMB18"): 120, ("dsp", "DSP48E1"): 80},
    "XC7Z020": {("logic", "LUT6"): 53200, ("ff", "FF"): 106400, ("bram", "RAMB36 tile"): 140,
                ("bram", "RAMB18"): 280, ("dsp", "DSP48E1"): 220},
    # Gowin's GW2AR-18 and GW1NR-9 data sheets (with the boards' Sipeed data sheets): S-SRAM is LUT RAM bits.
    "GW2AR-18": {("logic", "LUT4"): 20736, ("ff", "FF"): 15552, ("carry", "ALU"): 15552, ("bram", "BSRAM"): 46,
                 ("bram", "bit"): 46 * 18432, ("lutram", "bit"): 41472, ("dsp", "MULT18X18"): 48, ("pll", "PLL"): 2},
    "GW1NR-9": {("logic", "LUT4"): 8640, ("ff", "FF"): 6480, ("carry", "ALU"): 6480, ("bram", "BSRAM"): 26,
                ("bram", "bit"): 26 * 18432, ("lutram", "bit"): 17280, ("dsp", "MULT18X18"): 20, ("pll", "PLL"): 2},
    # CrossLink-NX family data sheet (LIFCL-40): 84 EBR of 18 Kbit, 2 LRAM of 512 Kbit, 3 PLLs; its "logic cells"
    # are not LUT4 sites, so the LUT4 capacity is nextpnr's. GateMate CCGM1A1 data sheet: 32 blocks of 40 Kbit, each
    # two 20-Kbit halves, and 4 PLLs.
    "LIFCL-40": {("bram", "EBR"): 84, ("bram", "bit"): 84 * 18432, ("bram", "LRAM"): 2, ("pll", "PLL"): 3},
    "CCGM1A1": {("bram", "RAM_HALF"): 64, ("bram", "RAM40K"): 32, ("bram", "bit"): 32 * 40960, ("pll", "PLL"): 4},
    # MachXO2 family data sheet, table 1-1; an EBR is a 9-Kbit block (not the ECP5's 18-Kbit DP16KD).
    "LCMXO2-4000HC": {("logic", "LUT4"): 4320, ("ff", "FF"): 4320, ("logic", "SLICE"): 2160, ("bram", "EBR9K"): 10,
                      ("pll", "PLL"): 2},
    # Spartan-6 family overview (DS160): the LX9's 5720 LUT6, 11440 flip-flops, 32 RAMB16BWER, 16 DSP48A1.
    "XC6SLX9": {("logic", "LUT6"): 5720, ("ff", "FF"): 11440, ("logic", "SLICE"): 1430, ("bram", "RAMB16"): 32,
                ("dsp", "DSP48A1"): 16, ("pll", "PLL"): 2, ("pll", "DCM"): 4},
    "10CL025": {("logic", "LE"): 24624, ("ff", "FF"): 24624, ("bram", "bit"): 608256,
                ("dsp", "9-bit multiplier"): 132, ("pll", "PLL"): 4},
    "10CL080": {("logic", "LE"): 81264, ("ff", "FF"): 81264, ("bram", "bit"): 2810880, ("bram", "M9K"): 305,
                ("dsp", "9-bit multiplier"): 488, ("pll", "PLL"): 4},
}
# nextpnr's and Diamond's ECP5 package names -> the package letters of the part number.
ECP5_PACKAGES = {"CABGA256": "BG256", "CABGA381": "BG381", "CABGA554": "BG554", "CABGA756": "BG756",
                 "CSFBGA285": "MG285", "CSFBGA285C": "MG285"}
# Diamond's MachXO2 / MachXO3 package names -> the package letters of the part number (the families' ordering
# information: LCMXO2-4000HC-4BG256C is the caBGA256).
MACHXO_PACKAGES = {"CABGA256": "BG256", "CABGA332": "BG332", "CABGA324": "BG324", "CSBGA132": "MG132",
                   "CSFBGA121": "MG121", "TQFP100": "TG100", "TQFP144": "TG144", "QFN32": "SG32", "QFN48": "SG48",
                   "QFN72": "SG72", "FTBGA256": "FTG256", "FPBGA484": "FG484"}
LATTICE_PACKAGES = {**ECP5_PACKAGES, **MACHXO_PACKAGES}
# User I/O per (die, package).
PACKAGE_IO: dict[tuple[str, str], tuple[str, int]] = {
    ("LFE5U-85F", "BG381"): ("PIO", 205),
    ("LFE5U-45F", "BG381"): ("PIO", 203),
    ("LFE5U-25F", "BG381"): ("PIO", 197),
    ("iCE40HX4K", "TQ144"): ("PIO", 95),
    ("iCE40HX1K", "TQ144"): ("PIO", 95),
    ("iCE40UP5K", "SG48"): ("PIO", 39),
    ("XC7A100T", "CSG324"): ("IOB", 210),
    ("XC7Z020", "CLG400"): ("IOB", 125),
    ("10CL080", "F484"): ("pin", 289),
}

# The bits one block of each block-RAM unit holds, parity included (the families' data sheets: an ECP5 DP16KD,
# a Nexus EBR, a GOWIN BSRAM and a 7-series RAMB18 are 18 Kbit; a RAMB36 tile 36; GateMate's halves 20).
BLOCK_BITS: dict[str, int] = {"DP16KD": 18432, "EBR18K": 18432, "EBR9K": 9216, "EBR": 18432, "RAM4K": 4096,
                              "BSRAM": 18432, "RAM_HALF": 20480, "RAM40K": 40960, "RAMB18": 18432, "RAMB36": 36864,
                              "RAMB36 tile": 36864, "M9K": 9216, "M10K": 10240, "M20K": 20480}
# Each open-flow family's own units, as nextpnr places them: its logic cell and its block RAM.
FAMILY_UNITS: dict[str, dict[str, str]] = {
    "ECP5": {"logic": "LUT4", "bram": "DP16KD"}, "iCE40": {"logic": "LC", "bram": "RAM4K"},
    "Gowin": {"logic": "LUT4", "bram": "BSRAM"}, "Nexus": {"logic": "LUT4", "bram": "EBR"},
    "GateMate": {"logic": "CPE_LT", "bram": "RAM_HALF"}}

FAMILY_OF_DIE = [
    (re.compile(r"^LFE5U"), "ECP5"),
    (re.compile(r"^iCE40"), "iCE40"),
    (re.compile(r"^LCMXO2"), "MachXO2"),
    (re.compile(r"^LCMXO3"), "MachXO3"),
    (re.compile(r"^L[AC]MXO\d"), "MachXO"),
    (re.compile(r"^LFE2"), "ECP2"),
    (re.compile(r"^LFE3"), "ECP3"),
    (re.compile(r"^LFXP2"), "XP2"),
    (re.compile(r"^LIF-MD"), "CrossLink"),
    (re.compile(r"^XC7A"), "Artix-7"),
    (re.compile(r"^XC7Z"), "Zynq-7000"),
    (re.compile(r"^XC7K"), "Kintex-7"),
    (re.compile(r"^XC7V"), "Virtex-7"),
    (re.compile(r"^XC7S"), "Spartan-7"),
    (re.compile(r"^XCZU\d+DR$"), "Zynq UltraScale+ RFSoC"),
    (re.compile(r"^XCZU"), "Zynq UltraScale+"),
    (re.compile(r"^XCKU\d+P$"), "Kintex UltraScale+"),
    (re.compile(r"^XCKU"), "Kintex UltraScale"),
    (re.compile(r"^XCVU\d+P$"), "Virtex UltraScale+"),
    (re.compile(r"^XCVU"), "Virtex UltraScale"),
    (re.compile(r"^XCAU"), "Artix UltraScale+"),
    (re.compile(r"^10CL"), "Cyclone 10 LP"),
    (re.compile(r"^XC6S"), "Spartan-6"),
    (re.compile(r"^XC3S\d+E$"), "Spartan-3E"),
    (re.compile(r"^GW"), "Gowin"),
    (re.compile(r"^LIFCL"), "Nexus"),
    (re.compile(r"^CCGM"), "GateMate"),
]
PART_PATTERNS = [
    # LFE5U-85F-6BG381C, LFE5UM-45F-8BG381C, LFE5UM5G-85F-8BG381I: the M/5G variants share the die's fabric.
    re.compile(r"^(?P<die>LFE5U)(?:M5G|M)?(?P<size>-\d+F)(?:-\d?(?P<package>[A-Z]{2}\d+)[CI]?)?$", re.I),
    # LCMXO2-4000HC-4BG256C, LCMXO3LF-6900C-5BG256C: the die keeps its voltage letters (HC, HE, ZE, C, E)
    re.compile(r"^(?P<die>LCMXO(?:2|3LF|3L|3D)-\d+(?:HC|HE|ZE|C|E)?)(?:-\d?(?P<package>[A-Z]+\d+)[CI]?)?$", re.I),
    re.compile(r"^(?P<die>LCMXO(?:2|3LF|3L|3D)-\d+(?:HC|HE|ZE|C|E))(?P<package>[A-Z]+\d+)$", re.I),  # Diamond 1's map
    re.compile(r"^(?P<die>iCE40[A-Z]{2}\d+K)(?:-(?P<package>[A-Z]+\d+))?$", re.I),
    # Diamond's older families, as its map report prints die and package run together: LFE2-35EFPBGA484,
    # LFE3-35EAFPBGA484, LFXP2-17EPQFP208, LAMXO2280ETQFP100, LIF-MD6000CTFBGA80 (or with a speed: LFE2-35E-6FG484)
    re.compile(r"^(?P<die>LFE2M?-\d+S?E|LFE3-\d+EA?|LFXP2-\d+E|L[AC]MXO\d+[CE]|LIF-MD\d+)"
               r"(?:-\d)?(?P<package>[A-Z]+\d+)?[CI]?$", re.I),
    # xc7a100tcsg324-1; Vivado's timing summary drops the "xc" and puts a dash before the package: 7z020-clg484
    re.compile(r"^(?:XC)?(?P<die>7[AKVZS][XH]?\d+T?)-?(?P<package>[A-Z]+\d+)?(?:-\d\w*)?$", re.I),
    # UltraScale(+): xczu48dr-ffvg1517-2-e, xczu3egsbva484-1, xcvu9p-flga2104-2L-e, xcku040-ffva1156-2-e
    re.compile(r"^(?:XC)?(?P<die>(?:ZU\d+(?:CG|EG|EV|DR)|KU\d+P?|VU\d+P?|AU\d+P))-?(?P<package>[A-Z]+\d+)?"
               r"(?:-\d\w*)?(?:-[EI])?$", re.I),
    re.compile(r"^(?P<die>XC3S\d+E)(?P<package>[A-Z]+\d+)?(?:-\d\w*)?$", re.I),  # xc3s1200efg320-4
    re.compile(r"^(?P<die>XC6SLX\d+T?)(?P<package>[A-Z]+\d+)?(?:-\d\w*)?$", re.I),  # xc6slx9tqg144-3
    re.compile(r"^(?P<die>10CL\d{3})[YZ](?P<package>[EFMU]\d+)[CIA]\d+G?$", re.I),
    # GW2AR-LV18QN88C8/I7: die GW2AR-18 (the voltage letters and the grades are not the die's)
    re.compile(r"^(?P<die>GW\d[A-Z]+)-[A-Z]{2}(?P<gowin_size>\d+)(?P<package>[A-Z]+\d+)[A-Z]*\d(?:/I\d)?$", re.I),
    re.compile(r"^(?P<die>LIFCL-\d+)(?:-\d(?P<package>[A-Z]+\d+)[CI]?(?:ES)?)?$", re.I),  # LIFCL-40-9BG400C
    re.compile(r"^(?P<die>CCGM1A\d+)$", re.I),  # CCGM1A1: no package in the name nextpnr takes
]


def device_key(part: str | None) -> tuple[str | None, str | None]:
    """(die, package) of a part name as written by the tools and the taxonomy; (None, None) if unknown."""
    for pattern in PART_PATTERNS:
        match = pattern.match((part or "").strip())
        if match:
            groups = match.groupdict()
            die = groups["die"].upper() + (groups.get("size") or "").upper()
            die = "iCE40" + die[5:] if die.startswith("ICE40") else die
            die = "XC" + die if die.startswith(("7", "ZU", "KU", "VU", "AU")) else die
            die = f"{die}-{groups['gowin_size']}" if groups.get("gowin_size") else die
            package = (groups.get("package") or "").upper() or None
            return die, package
    return None, None


def rated_capacity(part: str | None, resource: str, unit: str) -> int | None:
    die, package = device_key(part)
    if die is None:
        return None
    if resource == "io" and package is not None:
        io_unit, count = PACKAGE_IO.get((die, package), (None, 0))
        return count if io_unit == unit else None
    return DIES.get(die, {}).get((resource, unit))


def same_part(first: str | None, second: str | None) -> bool:
    """Whether two part names are the same device, whatever their speed grade, package or temperature suffix:
    the same die and, for names with a dash, the same variant before it (LFE5U is not LFE5UM5G)."""
    if not first or not second or device_key(first)[0] != device_key(second)[0]:
        return False
    return "-" not in first or first.split("-")[0].upper() == second.split("-")[0].upper()


def family_of(part: str | None) -> str | None:
    die, _ = device_key(part)
    return next((family for pattern, family in FAMILY_OF_DIE if die and pattern.match(die)), None)


def capacity(
    part: str | None, resource: str, unit: str, used: float, tool_available: float | None, prefer: str = "tool"
) -> tuple[float | None, float | None, str | None, int | None]:
    """(available, percent, source, rated) for a count. ``prefer="tool"``: the capacity the report prints, the
    rated one only where it prints none; ``prefer="rated"``: the part's rated capacity first (a report that names
    no part, given the part it was built for: its count is of the die the tool modelled). ``rated`` is the part's
    rated capacity, so a caller can say when the two disagree."""
    rated = rated_capacity(part, resource, unit)
    order = [("tool", tool_available), ("rated", rated)]
    source, available = next(((name, value) for name, value in (order if prefer == "tool" else order[::-1])
                              if value is not None), (None, None))
    if available is None:
        return (None, None, None, rated)
    if available == 0:
        return (available, None, source, rated)
    return (available, round(100.0 * used / available, 2), source, rated)
