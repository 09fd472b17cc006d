# SPDX-License-Identifier: MIT
"""The cores as fusesoc sees them, through its own API: sources for simulation and lint."""

from __future__ import annotations

import hashlib
import os
import re
from functools import cache
from pathlib import Path

from fusesoc.coremanager import DependencyError
from fusesoc.vlnv import Vlnv

from robobench.errors import RobobenchError
from robobench.project import CONF_NAME, current

HDL_FILE_TYPES = ("verilogSource", "systemVerilogSource")


def core_name(vlnv: Vlnv) -> str:
    """The name fusesoc finds a core by, without its version: ``fpga-robotics:io:pwm``."""
    return f"{vlnv.vendor}:{vlnv.library}:{vlnv.name}"


def fusesoc_session():
    """fusesoc over the current project's libraries (robobench.project), read once a process for each project and
    FUSESOC_CORES. A .core file fusesoc cannot parse is an error here: fusesoc itself prints a warning and leaves
    the core out, which would drop its builds from the matrix without a word."""
    return _session(current().conf, os.environ.get("FUSESOC_CORES", ""))


@cache
def _session(conf: Path | None, _cores: str):
    """A project without a fusesoc.conf is its own library through FUSESOC_CORES (robobench.cli), as fusesoc's
    own configuration files and its builds read it too."""
    from fusesoc.config import Config
    from fusesoc.fusesoc import Fusesoc

    session = Fusesoc(Config(str(conf) if conf else None))
    if session.parse_errors:
        core_file, message = session.parse_errors[0]
        raise RobobenchError(f"{core_file}: not a valid .core file ({' '.join(str(message).split())}); "
                             f"{len(session.parse_errors)} file(s) in all")
    return session


def libraries_digest() -> str:
    """SHA-256 of every .core file of the libraries (path and content): what fusesoc resolves a target from."""
    return _libraries_digest(fusesoc_session())


@cache
def _libraries_digest(session) -> str:
    digest = hashlib.sha256()
    for core in sorted(session.get_cores().values(), key=lambda core: str(core.core_file)):
        digest.update(str(core.core_file).encode() + b"\0" + Path(core.core_file).read_bytes())
    return digest.hexdigest()


def get_core(vlnv: Vlnv | str):
    """The core of that VLNV (or name without version) in the libraries, or a RobobenchError."""
    core = fusesoc_session().get_core(str(vlnv))
    if core is None:
        raise RobobenchError(f"no core {vlnv} in the libraries of {current().conf or current().root}")
    return core


def target_flags(core, target: str) -> dict[str, object]:
    """The flags fusesoc resolves a core's target with (edalize's older tool API also needs the tool)."""
    flags: dict[str, object] = {"target": target, "is_toplevel": True}
    legacy_tool = getattr(core.get_data({}).targets.get(target), "default_tool", None)
    if legacy_tool and not core.get_flow(flags):
        flags["tool"] = str(legacy_tool)
    return flags


def target_flow(core, target: str) -> str | None:
    """The target's edalize flow, or the tool of edalize's older tool API (diamond, quartus)."""
    flags = target_flags(core, target)
    flow = core.get_flow(flags) or flags.get("tool")
    return str(flow) if flow else None


def target_options(core, target: str) -> dict[str, object]:
    """The options of a target's flow (edalize's older tool API, diamond and quartus, keeps them per tool)."""
    flags = target_flags(core, target)
    return dict(core.get_tool_options(flags) if "tool" in flags else core.get_flow_options(flags))


MISSING = re.compile(r"<- '(?P<package>[A-Za-z0-9_]+) ")  # fusesoc's solver: a requirement no library provides


def unresolved(error: DependencyError) -> str:
    """Why fusesoc cannot resolve a target, in a user's words: the cores it depends on that no library of the
    project's fusesoc.conf has (fusesoc names them as packages: "fusesoc_utils_generators" is
    fusesoc:utils:generators, "award__winning" award-winning)."""
    names = dict.fromkeys(":".join(match.group("package").replace("__", "-").split("_"))
                          for match in MISSING.finditer(str(error.msg or "")))
    missing = f"{', '.join(names)}, in no library of the project's {CONF_NAME}" if names else str(error.msg)
    return f"fusesoc cannot resolve its dependencies: {missing}"


def _dependency_tree(vlnv: str, target: str) -> tuple[object, dict[str, object], tuple[object, ...]]:
    return _solved(fusesoc_session(), vlnv, target)


@cache
def _solved(session, vlnv: str, target: str) -> tuple[object, dict[str, object], tuple[object, ...]]:
    """The core, its target's flags and its dependency tree as fusesoc solves it (dependencies first): solved once
    a process, as the session's cores are read once (the solver was most of a build key's time)."""
    core = get_core(vlnv)
    flags = target_flags(core, target)
    return core, flags, tuple(session.cm.get_depends(core.name, flags))


def dependencies(vlnv: Vlnv | str, target: str) -> list[tuple[object, list[dict]]]:
    """(core, its file entries) of a core's target and of every core it depends on, dependencies first, resolved
    as fusesoc does (each core is the top level only for itself). A core with no files has an empty list."""
    core, flags, tree = _dependency_tree(str(vlnv), target)
    return [(dependency, dependency.get_files({**flags, "is_toplevel": dependency.name == core.name}))
            for dependency in tree]


def target_parameters(vlnv: Vlnv | str, target: str) -> dict[str, dict]:
    """The parameters a build of the target sets, as fusesoc's edalizer collects them: each core of the dependency
    tree in turn, so an app may set a parameter its top-level core declares (the followers' one declaration)."""
    core, flags, tree = _dependency_tree(str(vlnv), target)
    parameters: dict[str, dict] = {}
    for dependency in tree:
        own = dependency.get_parameters({**flags, "is_toplevel": dependency.name == core.name}, parameters)
        parameters.update(own)
    return parameters


def input_files(vlnv: Vlnv | str, target: str) -> list[tuple[str, Path]]:
    """(label, path) of every file a build reads: each .core file of its dependency tree and their files."""
    files = []
    for dependency, entries in dependencies(vlnv, target):
        files.append((f"core {dependency.name}", Path(dependency.core_file)))
        files += [(f"file {dependency.name} {entry['name']} {entry.get('file_type')}",
                   Path(dependency.core_root) / entry["name"]) for entry in entries]
    return files


def _hdl_files(vlnv: Vlnv | str, target: str) -> list[tuple[Path, bool]]:
    """(path, is an include file) of every Verilog file of a core and its dependencies, dependencies first."""
    return [(Path(dependency.core_root) / entry["name"], bool(entry.get("is_include_file")))
            for dependency, entries in dependencies(vlnv, target) for entry in entries
            if str(entry.get("file_type", "")).startswith(HDL_FILE_TYPES)]


def hdl_sources(vlnv: Vlnv | str, target: str = "default") -> list[Path]:
    """The Verilog files to compile, of a core and of every core it depends on, dependencies first."""
    return [path for path, include in _hdl_files(vlnv, target) if not include]


def hdl_source(vlnv: Vlnv | str, file_name: str, target: str = "default") -> Path:
    """The Verilog file of that name among a core's sources (its dependencies' too), as its .core file lists it."""
    found = [path for path in hdl_sources(vlnv, target) if path.name == file_name]
    if not found:
        raise RobobenchError(f"{vlnv}: no source named {file_name} in its target {target}")
    return found[0]


def hdl_include_dirs(vlnv: Vlnv | str, target: str = "default") -> list[Path]:
    """The directories of the include files of a core and its dependencies."""
    return sorted({path.parent for path, include in _hdl_files(vlnv, target) if include})


def cores_with_target(target: str) -> list[str]:
    """VLNVs (without version) of every core in the libraries that has ``target``."""
    return sorted(core_name(core.name) for core in all_cores() if target in core.get_data({}).targets)


def all_cores() -> list:
    """Every core of the libraries, sorted by VLNV (``core.name`` is fusesoc's Vlnv)."""
    return sorted(fusesoc_session().get_cores().values(), key=lambda core: str(core.name))
