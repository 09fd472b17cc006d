# SPDX-License-Identifier: MIT
"""Build a core with Verilator once per parameter set and run a cocotb test module on it."""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from pathlib import Path

from bench_parameters import PARAMETER_PREFIX, SETTING_PREFIX
from cocotb_tools.check_results import get_results
from cocotb_tools.runner import get_runner

from robobench.cores import REPOSITORY, hdl_include_dirs, hdl_sources
from robobench.lock import holding

SIM_BUILD = REPOSITORY / "build" / "sim"
BENCH_HDL = Path(__file__).parent / "hdl"  # test-side Verilog wrappers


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
                     build_args=["-Wno-fatal"], timescale=("1ns", "1ps"))
        results_xml = build_dir / f"{test_module}.results.xml"
        # The bench runs in its build directory (the files it hands the simulation are its own) and imports from
        # tests/ (models) and tests/cores (the bench modules).
        environment = {"PYTHONPATH": os.pathsep.join([str(Path(__file__).parents[1]), str(Path(__file__).parent)]),
                       **{PARAMETER_PREFIX + name: str(value) for name, value in parameters.items()},
                       **{SETTING_PREFIX + name: str(value) for name, value in (settings or {}).items()}}
        try:  # under pytest the runner exits on a failing test: say which module and where its results are
            results = runner.test(test_module=test_module, hdl_toplevel=toplevel, build_dir=build_dir,
                                  test_dir=build_dir, parameters=dict(parameters), extra_env=environment,
                                  testcase=testcase, results_xml=str(results_xml), plusargs=list(plusargs))
        except SystemExit as exit_:
            raise AssertionError(f"cocotb tests failed in {test_module} (exit {exit_.code}); "
                                 f"see {results_xml}") from None
        total, failed = get_results(results)
        assert total > 0, f"no cocotb test ran from {test_module}"
        assert failed == 0, f"{failed} cocotb test(s) failed in {test_module}; see {results}"
