# SPDX-License-Identifier: MIT
"""nextpnr (ECP5, iCE40, Gowin, Nexus, GateMate): the ``--report`` JSON and the log.

The log prints "Device utilisation" (tab-indented ``BEL: used/ available percent%`` lines) and
"Max frequency for clock" after placement and again after routing: the last of each is final. The final line's
prefix says how the clock fared, not whether it is a figure: ``Info:`` when met, ``Warning:`` when failed under
``--timing-allow-fail``, ``ERROR:`` when failed otherwise (nextpnr's timing log, 0.1 to 0.11).
GateMate's log prints its one utilisation before the CPEs are repacked after placement (its LUT-tree, adder and
bridge counts change): it is read with a note, and the report JSON holds the final counts.
A log without nextpnr's closing "Program finished normally." is read when it was cut after its last figure
(its utilisation, and Fmax lines after "Routing complete."), or when nextpnr stopped on an error and closed it
with its "N warnings, M errors" count (a placement that ran out of BELs: the utilisation block is whole, its
Fmax lines are the placer's estimates and dropped), each with a note that says so; else it is a cut run,
refused.
"""

from __future__ import annotations

import re

from robobench.errors import ParseError
from robobench.parsers.common import (
    Reader,
    RecordMaker,
    json_top,
    json_with,
    load_json,
    note,
    report_lines,
    require_complete,
)
from robobench.records import Record
from robobench.taxonomy import CONSTANT_DRIVERS, GATEMATE, GOWIN, NEXUS, OPEN_FLOW

# nextpnr names a clock by its global net: "$glbnet$clk$TRELLIS_IO_IN", "clk$SB_IO_IN_$glb_clk", or by the
# input buffer yosys put on its pin, "$iopadmap$clk_a" (GateMate).
CLOCK_NET = re.compile(r"^(?:\$glbnet\$)?(?:\$iopadmap\$)?(?P<name>.+?)"
                       r"(?:\$TRELLIS_IO_IN|\$SB_IO_IN(?:_\$glb_clk)?|\$glb_clk)?$")
UTILISATION = re.compile(r"^Info: Device utilisation:\s*$")
BEL_LINE = re.compile(r"^Info:\s+(\S+):\s+(\d+)/\s*(\d+)\s+\d+%\s*$")
FMAX_LINE = re.compile(r"^(?:Info|Warning|ERROR): Max frequency for clock\s+'(?P<net>[^']+)': "
                       r"(?P<fmax>\d+(?:\.\d+)?) MHz"
                       r" \((?P<verdict>PASS|FAIL) at (?P<constraint>\d+(?:\.\d+)?) MHz\)\s*$")
FINISHED = "Info: Program finished normally."
STOPPED = re.compile(r"^\d+ warnings?, [1-9]\d* errors?$")  # nextpnr's closing count after it stopped on an error
REPACKED = "Info: Repacking CPEs.."  # GateMate, after placement: its CPE counts change
ROUTED = "Info: Routing complete."
VERSION_IN_CREATOR = re.compile(r"\(Version nextpnr-(\S+?)\)")
NEXTPNR_FAMILY = {"TRELLIS_": "ECP5", "ICESTORM_": "iCE40", "SB_": "iCE40", "MUX2_LUT": "Gowin", "OXIDE_": "Nexus",
                  "CPE_": "GateMate"}
BEL_TABLES = {"Gowin": GOWIN, "Nexus": NEXUS, "GateMate": GATEMATE}  # else the ECP5 and iCE40 names


def clock_name(net: str) -> str:
    """The design's clock name from nextpnr's global net name."""
    match = CLOCK_NET.match(net.strip())
    return match.group("name") if match else net.strip()


def family_from_bels(bels: list[str]) -> str | None:
    return next((family for prefix, family in NEXTPNR_FAMILY.items() if any(b.startswith(prefix) for b in bels)),
                None)


# Gowin's constant drivers (one of each) and himbaechel-gowin's placeholder cells (DUMMY_CELL, 0 available): nextpnr's
# bookkeeping, not resources of the device.
NOT_RESOURCES = CONSTANT_DRIVERS | {"DUMMY_CELL"}


def _utilisation_records(maker: RecordMaker, bels: list[tuple[str, int, int]]) -> list[Record]:
    records = []
    for bel, used, tool_available in sorted(bels):
        if bel in NOT_RESOURCES:
            continue
        record = maker.count(bel, used, tool_available)
        if record.resource == "other" and used == 0:
            continue  # the die's unused specialities (SERDES, DTR, ...) say nothing about the design
        records.append(record)
    return records


def parse_report_json(
    text: str, path: str, tool: str = "nextpnr", tool_version: str | None = None, device: str | None = None
) -> list[Record]:
    report = load_json(text, path, "nextpnr report JSON")
    if not isinstance(report, dict) or not isinstance(report.get("utilization"), dict):
        raise ParseError(path, 1, 'a nextpnr report with "utilization"', "other JSON")
    bels = []
    for bel, counts in report["utilization"].items():
        try:
            bels.append((str(bel), int(counts["used"]), int(counts["available"])))
        except (KeyError, TypeError, ValueError):
            raise ParseError(path, 1, f'"used" and "available" counts for {bel}', repr(counts)[:40]) from None
    family = family_from_bels([b[0] for b in bels])
    maker = RecordMaker(path, tool, tool_version, device, BEL_TABLES.get(family or "", OPEN_FLOW), family=family,
                        part_given=True)
    records = _utilisation_records(maker, bels)
    fmax = report.get("fmax", {})
    if not isinstance(fmax, dict):
        raise ParseError(path, 1, 'an "fmax" object', repr(fmax)[:40])
    for net, timing in sorted(fmax.items()):
        try:
            achieved, constraint = float(timing["achieved"]), float(timing["constraint"])
        except (KeyError, TypeError, ValueError):
            raise ParseError(path, 1, f'"achieved" and "constraint" for clock {net}', repr(timing)[:40]) from None
        records.append(maker.fmax(net, clock_name(net), achieved, constraint, achieved >= constraint))
    return records


SLICE_BEL = re.compile(r"^X(\d+)/Y(\d+)/SLICE([A-D])\.")
SLICE_CELLS = ("TRELLIS_COMB", "TRELLIS_FF", "TRELLIS_RAMW")  # what a SLICE site holds: LUT4s, FFs, RAM write


def load_routed_netlist(text: str, path: str) -> tuple[dict, dict]:
    """nextpnr's routed netlist (``--write``) and its one top module."""
    netlist = load_json(text, path, "nextpnr routed netlist JSON")
    modules = netlist.get("modules") if isinstance(netlist, dict) else None
    if not isinstance(modules, dict) or len(modules) != 1:
        raise ParseError(path, 1, "a routed netlist of one top module", "other JSON")
    top = next(iter(modules.values()))
    return netlist, top if isinstance(top, dict) else {}


# nextpnr-ice40 names a global buffer "$gbuf_<signal>"; a PLL's global output reaches it by dedicated wiring, which
# the netlist does not show ("$gbuf_robot.clocks.pll_pllout_a": the PLL robot.clocks.pll's output A).
GLOBAL_BUFFER_PREFIX = "$gbuf_"


def clock_sources(top: dict, nets: list[str], hops: int = 32) -> dict[str, str]:
    """net -> where the clock comes from, named so that an edit of the design leaves the name alone: the top-level
    port it is buffered from (through the one-signal cells the flows insert: IO buffers, global buffers), else the
    output of the cell that makes it, "<cell>.<port>" (a PLL: "clocks.pll.CLKOP"; on iCE40 the PLL output's global
    buffer, "robot.clocks.pll_pllout_a"). nextpnr names a clock after one of the many names its net has in the
    design ("camera[0].line.buffer.rd_clk", "u.pwm.clk"); which one it picks changes with the RTL, and a gate
    cannot compare an Fmax across a rename. ``hops`` only bounds the walk: a GateMate clock on the CP lines passes
    one CPE_CPLINES cell a tile (three in the one-camera follower, beside GPIO, IOSEL, a CPE, a RAMO and GLBOUT)."""
    ports = {}  # bit -> the port's name, with its bit index for a bus ("cam_pclk[1]")
    for name, port in top.get("ports", {}).items():
        bits = port.get("bits", []) if port.get("direction") in ("input", "inout") else []
        for index, bit in enumerate(bits, start=int(port.get("offset", 0))):
            ports[bit] = f"{name}[{index}]" if len(bits) > 1 else name
    cells = top.get("cells", {})
    drivers: dict[object, tuple[str, str]] = {}  # output bit -> (cell, port): inputs are looked at on the walk only
    for name, cell in cells.items():
        directions = cell.get("port_directions", {})
        for port, bits in cell.get("connections", {}).items():
            if len(bits) == 1 and directions.get(port) == "output":
                drivers[bits[0]] = (name, port)

    def followed(cell: dict, port: str) -> list[object]:
        """The signals an output follows: the cell's input bits (constants are strings: "0", "1", "x"), or, for a
        cell that passes several clocks side by side (GateMate's GLBOUT: GLB1 from USR_GLB1), the one input named
        after the output."""
        directions = cell.get("port_directions", {})
        inputs = {name: [bit for bit in bits if isinstance(bit, int)]
                  for name, bits in cell.get("connections", {}).items() if directions.get(name) in ("input", "inout")}
        named = [signal for name, signal in inputs.items() if name.endswith(f"_{port}") and signal]
        return named[0] if len(named) == 1 else [bit for bits in inputs.values() for bit in bits]

    found = {}
    for net in nets:
        bits = top.get("netnames", {}).get(net, {}).get("bits", [])
        bit = bits[0] if len(bits) == 1 else None
        for _ in range(hops):
            if bit in ports:
                found[net] = ports[bit]
                break
            if bit not in drivers:
                break
            cell, port = drivers[bit]
            signals = followed(cells[cell], port)
            if not signals and cell.startswith(GLOBAL_BUFFER_PREFIX):  # fed by dedicated wiring, named after it
                found[net] = cell.removeprefix(GLOBAL_BUFFER_PREFIX)
                break
            if len(signals) != 1:
                found[net] = f"{cell}.{port}"
                break
            bit = signals[0]
    return found


def parse_routed_netlist(text: str, path: str, tool: str = "nextpnr-ecp5", tool_version: str | None = None,
                         device: str | None = None) -> list[Record]:
    """Packed ECP5 slices from nextpnr's routed netlist (``--write``): the distinct SLICE sites that hold at
    least one placed LUT4 (TRELLIS_COMB), flip-flop or RAM write port, the way Diamond counts "Number of SLICEs".
    ceil(LUT4 / 2) is only the bound a perfect packing would reach; this is what the placer did."""
    return packed_slices(*load_routed_netlist(text, path), path, tool, tool_version, device)


def packed_slices(netlist: dict, top: dict, path: str, tool: str = "nextpnr-ecp5", tool_version: str | None = None,
                  device: str | None = None) -> list[Record]:
    """parse_routed_netlist's count, from a netlist already loaded (load_routed_netlist)."""
    cells = top.get("cells", {})
    if not any(isinstance(cell, dict) and str(cell.get("type", "")).startswith("TRELLIS_") for cell in cells.values()):
        return []  # another family's netlist (Gowin's, read for its clock ports): no SLICE sites to count
    sites = set()
    for name, cell in cells.items():
        if not isinstance(cell, dict) or cell.get("type") not in SLICE_CELLS:
            continue
        bel = str(cell.get("attributes", {}).get("NEXTPNR_BEL", ""))
        site = SLICE_BEL.match(bel)
        if site is None:
            raise ParseError(path, 1, f"a placed SLICE bel for cell {name[:40]}", repr(bel[:40]))
        sites.add(site.groups())
    version = VERSION_IN_CREATOR.search(str(netlist.get("creator", "")))
    maker = RecordMaker(path, tool, tool_version or (version.group(1) if version else None), device, OPEN_FLOW,
                        family="ECP5", part_given=True)
    return [maker.count("SLICE", len(sites))]


NO_BELS_LEFT = re.compile(r"^ERROR: Unable to place cell '[^']*', no BELs remaining to implement cell type '(\S+)'")


def does_not_fit(text: str) -> str | None:
    """"needs 57 of 46 BSRAM": what a place and route that ran out of a resource needed, from the last utilisation
    block of its log (every BEL type over 100 %), when the log ends in nextpnr's error that no BEL is left; None
    for a log that failed otherwise or did not fail."""
    lines = report_lines(text)
    if not any(NO_BELS_LEFT.match(line) for line in lines):
        return None
    starts = [i for i, line in enumerate(lines) if UTILISATION.match(line)]
    over = []
    for line in lines[starts[-1] + 1:] if starts else []:
        match = BEL_LINE.match(line)
        if not match:
            break
        bel, used, available = match.group(1), int(match.group(2)), int(match.group(3))
        if used > available:
            over.append(f"{used} of {available} {bel}")
    return f"needs {', '.join(over)}" if over else None


def parse_log(text: str, path: str, tool: str = "nextpnr", tool_version: str | None = None,
              device: str | None = None) -> list[Record]:
    require_complete(text, path)
    lines = report_lines(text)
    finished = any(line.strip() == FINISHED for line in lines[-5:])
    routed = max((i for i, line in enumerate(lines) if line.strip() == ROUTED), default=None)
    fmax_lines = [(i, match) for i, match in ((i, FMAX_LINE.match(line)) for i, line in enumerate(lines)) if match]
    error = next((i for i, line in enumerate(lines) if line.startswith("ERROR: ")), None)
    stopped = not finished and error is not None and bool(STOPPED.match(lines[-1].strip()))
    if not finished and not stopped and (routed is None or not any(i > routed for i, _ in fmax_lines)):
        raise ParseError(path, len(lines), f"nextpnr's closing {FINISHED!r}", "end of file")
    starts = [i for i, line in enumerate(lines) if UTILISATION.match(line)]
    if not starts:
        raise ParseError(path, 1, "an 'Info: Device utilisation:' block", "none")
    bels = []
    for line in lines[starts[-1] + 1:]:
        match = BEL_LINE.match(line)
        if not match:
            break
        bels.append((match.group(1), int(match.group(2)), int(match.group(3))))
    if not bels:
        raise ParseError(path, starts[-1] + 2, "'BEL: used/ available' lines", repr(lines[starts[-1] + 1][:40]))
    if stopped:
        note(path, error + 1, f"the run stopped on {lines[error][7:60]!r}: its utilisation is read, no Fmax")
        fmax_lines = []
    elif not finished:
        note(path, len(lines), f"cut after its last figure (no {FINISHED!r}): read to the Fmax after routing")
        fmax_lines = [(i, match) for i, match in fmax_lines if i > routed]
    family = family_from_bels([b[0] for b in bels])
    repacked = next((i for i, line in enumerate(lines) if line.strip() == REPACKED and i > starts[-1]), None)
    if repacked is not None:
        note(path, starts[-1] + 1, f"utilisation before the CPE repacking at line {repacked + 1}, the only one the "
                                   "log prints: the --report JSON has the final counts")
    maker = RecordMaker(path, tool, tool_version, device, BEL_TABLES.get(family or "", OPEN_FLOW), family=family,
                        part_given=True)
    records = _utilisation_records(maker, bels)
    final = {match.group("net"): match for _, match in fmax_lines}  # after routing overwrites after placement
    for net, match in sorted(final.items()):
        records.append(maker.fmax(net, clock_name(net), float(match.group("fmax")),
                                  float(match.group("constraint")), match.group("verdict") == "PASS"))
    return records


# nextpnr writes its report's keys sorted: a long "critical_paths" can push "utilization" past the head.
READERS = (
    Reader("nextpnr report JSON", lambda n, h: json_with("utilization")(n, h) or h.startswith('{"critical_paths"'),
           parse_report_json, ("report.json",)),
    Reader("nextpnr routed netlist", lambda n, h: json_with("modules")(n, h)
           and '"creator": "Next Generation Place and Route' in h, parse_routed_netlist, ("routed.json",), json_top),
    Reader("nextpnr log", lambda n, h: h.startswith("Info: ") or "\nInfo: Logic utilisation before packing" in h,
           parse_log, (".log",)),
)
