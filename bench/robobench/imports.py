# SPDX-License-Identifier: MIT
"""`robobench import`: which design, toolchain and target a set of reports is recorded under, checked against
the build matrix and the reports themselves, and where the records will show.

The toolchain comes from the reports' own tool unless given (and must agree with it); the target, unless given,
is the design's one target built with that toolchain, or among several the one whose part is the reports'.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import pandas as pd

from robobench import matrix
from robobench.cores import get_core, target_flags
from robobench.errors import RobobenchError
from robobench.flows import toolchain_of_tool
from robobench.records import Record
from robobench.results import records_table
from robobench.tables import APPS, TABLES
from robobench.taxonomy import device_key


@dataclass
class ImportPlan:
    records: list[Record]
    design: str
    toolchain: str
    target: str | None
    notes: list[str] = field(default_factory=list)
    forced: str | None = None  # what the reports say that the matrix does not, recorded anyway (--force)

    @property
    def where(self) -> str:
        """Where the imported records appear."""
        for spec in TABLES:
            boards = spec.targets()
            if spec.toolchain == self.toolchain and self.target in boards and self.design in APPS:
                return (f"They fill Table {spec.number}'s {self.design} column ({boards[self.target]}): "
                        f"`robobench tables` or `robobench report` renders it.")
        return (f"They are in the store but in no paper table: Tables 1 to 4 show {', '.join(APPS)} on "
                + ", ".join(f"{t} ({s.toolchain})" for s in TABLES for t in s.targets()) + " (or the columns a "
                "--columns file maps).")

    def rows(self, shared: dict[str, object]) -> pd.DataFrame:
        return records_table(self.records, self.design, self.target, self.toolchain, {**shared, "forced": self.forced})


def plan(records: list[Record], design: str, toolchain: str | None, target: str | None,
         tops: dict[str, str] | None = None, force: bool = False) -> ImportPlan:
    """Where the reports go: the design, its toolchain and target. What the reports say of themselves is checked
    against the matrix: their tool against the target's toolchain, their part against its part, the top-level
    module they name (``tops``: report -> module) against its toplevel. A mismatch is refused with both sides named,
    unless ``force``: the rows are then recorded with the mismatch in their ``forced`` column, which every table
    that shows them marks."""
    entries = matrix.matrix()
    designs = sorted({e.design for e in entries})
    if design not in designs:
        raise RobobenchError(f"--design {design}: not a design of the matrix; one of {', '.join(designs)}")
    tools = sorted({r.tool for r in records})
    said = sorted({toolchain_of_tool(tool) for tool in tools})
    if len(said) > 1:
        raise RobobenchError(f"the reports come from {', '.join(tools)}: toolchains {', '.join(said)}; import "
                             f"each toolchain's reports on their own")
    if not said:
        raise RobobenchError("the reports hold no records: nothing to import")
    if toolchain is not None and toolchain != said[0]:
        raise RobobenchError(f"--toolchain {toolchain}: the reports are {', '.join(tools)}'s, the {said[0]} "
                             f"toolchain")
    toolchain = said[0]
    ours = [e for e in entries if e.design == design]
    parts = sorted({r.device for r in records if r.device})
    notes: list[str] = []
    mismatches: list[str] = []
    if target is not None:
        chosen = next((e for e in ours if e.target == target), None)
        if chosen is None:
            raise RobobenchError(f"--target {target}: {design} has no such target; its targets are "
                                 f"{', '.join(sorted(e.target for e in ours))}")
        if chosen.toolchain != toolchain:
            mismatches.append(f"--target {target} builds {design} with {chosen.toolchain}, and these are "
                              f"{toolchain} reports ({', '.join(tools)})")
    else:
        candidates = [e for e in ours if e.toolchain == toolchain]
        if len(candidates) > 1:
            dies = {device_key(p)[0] for p in parts}
            candidates = [e for e in candidates if device_key(e.part)[0] in dies] or candidates
        paper = {source.target for spec in TABLES for board in spec.boards for source in board.sources
                 if source.configuration == "paper"}
        if len(candidates) > 1 and [e for e in candidates if e.target not in paper]:
            library = [e for e in candidates if e.target not in paper]
            if len(library) == 1:
                notes.append(f"recorded as {design}'s own configuration ({library[0].target}); reports of the "
                             f"paper architecture take --target "
                             f"{', '.join(e.target for e in candidates if e.target in paper)}")
            candidates = library
        if len(candidates) > 1:
            raise RobobenchError(f"{design} has {len(candidates)} targets built with {toolchain} "
                                 f"({', '.join(e.target for e in candidates)}): name one with --target")
        chosen = candidates[0] if candidates else None
        if chosen is None:
            mismatches.append(f"{design} has no target built with {toolchain} (its targets: "
                              f"{', '.join(sorted(f'{e.target} ({e.toolchain})' for e in ours))})")
    if chosen is not None and chosen.part and parts and any(device_key(p)[0] != device_key(chosen.part)[0]
                                                            for p in parts):
        mismatches.append(f"the reports' part is {', '.join(parts)}, and {chosen.target} builds for "
                          f"{chosen.part}")
    if chosen is not None and tops:
        expected = toplevels(chosen)
        named = sorted({top for top in tops.values() if top.lower() not in {t.lower() for t in expected}})
        if named:
            mismatches.append(f"the reports' top module is {', '.join(named)}, and {chosen.target} builds "
                              f"{design} with top {' or '.join(expected)}")
    elif chosen is not None:
        notes.append("the reports name no top-level module: not checked against the target's")
    if mismatches and not force:
        raise RobobenchError("not imported: " + "; ".join(mismatches) + " (--force records it anyway, marked in "
                             "every table that shows it)")
    notes += [f"recorded with --force: {mismatch}" for mismatch in mismatches]
    return ImportPlan(records, design, toolchain, chosen.target if chosen else None, notes,
                      "; ".join(mismatches) or None)


def toplevels(entry: matrix.MatrixEntry) -> list[str]:
    """The top-level module(s) a target builds, as fusesoc resolves them."""
    core = get_core(entry.vlnv)
    top = core.get_toplevel(target_flags(core, entry.target))
    return [str(t) for t in (top if isinstance(top, list) else str(top).split())]
