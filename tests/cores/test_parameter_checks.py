# SPDX-License-Identifier: MIT
"""A core refuses, at elaboration, a parameter outside the range its header states (verilog-axis' idiom, here a
generate-time $error): Verilator's lint and yosys' synthesis both stop with the core's own message, and accept the
edge of the range."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from robobench.cores import hdl_sources

PWM = "fpga-robotics:io:pwm"
MESSAGE = "pwm: PERIOD must be 1 .. 2**WIDTH-1"


def verilator(period: int) -> subprocess.CompletedProcess[str]:
    return subprocess.run(["verilator", "--lint-only", "-Wall", "-GWIDTH=4", f"-GPERIOD={period}",
                           *map(str, hdl_sources(PWM))], capture_output=True, text=True, timeout=120)


def yosys(period: int, tmp_path: Path) -> subprocess.CompletedProcess[str]:
    script = tmp_path / "synth.ys"
    script.write_text("".join(f"read_verilog {source}\n" for source in hdl_sources(PWM))
                      + f"chparam -set WIDTH 4 -set PERIOD {period} pwm\nsynth_ice40 -top pwm\n")
    return subprocess.run([sys.executable, "-m", "robobench.toolchain.pyosys_script", str(script)],
                          capture_output=True, text=True, timeout=300)


@pytest.mark.parametrize("period", [0, 16])
def test_an_out_of_range_period_is_refused(period: int, tmp_path: Path) -> None:
    linted = verilator(period)
    assert linted.returncode != 0 and MESSAGE in linted.stderr, linted.stderr
    synthesized = yosys(period, tmp_path)
    assert synthesized.returncode != 0 and MESSAGE in synthesized.stdout + synthesized.stderr


@pytest.mark.parametrize("period", [1, 15])
def test_the_edges_of_the_range_are_accepted(period: int, tmp_path: Path) -> None:
    assert verilator(period).returncode == 0
    assert yosys(period, tmp_path).returncode == 0


APP = "fpga-robotics:apps:self_balancing"
# (parameter, a value outside its range, the message, the edge of the range it is accepted at)
SELF_BALANCING = [("SPEED_LOOP", 2, "SPEED_LOOP is 0 (the PD law alone) or 1", 0),
                  ("SPEED_SHIFT", 0, "SPEED_SHIFT must be 1 .. 8", 1),
                  ("SPEED_SHIFT", 9, "SPEED_SHIFT must be 1 .. 8", 8),
                  ("LEAN_SHIFT", 16, "LEAN_SHIFT must be 0 .. 15", 15),
                  ("SETPOINT", 65500, "SETPOINT +- the lean", 9000)]


@pytest.mark.parametrize(("name", "bad", "message", "edge"), SELF_BALANCING,
                         ids=[f"{n}={b}" for n, b, *_ in SELF_BALANCING])
def test_the_balancers_speed_loop_parameters_are_checked(name: str, bad: int, message: str, edge: int) -> None:
    def lint(value: int) -> subprocess.CompletedProcess[str]:
        return subprocess.run(["verilator", "--lint-only", "-Wall", "--top-module", "self_balancing",
                               f"-G{name}={value}", *map(str, hdl_sources(APP, "lint"))],
                              capture_output=True, text=True, timeout=120)

    refused = lint(bad)
    assert refused.returncode != 0 and message in refused.stderr, refused.stderr
    assert lint(edge).returncode == 0, lint(edge).stderr
