"""The build matrix, read from the .core files through fusesoc's API: every target with an open build flow
(trellis, icestorm, or yosys alone through edalize's generic flow), and every vendor target (the vivado flow, or
the diamond and quartus tools). No second, hand-kept list."""

from __future__ import annotations

from dataclasses import dataclass

from robobench.cores import fusesoc_session, target_flow

OPEN_FLOWS = ("trellis", "icestorm")
VENDOR_PROGRAMS = {"vivado": "vivado", "diamond": "diamondc", "quartus": "quartus_sh"}  # what must be on PATH


@dataclass(frozen=True)
class MatrixEntry:
    core: str     # VLNV without the version: fpga-robotics:vision:color_detect
    target: str
    flow: str
    description: str


def _builds_with_open_tools(flow: str | None, options: dict) -> bool:
    return flow in OPEN_FLOWS or (flow == "generic" and options.get("tool") == "yosys")


def _targets(cores: list[str] | None, targets: list[str] | None):
    """(core name, target, flow or legacy tool, flow options, target data) of every core target the filters keep."""
    for vlnv, core in sorted(fusesoc_session().get_cores().items(), key=lambda item: str(item[0])):
        name = ":".join(str(vlnv).split(":")[:3])
        if cores and name not in cores and name.split(":")[-1] not in cores:
            continue
        for target, data in core.get_data({}).targets.items():
            if targets and target not in targets:
                continue
            flags = {"target": target, "is_toplevel": True}
            yield name, target, target_flow(core, target), dict(core.get_flow_options(flags)), data


def open_flow_matrix(cores: list[str] | None = None, targets: list[str] | None = None) -> list[MatrixEntry]:
    return [MatrixEntry(name, target, flow, data.description or "")
            for name, target, flow, options, data in _targets(cores, targets) if _builds_with_open_tools(flow, options)]


def vendor_matrix(cores: list[str] | None = None, targets: list[str] | None = None) -> list[MatrixEntry]:
    """Targets built by a vendor tool; flow is the tool's name (a key of VENDOR_PROGRAMS)."""
    return [MatrixEntry(name, target, flow, data.description or "")
            for name, target, flow, _, data in _targets(cores, targets) if flow in VENDOR_PROGRAMS]
