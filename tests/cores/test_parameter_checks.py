# SPDX-License-Identifier: MIT
"""A core refuses, at elaboration, a parameter outside the range its header states (verilog-axis' idiom, here a
generate-time $error): Verilator's lint and yosys' synthesis both stop with the core's own message, and accept the
edge of the range."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from robobench.cores import hdl_include_dirs, hdl_sources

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


# Every range a module's header states, a value outside it and the edge it is accepted at: (core, top module,
# parameters every case sets, the parameter, a bad value, the core's message, the edge). The core is linted as
# its own top, so Verilator names the instance (the top) in its note.
RANGES = [
    ("io:uart_rx", "uart_rx", {"CLK_HZ": 4_000_000}, "BAUD", 100_001, "uart_rx: CLK_HZ / BAUD must be at least 40",
     100_000),
    ("io:angle_rx", "angle_rx", {}, "GAP_BYTES", 0, "angle_rx: GAP_BYTES must be at least 1", 1),
    ("vision:sccb_master", "sccb_master", {}, "SCCB_HZ", 100_001, "sccb_master: SCCB_HZ must be 1 .. 100000",
     100_000),
    ("vision:sccb_master", "sccb_master", {"SCCB_HZ": 100_000}, "CLK_HZ", 399_999,
     "sccb_master: CLK_HZ must be at least 4 x SCCB_HZ", 400_000),
    ("control:servo_pan", "servo_pan", {}, "RANGE_US", 1500, "servo_pan: RANGE_US must be 1 .. CENTER_US - 1", 1499),
    ("control:servo_pan", "servo_pan", {"CENTER_US": 65000}, "RANGE_US", 536,
     "CENTER_US + RANGE_US at most 65535", 535),
    ("control:servo_pan", "servo_pan", {}, "DIRECTION", 0, "servo_pan: DIRECTION is 1 or -1", -1),
    ("control:servo_pan", "servo_pan", {}, "K_PAN", 501, "servo_pan: K_PAN and SEARCH_US must be 0 .. RANGE_US",
     500),
    ("control:servo_pan", "servo_pan", {}, "SEARCH_US", -1, "servo_pan: K_PAN and SEARCH_US must be 0 .. RANGE_US",
     0),
    ("io:mc33926_drive", "mc33926_drive", {}, "PWM_HZ", 20_001, "mc33926_drive: PWM_HZ must be 1 .. 20000", 20_000),
    ("io:mc33926_drive", "mc33926_drive", {"PWM_HZ": 10_000}, "CLK_HZ", 19_999,
     "and at most CLK_HZ / 2", 20_000),
    ("io:mc33926_drive", "mc33926_drive", {}, "WIDTH", 1, "mc33926_drive: WIDTH must be at least 2", 2),
    ("util:pulse_data_sync", "pulse_data_sync", {}, "BITS", 0, "pulse_data_sync: BITS must be at least 1", 1),
    ("vision:pixel_pass", "pixel_pass", {"HIGH": 10}, "LOW", 10, "pixel_pass: needs 0 <= LOW < HIGH <= 15", 9),
    ("vision:pixel_pass", "pixel_pass", {"LOW": 5}, "HIGH", 16, "pixel_pass: needs 0 <= LOW < HIGH <= 15", 15),
    ("vision:ov7670_capture", "ov7670_capture", {}, "FORMAT", 2, "ov7670_capture: FORMAT is 0 (RGB565) or 1", 0),
    ("vision:ov7670_capture", "ov7670_capture", {}, "SCALE", 3, "ov7670_capture: SCALE is 1, 2, 4 or 8", 8),
    ("vision:ov7670_capture", "ov7670_capture", {"SCALE": 8}, "SRC_WIDTH", 636,
     "ov7670_capture: SRC_WIDTH and SRC_HEIGHT must be multiples of SCALE", 632),
    # color_detect and detect_merge2 hand their thresholds to detect_decide, which checks them for both
    ("vision:color_detect", "color_detect", {}, "PROX_T1", 0, "detect_decide: PROX_T1 must be at least 1", 1),
    ("vision:color_detect", "color_detect", {"PROX_T1": 128, "PROX_T2": 256}, "PROX_T3", 255,
     "detect_decide: PROX_T3 must be at least PROX_T2", 256),
    ("vision:color_detect", "color_detect", {}, "CENTER_SHIFT", 16, "detect_decide: CENTER_SHIFT must be 0 .. CW",
     15),
    ("vision:detect_merge2", "detect_merge2", {"PROX_T6": 8192}, "PROX_T7", 8191,
     "detect_decide: PROX_T7 must be at least PROX_T6", 8192),
    ("vision:detect_decide", "detect_decide", {"CW": 15}, "PROX_T7", 32768,
     "detect_decide: PROX_T7 must be under 2**CW", 32767),
    ("io:gopigo3_spi", "gopigo3_spi", {}, "SERVO", 3, "gopigo3_spi: SERVO is 1 or 2", 2),
    ("io:gopigo3_spi", "gopigo3_spi", {"CLK_HZ": 1_000_000}, "SCK_HZ", 500_001,
     "gopigo3_spi: SCK_HZ must be 1 .. CLK_HZ / 2", 500_000),
    ("io:gopigo3_spi", "gopigo3_spi", {}, "ADDRESS", 256, "gopigo3_spi: ADDRESS must be 0 .. 255", 255),
    ("display:vga_timing", "vga_timing", {}, "SYNC_LEVEL", 2, "vga_timing: SYNC_LEVEL is 0 or 1", 1),
    ("display:vga_timing", "vga_timing", {}, "V_SYNC", 0,
     "vga_timing: V_ACTIVE, V_FRONT, V_SYNC and V_BACK must each be at least 1", 1),
    ("vision:camera_line", "camera_line", {}, "PROCESSED_FRAME", 2, "camera_line: PROCESSED_FRAME is 0 or 1", 1),
    ("apps:follower_1cam", "follower", {}, "FRONT", 3, "follower: FRONT is 1 or 2", 2),
    ("apps:follower_1cam", "follower", {}, "REAR", 2, "follower: REAR is 0 or 1", 1),
    ("apps:follower_1cam", "follower", {}, "FRONT_COLOR", 0, "follower: FRONT_COLOR and REAR_COLOR select at least "
     "one channel", 1),
    ("apps:follower_1cam", "follower", {"BUTTONS": 2}, "VIEW_BUTTON", 2,
     "follower: VIEW_BUTTON must be a button of btn, 0 .. BUTTONS-1", 1),
    ("apps:follower_1cam", "follower", {}, "PROCESSED_FRAME", 2, "follower: PROCESSED_FRAME is 0 or 1", 1),
]


def _lint(core: str, top: str, parameters: dict[str, int]) -> subprocess.CompletedProcess[str]:
    vlnv = f"fpga-robotics:{core}"
    target = "lint" if core.startswith("apps:") else "default"
    return subprocess.run(["verilator", "--lint-only", "-Wall", "--top-module", top,
                           *(f"-G{name}={value}" for name, value in parameters.items()),
                           *(f"-I{directory}" for directory in hdl_include_dirs(vlnv, target)),
                           *map(str, hdl_sources(vlnv, target))], capture_output=True, text=True, timeout=120)


@pytest.mark.parametrize(("core", "top", "given", "name", "bad", "message", "edge"), RANGES,
                         ids=[f"{top}:{name}={bad}" for _, top, _, name, bad, *_ in RANGES])
def test_a_stated_range_is_checked_at_elaboration(core: str, top: str, given: dict[str, int], name: str, bad: int,
                                                   message: str, edge: int) -> None:
    """The value outside the range stops the lint with the core's message naming the parameter, and Verilator's
    note naming the instance; the edge of the range lints clean."""
    refused = _lint(core, top, {**given, name: bad})
    assert refused.returncode != 0 and message in refused.stderr and name in message, refused.stderr[-2000:]
    assert f"note: In instance '{top}" in refused.stderr, refused.stderr[-2000:]  # the top, or one inside it
    accepted = _lint(core, top, {**given, name: edge})
    assert accepted.returncode == 0, accepted.stderr[-2000:]
