# SPDX-License-Identifier: MIT
"""The build matrix, read from the .core files through fusesoc's API: every target with an open build flow
(trellis, icestorm, or yosys alone through edalize's generic flow), and every vendor target (the vivado flow, or
the diamond and quartus tools). No second, hand-kept list. :func:`select` applies `robobench run`'s filters and
says, in the filters' own words, why nothing matched."""

from __future__ import annotations

import subprocess
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cache
from pathlib import Path

from fusesoc.vlnv import Vlnv

from robobench import flows
from robobench.cores import all_cores, core_name, fusesoc_session, input_files, target_flow, target_options
from robobench.errors import RobobenchError
from robobench.project import current


@dataclass(frozen=True)
class MatrixEntry:
    vlnv: Vlnv    # fpga-robotics:vision:color_detect:1.0.0
    target: str
    flow: str
    description: str
    part: str | None = None
    family: str | None = None
    problem: str | None = None  # why robobench cannot build it as the target is written (its part unreadable)

    @property
    def design(self) -> str:
        return self.vlnv.name

    @property
    def core_name(self) -> str:
        """The core as fusesoc and `--core` name it, without its version."""
        return core_name(self.vlnv)

    @property
    def toolchain(self) -> str:
        return flows.named(self.flow).toolchain

    @property
    def program(self) -> str | None:
        """The vendor program that must be on PATH, None for the open flows."""
        return flows.named(self.flow).program


def matrix() -> list[MatrixEntry]:
    """Every buildable core x target of the libraries, open flows and vendor tools, sorted by core."""
    return list(_entries(fusesoc_session()))


@cache
def _entries(_session) -> tuple[MatrixEntry, ...]:
    """matrix(), read once a process as the libraries are (cores.fusesoc_session): a run asks for it three times
    (its filters, Table 5, the tables' parts), and each read walks every target's options."""
    entries = []
    for core in all_cores():
        for target, data in core.get_data({}).targets.items():
            options = target_options(core, target)
            flow = flows.flow_of(target_flow(core, target), options)
            if flow is None:
                continue  # lint, sim: not builds robobench measures
            try:
                part, problem = flow.part(options), None
            except RobobenchError as error:  # a run lists it as skipped, with this reason, and builds the rest
                part, problem = None, str(error)
            entries.append(MatrixEntry(core.name, target, flow.name, data.description or "", part,
                                       flows.family_of_build(part, options), problem))
    return tuple(entries)


def _check(option: str, wanted: Sequence[str] | None, known: set[str], noun: str) -> None:
    """Each wanted name must be known (family names in any case: ECP5, ecp5)."""
    fold = str.lower if noun == "family" else str
    unknown = [w for w in wanted or () if fold(w) not in {fold(k) for k in known}]
    if unknown:
        raise RobobenchError(f"{option} {' '.join(unknown)}: no such {noun}; the matrix has "
                             f"{', '.join(sorted(known))}")


def select(cores: Sequence[str] | None = None, targets: Sequence[str] | None = None,
           toolchains: Sequence[str] | None = None, families: Sequence[str] | None = None,
           changed_since: str | None = None) -> list[MatrixEntry]:
    """The matrix entries every given filter keeps. An unknown name is an error that names its option and the
    names the matrix has; filters that each match but not together are an error naming them all."""
    entries = matrix()
    _check("--core", cores, {e.core_name for e in entries} | {e.design for e in entries}, "core")
    _check("--target", targets, {e.target for e in entries}, "target")
    _check("--toolchain", toolchains, {e.toolchain for e in entries}, "toolchain")
    _check("--family", families, {e.family for e in entries if e.family}, "family")
    chosen = [e for e in entries
              if (not cores or e.core_name in cores or e.design in cores)
              and (not targets or e.target in targets)
              and (not toolchains or e.toolchain in toolchains)
              and (not families or str(e.family).lower() in {f.lower() for f in families})]
    if not chosen:
        given = [f"{option} {' '.join(values)}" for option, values in (
            ("--core", cores), ("--target", targets), ("--toolchain", toolchains), ("--family", families))
            if values]
        raise RobobenchError(f"no build matches {' '.join(given)} together")
    if changed_since:
        changed = changed_files(changed_since)
        chosen = [e for e in chosen if any(path.resolve() in changed for _, path in input_files(e.vlnv, e.target))]
    return chosen


def changed_files(since: str) -> set[Path]:
    """Files changed between the git ref and the working tree (committed or not), as absolute paths."""
    root = current().root

    def git(*args: str) -> subprocess.CompletedProcess[str]:
        try:
            return subprocess.run(["git", *args], cwd=root, capture_output=True, text=True)
        except OSError as error:
            raise RobobenchError(f"--changed-since {since}: git cannot run here: {error}") from None

    verified = git("rev-parse", "--verify", "--quiet", f"{since}^{{commit}}")
    if verified.returncode != 0:
        raise RobobenchError(f"--changed-since {since}: not a commit of the repository at {root} "
                             f"(a branch, tag or commit it has, such as HEAD~1 or origin/main)")
    names, top = git("diff", "--name-only", since), git("rev-parse", "--show-toplevel")
    if names.returncode != 0:
        raise RobobenchError(f"--changed-since {since}: git diff failed: {names.stderr.strip()}")
    return {(Path(top.stdout.strip()) / name).resolve() for name in names.stdout.split()}  # named from the top
