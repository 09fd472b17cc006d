# SPDX-License-Identifier: MIT
"""Build a core with Verilator once per parameter set and run a cocotb test module on it.

A failing bench leaves a waveform: the first failing test is run again, with its random seed, on a second model
built with FST tracing (beside the first, in ``<build>-waves``), and the failure names the trace and the time of
the first mismatch. Passing tests never trace, so the suite pays for tracing only when something fails. The trace
is FST (compressed) where Verilator's FST writer can be compiled, which needs lz4's header (Debian liblz4-dev),
else VCD; Surfer and GTKWave open both."""

from __future__ import annotations

import contextlib
import os
import subprocess
import xml.etree.ElementTree as ElementTree
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

from bench_parameters import PARAMETER_PREFIX, SETTING_PREFIX
from cocotb_tools.check_results import get_results
from cocotb_tools.runner import Runner, get_runner

from robobench.cores import REPOSITORY, hdl_include_dirs, hdl_sources
from robobench.lock import holding

SIM_BUILD = REPOSITORY / "build" / "sim"
BENCH_HDL = Path(__file__).parent / "hdl"  # test-side Verilog wrappers
BUILD_ARGS = ["-Wno-fatal"]


def trace_format() -> str:
    """``fst`` where the compiler finds lz4.h (Verilator's FST writer includes it), else ``vcd``."""
    probe = subprocess.run(["c++", "-E", "-x", "c++", "-"], input="#include <lz4.h>\n", capture_output=True,
                           text=True)
    return "fst" if probe.returncode == 0 else "vcd"


@dataclass(frozen=True)
class Failure:
    test: str
    seed: str
    time_ns: float  # when the test stopped: its first failing check
    message: str


def failures_of(results_xml: Path) -> list[Failure]:
    """The failed test cases of a cocotb results file, in the order they ran."""
    found = []
    for case in ElementTree.parse(results_xml).getroot().iter("testcase"):
        failure = case.find("failure")
        if failure is None:
            failure = case.find("error")
        if failure is None:
            continue
        properties = {p.get("name"): p.get("value") for p in case.iter("property")}
        message = (failure.get("message") or failure.text or "").strip().splitlines()
        found.append(Failure(case.get("name", "?"), properties.get("random_seed", ""),
                             float(properties.get("sim_time_stop") or "nan"), message[0] if message else ""))
    return found


def run_cocotb(vlnv: str, toplevel: str, test_module: str, parameters: Mapping[str, object],
               settings: Mapping[str, object] | None = None, testcase: str | None = None,
               extra_sources: Sequence[Path] = (), plusargs: Sequence[str] = ()) -> None:
    """Fail the calling pytest test if any cocotb test in ``test_module`` fails. The bench reads each core
    parameter with bench_parameters.param and each of its own ``settings`` (scene count, seed: what is not a
    parameter) with bench_parameters.setting; ``extra_sources`` (a test-side top level) go after the core's."""
    tag = "_".join(f"{name}{value}" for name, value in sorted(parameters.items())) or "default"
    build_dir = SIM_BUILD / toplevel / tag
    # xdist may run two tests of one build (same top level and parameters) at once: one builds and runs, the
    # other waits, then finds the model up to date.
    with holding(build_dir, "cocotb build"):
        runner = get_runner("verilator")
        runner.build(sources=[*hdl_sources(vlnv), *extra_sources], includes=hdl_include_dirs(vlnv),
                     hdl_toplevel=toplevel, parameters=dict(parameters), build_dir=build_dir,
                     build_args=BUILD_ARGS, timescale=("1ns", "1ps"))
        results_xml = build_dir / f"{test_module}.results.xml"
        # The bench runs in its build directory (the files it hands the simulation are its own) and imports from
        # tests/ (models) and tests/cores (the bench modules).
        environment = {"PYTHONPATH": os.pathsep.join([str(Path(__file__).parents[1]), str(Path(__file__).parent)]),
                       **{PARAMETER_PREFIX + name: str(value) for name, value in parameters.items()},
                       **{SETTING_PREFIX + name: str(value) for name, value in (settings or {}).items()}}
        results_xml.unlink(missing_ok=True)  # so a run that dies before writing it is not read as the last one
        with contextlib.suppress(SystemExit):  # under pytest the runner exits on a failing test
            runner.test(test_module=test_module, hdl_toplevel=toplevel, build_dir=build_dir, test_dir=build_dir,
                        parameters=dict(parameters), extra_env=environment, testcase=testcase,
                        results_xml=str(results_xml), plusargs=list(plusargs))
        assert results_xml.is_file(), f"the simulation of {test_module} wrote no results ({results_xml})"
        total, failed = get_results(results_xml)
        assert total > 0, f"no cocotb test ran from {test_module}"
        if failed == 0:
            return
        failures = failures_of(results_xml)
        first = failures[0] if failures else Failure("?", "", float("nan"), "")
        trace = build_dir / f"{test_module}.{trace_format()}"
    trace_failure(runner, vlnv, toplevel, test_module, parameters, extra_sources, plusargs, environment, build_dir,
                  first, trace)
    raise AssertionError(f"{failed} cocotb test(s) failed in {test_module} (see {results_xml}); the first, "
                         f"{first.test}, at {first.time_ns:.1f} ns (seed {first.seed}): {first.message}\n"
                         f"waveform: {trace} (open it with `surfer {trace}` or `gtkwave {trace}`)")


def trace_failure(runner: Runner, vlnv: str, toplevel: str, test_module: str, parameters: Mapping[str, object],
                  extra_sources: Sequence[Path], plusargs: Sequence[str], environment: Mapping[str, str],
                  build_dir: Path, failure: Failure, trace: Path) -> None:
    """Run the failed test again, with its seed, on a model built with tracing (FST or VCD, as ``trace`` is
    named), writing ``trace``."""
    fst = trace.suffix == ".fst"
    wave_dir = build_dir.with_name(build_dir.name + ("-waves" if fst else "-waves-vcd"))
    with holding(wave_dir, "cocotb build"):
        runner.build(sources=[*hdl_sources(vlnv), *extra_sources], includes=hdl_include_dirs(vlnv),
                     hdl_toplevel=toplevel, parameters=dict(parameters), build_dir=wave_dir,
                     build_args=[*BUILD_ARGS, *(["--trace-fst"] if fst else [])], timescale=("1ns", "1ps"),
                     waves=True)
        with contextlib.suppress(SystemExit):  # it fails again: the trace is what it is run for
            runner.test(test_module=test_module, hdl_toplevel=toplevel, build_dir=wave_dir, test_dir=wave_dir,
                        parameters=dict(parameters), extra_env=dict(environment), testcase=failure.test,
                        seed=failure.seed or None, waves=True, test_args=["--trace-file", str(trace)],
                        results_xml=str(wave_dir / f"{test_module}.results.xml"), plusargs=list(plusargs))
