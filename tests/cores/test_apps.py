"""The apps' top levels under Verilator: small frames (64x48 from a 128x96 sensor) so a scene takes milliseconds;
the same RTL the board targets build, with the simulation stand-in for the board's PLL."""

import pytest
from cocotb_run import BENCH_HDL, run_cocotb

from robobench.cores import hdl_sources

APPS = {"follower_1cam": (1, 0), "follower_2cam": (2, 0), "tracker_3cam": (2, 1)}


@pytest.mark.parametrize("app", APPS)
def test_follower_app(app: str) -> None:
    front, rear = APPS[app]
    parameters = {"FRONT": front, "REAR": rear, "SRC_WIDTH": 128, "SRC_HEIGHT": 96, "SCALE": 2, "SCK_HZ": 2_000_000}
    run_cocotb(f"fpga-robotics:apps:{app}", "follower_bench", "tb_follower", parameters,
               extra_sources=[*hdl_sources("fpga-robotics:board:direct_clock"), BENCH_HDL / "follower_bench.v"])


def test_self_balancing_app() -> None:
    parameters = {"CLK_HZ": 12_000_000, "BAUD": 115_200, "PWM_HZ": 20_000, "KP": 64, "KD": 256, "SHIFT": 4,
                  "SETPOINT": 9000}
    run_cocotb("fpga-robotics:apps:self_balancing", "self_balancing", "tb_self_balancing", parameters)
