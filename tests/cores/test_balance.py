# SPDX-License-Identifier: MIT
"""The self-balancing chain under Verilator: angle_rx on serial streams at two clock/baud pairs, pd_ctrl
against its model at the default widths and at narrow ones that saturate."""

import pytest
from bench_parameters import SWEEP
from cocotb_run import BENCH_HDL, run_cocotb


# The second pair checks the divider at another ratio, on a shorter stream (a byte there is 4x the cycles); each damage
# kind comes up in either. The nightly run (ROBOBENCH_SWEEP=1) plays ten times as many samples.
@pytest.mark.parametrize(("clk_hz", "baud", "samples"), [(12_000_000, 115_200, 240), (25_000_000, 57_600, 80)])
def test_angle_rx(clk_hz: int, baud: int, samples: int) -> None:
    run_cocotb("fpga-robotics:io:angle_rx", "angle_rx_bench", "tb_balance", {"CLK_HZ": clk_hz, "BAUD": baud},
               settings={"SAMPLES": samples * SWEEP}, testcase="angle_stream_with_damage",
               extra_sources=[BENCH_HDL / "angle_rx_bench.v"])


@pytest.mark.parametrize("parameters", [
    {"GW": 12, "SHIFT": 4, "OW": 16},
    {"GW": 8, "SHIFT": 1, "OW": 11, "LIMIT": 700},
], ids=["default", "saturating"])
def test_pd_ctrl(parameters: dict[str, int]) -> None:
    run_cocotb("fpga-robotics:control:pd_ctrl", "pd_ctrl", "tb_balance", parameters,
               testcase="pd_follows_the_model,pd_sample_during_computation_restarts")
