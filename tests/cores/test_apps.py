# SPDX-License-Identifier: MIT
"""The apps' top levels under Verilator: small frames (64x48 from a 128x96 sensor) so a scene takes milliseconds;
the same RTL the board targets build, with the simulation stand-in for the board's PLL."""

import re
from pathlib import Path

import pytest
from cocotb_run import BENCH_HDL, run_cocotb

from repository import REPOSITORY
from robobench.build import load_spec, run_build
from robobench.cores import cores_with_target, hdl_sources
from robobench.toolchain import tool_environment

APPS = {"follower_1cam": (1, 0), "follower_2cam": (2, 0), "tracker_3cam": (2, 1)}
# The one-camera app holds a lost ball as the app does by default, the published "stops after 63 frames without an
# object" (docs/algorithms.md); the others stop at once, which keeps their scenes short.
APP_HOLD_FRAMES = int(re.search(r"parameter integer HOLD_FRAMES\s*=\s*(\d+)",
                                (REPOSITORY / "cores/apps/follower/follower.v").read_text())[1])
HOLD_FRAMES = {"follower_1cam": APP_HOLD_FRAMES, "follower_2cam": 0, "tracker_3cam": 0}


def test_the_follower_holds_a_lost_ball_for_the_published_63_frames_by_default() -> None:
    assert APP_HOLD_FRAMES == 63


@pytest.mark.parametrize("app", APPS)
def test_follower_app(app: str) -> None:
    front, rear = APPS[app]
    # The buttons sampled every 4 us instead of 10 ms: a press takes microseconds of simulated time.
    parameters = {"FRONT": front, "REAR": rear, "SRC_WIDTH": 128, "SRC_HEIGHT": 96, "SCALE": 2, "SCK_HZ": 2_000_000,
                  "BUTTON_HZ": 250_000, "HOLD_FRAMES": HOLD_FRAMES[app]}
    run_cocotb(f"fpga-robotics:apps:{app}", "follower_bench", "tb_follower", parameters,
               extra_sources=[*hdl_sources("fpga-robotics:board:direct_clock"), BENCH_HDL / "word_player.v",
                              BENCH_HDL / "follower_bench.v"])


@pytest.mark.parametrize("speed_loop", [1, 0], ids=["with its speed loop", "the PD law alone"])
def test_self_balancing_app(speed_loop: int) -> None:
    parameters = {"CLK_HZ": 12_000_000, "BAUD": 115_200, "PWM_HZ": 20_000, "KP": 64, "KD": 256, "SHIFT": 4,
                  "SETPOINT": 9000, "SPEED_LOOP": speed_loop, "SPEED_SHIFT": 3, "LEAN_SHIFT": 2}
    run_cocotb("fpga-robotics:apps:self_balancing", "self_balancing", "tb_self_balancing", parameters)


SIMULATED = cores_with_target("sim")


def test_every_app_has_a_sim_target() -> None:
    assert {f"fpga-robotics:apps:{app}" for app in (*APPS, "self_balancing")} <= set(SIMULATED)


@pytest.mark.parametrize("vlnv", SIMULATED)
def test_sim_target_passes(vlnv: str) -> None:
    """`fusesoc run --target sim`: the app's self-checking Verilator simulation builds, runs and says PASS."""
    outcome = run_build(load_spec(vlnv, "sim", build_root=Path("build") / "appsim"), tool_environment())
    log = outcome.log.read_text()
    assert outcome.returncode == 0 and "_sim: PASS" in log, log[-3000:]
