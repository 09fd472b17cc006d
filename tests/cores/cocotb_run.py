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

from repository import REPOSITORY
from robobench.cores import hdl_include_dirs, hdl_sources
from robobench.lock import holding

SIM_BUILD = REPOSITORY / "build" / "sim"
BENCH_HDL = Path(__file__).parent / "hdl"  # test-side Verilog wrappers
# --timing: a bench may make a fast clock itself (a delay loop, run without a callback into the test at every
# edge: the DVI bench in half the time of a cocotb clock); Verilator schedules delays with C++20 coroutines.
BUILD_ARGS = ["-Wno-fatal", "--timing", "-CFLAGS", "-std=c++20"]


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


@dataclass(frozen=True)
class Bench:
    """One cocotb test module on one core's model: what its build and its runs share."""

    vlnv: str
    toplevel: str
    test_module: str
    parameters: Mapping[str, object]
    extra_sources: Sequence[Path]
    plusargs: Sequence[str]
    environment: Mapping[str, str]

    def build(self, runner: Runner, build_dir: Path, trace: str | None = None) -> None:
        """The Verilator model in ``build_dir``; with ``trace`` ("fst" or "vcd"), one that can write that trace."""
        waves = ["--trace-fst"] if trace == "fst" else []
        runner.build(sources=[*hdl_sources(self.vlnv), *self.extra_sources], includes=hdl_include_dirs(self.vlnv),
                     hdl_toplevel=self.toplevel, parameters=dict(self.parameters), build_dir=build_dir,
                     build_args=[*BUILD_ARGS, *waves], timescale=("1ns", "1ps"), waves=trace is not None)

    def run(self, runner: Runner, build_dir: Path, **options: object) -> Path:
        """Run the module in ``build_dir`` (the files it hands the simulation are its own); returns its results
        file, removed first so that a run that dies before writing one is not read as the last one's."""
        results_xml = build_dir / f"{self.test_module}.results.xml"
        results_xml.unlink(missing_ok=True)
        with contextlib.suppress(SystemExit):  # under pytest the runner exits on a failing test
            runner.test(test_module=self.test_module, hdl_toplevel=self.toplevel, build_dir=build_dir,
                        test_dir=build_dir, parameters=dict(self.parameters), extra_env=dict(self.environment),
                        results_xml=str(results_xml), plusargs=list(self.plusargs), **options)
        assert results_xml.is_file(), f"the simulation of {self.test_module} wrote no results ({results_xml})"
        return results_xml


def run_cocotb(vlnv: str, toplevel: str, test_module: str, parameters: Mapping[str, object],
               settings: Mapping[str, object] | None = None, testcase: str | None = None,
               extra_sources: Sequence[Path] = (), plusargs: Sequence[str] = ()) -> None:
    """Fail the calling pytest test if any cocotb test in ``test_module`` fails. The bench reads each core
    parameter with bench_parameters.param and each of its own ``settings`` (scene count, seed: what is not a
    parameter) with bench_parameters.setting; ``extra_sources`` (a test-side top level) go after the core's."""
    tag = "_".join(f"{name}{value}" for name, value in sorted(parameters.items())) or "default"
    build_dir = SIM_BUILD / toplevel / tag
    # The bench imports from tests/ (models) and tests/cores (the bench modules).
    environment = {"PYTHONPATH": os.pathsep.join([str(Path(__file__).parents[1]), str(Path(__file__).parent)]),
                   **{PARAMETER_PREFIX + name: str(value) for name, value in parameters.items()},
                   **{SETTING_PREFIX + name: str(value) for name, value in (settings or {}).items()}}
    bench = Bench(vlnv, toplevel, test_module, parameters, extra_sources, plusargs, environment)
    runner = get_runner("verilator")
    # xdist may run two tests of one build (same top level and parameters) at once: one builds and runs, the
    # other waits, then finds the model up to date.
    with holding(build_dir, "cocotb build"):
        bench.build(runner, build_dir)
        results_xml = bench.run(runner, build_dir, testcase=testcase)
        total, failed = get_results(results_xml)
        assert total > 0, f"no cocotb test ran from {test_module}"
        if failed == 0:
            return
        failures = failures_of(results_xml)
        first = failures[0] if failures else Failure("?", "", float("nan"), "")
        trace = build_dir / f"{test_module}.{trace_format()}"
    trace_failure(runner, bench, build_dir, first, trace)
    raise AssertionError(f"{failed} cocotb test(s) failed in {test_module} (see {results_xml}); the first, "
                         f"{first.test}, at {first.time_ns:.1f} ns (seed {first.seed}): {first.message}\n"
                         f"waveform: {trace} (open it with `surfer {trace}` or `gtkwave {trace}`)")


def trace_failure(runner: Runner, bench: Bench, build_dir: Path, failure: Failure, trace: Path) -> None:
    """Run the failed test again, with its seed, on a model built with tracing (FST or VCD, as ``trace`` is
    named), writing ``trace``; it fails again: the trace is what it is run for."""
    kind = trace.suffix.lstrip(".")
    wave_dir = build_dir.with_name(build_dir.name + ("-waves" if kind == "fst" else "-waves-vcd"))
    with holding(wave_dir, "cocotb build"):
        bench.build(runner, wave_dir, trace=kind)
        bench.run(runner, wave_dir, testcase=failure.test, seed=failure.seed or None, waves=True,
                  test_args=["--trace-file", str(trace)])
