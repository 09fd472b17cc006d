# SPDX-License-Identifier: MIT
"""The flows robobench builds with, one record each (as edalize keeps its flows): the toolchain a result is filed
under, the program that must be on PATH, the nextpnr tool and bitstream of the open flows, how the part is read
from the target's options, and which report files hold the results. Every other module asks this one.

Open flows run on the PyPI tools (the adapter maps their names): trellis (ECP5), icestorm (iCE40), apicula (Gowin:
nextpnr-himbaechel-gowin and apycula's gowin_pack; its run stage programs the board, so builds stop before it),
oxide (Lattice Nexus, to the routed design) and gatemate (Cologne Chip GateMate, to the routed design) and
edalize's generic flow with yosys alone (synthesis-only targets). The same generic flow with yosys' Xilinx or Intel
synthesis gives the **synthesis estimates** for the paper's vendor parts, toolchains of their own (yosys-xc7,
yosys-intel) so no reader takes them for Vivado's or Quartus' numbers. (The Intel estimate's synthesis is
targets/c10lp/synth_estimate.tcl: yosys 0.70's synth_intel maps no block RAM for cyclone10lp, and for cycloneive,
the Cyclone 10 LP's fabric, its M9K techmap stops on the apps' frame buffers, so the M9K blocks are yosys' own
matches, counted unmapped.) Vendor flows run where their program is on
PATH: the vivado flow, and the diamond and quartus tools of edalize's older tool API.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

from edalize.flows.apicula import Apicula  # its BOARDS: edalize's own table of the Gowin boards' parts

from robobench.errors import RobobenchError
from robobench.taxonomy import ECP5_PACKAGES, family_of

OPEN_TOOLCHAIN = "yosys+nextpnr"
Options = Mapping[str, object]

# nextpnr-ecp5's device options: the LFE5U sizes, and the LFE5UM (SERDES) and LFE5UM5G (5G SERDES) ones
ECP5_SIZES = {f"--{variant}{size}k": (die, size) for variant, die in (("", "LFE5U"), ("um-", "LFE5UM"),
                                                                     ("um5g-", "LFE5UM5G"))
              for size in ("12", "25", "45", "85") if not (variant and size == "12")}
# nextpnr-ice40's devices and the package each gets without --package (nextpnr 0.11 says which, deprecated)
ICE40_DEFAULT_PACKAGE = {"--lp384": "qn32", "--lp1k": "tq144", "--lp4k": "tq144", "--lp8k": "ct256", "--hx1k": "tq144",
                         "--hx4k": "tq144", "--hx8k": "ct256", "--up5k": "sg48", "--u4k": "sg48"}
ICE40_DEVICES = tuple(ICE40_DEFAULT_PACKAGE)
ARCH_FAMILY = {"ecp5": "ECP5", "ice40": "iCE40"}  # synthesis-only targets name no part, only yosys' arch


def _nextpnr_options(options: Options) -> list[str]:
    return [str(o) for o in options.get("nextpnr_options", []) or []]  # type: ignore[union-attr]


def _option_value(words: Sequence[str], name: str) -> str | None:
    return words[list(words).index(name) + 1] if name in list(words)[:-1] else None


def ecp5_part(options: Options) -> str:
    """``LFE5U-85F-6BG381C`` from nextpnr-ecp5's size, package and speed options (nextpnr's default speed: 6, the
    5G parts' only one: 8)."""
    words = _nextpnr_options(options)
    sizes = [ECP5_SIZES[o] for o in words if o in ECP5_SIZES]
    package = _option_value(words, "--package")
    if len(sizes) != 1 or package not in ECP5_PACKAGES:
        raise RobobenchError(f"trellis nextpnr_options {words}: expected one of {', '.join(ECP5_SIZES)} and "
                             f"--package one of {', '.join(sorted(ECP5_PACKAGES))}")
    (die, size), = sizes
    speed = _option_value(words, "--speed") or ("8" if die == "LFE5UM5G" else "6")
    return f"{die}-{size}F-{speed}{ECP5_PACKAGES[package]}C"


def ice40_part(options: Options) -> str:
    """``iCE40HX4K-TQ144`` from nextpnr-ice40's device and package options (``--hx8k --package tq144:4k`` is the
    HX4K, the 8K die bonded to 4K, as ``--hx4k --package tq144``)."""
    words = _nextpnr_options(options)
    devices = [o for o in words if o in ICE40_DEVICES]
    if len(devices) != 1:
        raise RobobenchError(f"icestorm nextpnr_options {words}: expected one of {', '.join(ICE40_DEVICES)}")
    package, _, bonding = (_option_value(words, "--package") or ICE40_DEFAULT_PACKAGE[devices[0]]).partition(":")
    device = "HX4K" if bonding == "4k" else devices[0][2:].upper()  # the HX4K is the 8K die, bonded to 4K
    return f"iCE40{device}-{package.upper()}"


def gowin_part(options: Options) -> str:
    """``GW2AR-LV18QN88C8/I7`` from the apicula flow's device option, or from the board edalize knows."""
    device = options.get("device") or Apicula.BOARDS.get(str(options.get("board")), {}).get("device")
    if not device:
        raise RobobenchError(f"apicula flow_options {dict(options)}: expected a device, or a board of "
                             f"{sorted(Apicula.BOARDS)}")
    return str(device)


def _vendor_option(name: str) -> Callable[[Options], str | None]:
    return lambda options: str(options[name]) if options.get(name) else None


@dataclass(frozen=True)
class Flow:
    name: str                    # robobench's name for it: the results' flow column
    toolchain: str               # the results' toolchain column
    part: Callable[[Options], str | None]  # the full part name from the target's options
    program: str | None = None   # what must be on PATH; None: the PyPI tools, always here
    nextpnr: str | None = None   # the nextpnr of an open flow: its --report JSON is read
    bitstream: str | None = None  # the suffix of the file it leaves
    report_tools: tuple[str, ...] = ()  # the `tool` its reports' records name
    tool: str | None = None      # edalize's generic flow: only with this tool
    edalize: str = ""            # edalize's flow, or the legacy tool (diamond, quartus); default: the name
    arches: tuple[str, ...] = ()  # edalize's generic flow with yosys: only for these synthesis arches
    label: str = ""              # how a table names its numbers, where the toolchain's name is not enough
    programs: bool = False       # its run stage programs a board (openFPGALoader): a build stops before it
    tool_api: bool = False       # edalize's older tool API: fusesoc names its work root <target>-<tool>
    stages: tuple[str, ...] = ("yosys",)  # the launcher's stages a finished build ran, each exiting 0 (open flows)

    @property
    def edalize_name(self) -> str:
        return self.edalize or self.name

    @property
    def is_open(self) -> bool:
        return self.program is None

    @property
    def reads_vendor_reports(self) -> bool:
        """Its results are the vendor's own report files (found by name, read by robobench.parsers.detect)."""
        return not self.is_open


FLOWS = (
    Flow("trellis", OPEN_TOOLCHAIN, ecp5_part, nextpnr="nextpnr-ecp5", bitstream=".bit",
         report_tools=("yosys", "nextpnr-ecp5", "ecppack"), stages=("yosys", "nextpnr-ecp5", "ecppack")),
    Flow("icestorm", OPEN_TOOLCHAIN, ice40_part, nextpnr="nextpnr-ice40", bitstream=".bin",
         report_tools=("yosys", "nextpnr-ice40", "icepack", "icetime"), stages=("yosys", "nextpnr-ice40", "icepack")),
    Flow("apicula", OPEN_TOOLCHAIN, gowin_part, nextpnr="nextpnr-himbaechel-gowin", bitstream=".fs",
         report_tools=("yosys", "nextpnr-himbaechel-gowin", "gowin_pack"), programs=True,
         stages=("yosys", "nextpnr-himbaechel", "gowin_pack")),
    # Lattice Nexus through edalize's oxide tool (nextpnr-nexus, then prjoxide). GateMate through edalize's generic
    # yosys flow, placed, routed and packed by post-build hooks (targets/gatemate): edalize's own gatemate tool runs
    # the vendor's p_r.
    Flow("oxide", OPEN_TOOLCHAIN, _vendor_option("device"), nextpnr="nextpnr-nexus", bitstream=".bit",
         report_tools=("yosys", "nextpnr-nexus", "prjoxide"), tool_api=True,
         stages=("yosys", "nextpnr-nexus", "prjoxide")),
    Flow("gatemate", OPEN_TOOLCHAIN, _vendor_option("device"), nextpnr="nextpnr-himbaechel-gatemate", bitstream=".bit",
         report_tools=("yosys", "nextpnr-himbaechel-gatemate", "gmpack"), tool="yosys", edalize="generic",
         arches=("gatemate",), stages=("yosys", "nextpnr-himbaechel", "gmpack")),
    Flow("yosys", OPEN_TOOLCHAIN, lambda options: None, report_tools=("yosys",), tool="yosys", edalize="generic",
         arches=("ecp5", "ice40")),
    Flow("yosys-xc7", "yosys-xc7", _vendor_option("part"), report_tools=("yosys",), tool="yosys", edalize="generic",
         arches=("xilinx",), label="yosys-xc7 estimate (yosys synth_xilinx -family xc7, not Vivado)"),
    Flow("yosys-intel", "yosys-intel", _vendor_option("part"), report_tools=("yosys",), tool="yosys",
         edalize="generic", arches=("intel",),
         label="yosys-intel estimate (yosys synth_intel, M9K blocks by yosys' rules, not Quartus)"),
    # A vendor flow's stages are its own tools' (checked by the reports they leave, not by name).
    Flow("vivado", "vivado", _vendor_option("part"), program="vivado", report_tools=("vivado",), stages=()),
    Flow("diamond", "diamond", _vendor_option("part"), program="diamondc", report_tools=("diamond",), tool_api=True,
         stages=()),
    Flow("quartus", "quartus", _vendor_option("device"), program="quartus_sh", report_tools=("quartus",),
         tool_api=True, stages=()),
)
BY_NAME = {flow.name: flow for flow in FLOWS}
OPEN_NEXTPNR = tuple(flow.nextpnr for flow in FLOWS if flow.nextpnr)  # each is the PyPI wheel yowasp-<name>


def flow_of(name: str | None, options: Options | None = None) -> Flow | None:
    """The flow of a target with edalize flow (or legacy tool) ``name`` and these options, or None if robobench
    does not build it (lint, sim, other tools)."""
    options = options or {}
    return next((flow for flow in FLOWS if flow.edalize_name == name
                 and (not flow.tool or options.get("tool") == flow.tool)
                 and (not flow.arches or options.get("arch") in flow.arches)), None)


def named(name: str) -> Flow:
    """The flow of this name (one a build spec or the matrix already resolved)."""
    return BY_NAME[name]


def toolchain_of(flow: str | None) -> str:
    """The toolchain column for a flow name."""
    return BY_NAME[flow].toolchain if flow in BY_NAME else OPEN_TOOLCHAIN


def toolchain_of_tool(tool: str) -> str:
    """The toolchain a report's tool belongs to: a vendor's, or the open flow for yosys, nextpnr and icetime.
    Radiant has no flow here; its reports are filed under its own name."""
    if tool.startswith("nextpnr") or tool in ("yosys", "icetime"):
        return OPEN_TOOLCHAIN
    return next((flow.toolchain for flow in FLOWS if tool in flow.report_tools), tool)


def family_of_build(part: str | None, options: Options) -> str | None:
    """The device family of a build: its part's, or for a synthesis-only target its yosys arch's."""
    return family_of(part) or ARCH_FAMILY.get(str(options.get("arch")))


def vendor_programs() -> dict[str, str]:
    """flow -> the program a vendor flow needs on PATH."""
    return {flow.name: flow.program for flow in FLOWS if flow.program}
