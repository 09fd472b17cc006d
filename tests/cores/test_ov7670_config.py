# SPDX-License-Identifier: MIT
"""ov7670_config and sccb_master under Verilator, against the register table and the SCCB timing."""

import subprocess
import sys

from cocotb_run import run_cocotb

from repository import REPOSITORY

CONFIG = REPOSITORY / "cores" / "vision" / "ov7670_config"


def test_writes_follow_the_table_and_timing() -> None:
    parameters = {"CLK_HZ": 2_000_000, "POWERUP_CYCLES": 300, "RESET_CYCLES": 700}
    run_cocotb("fpga-robotics:vision:ov7670_config", "ov7670_config", "tb_ov7670_config", parameters,
               settings={"TABLE": CONFIG / "ov7670_regs.py"})


def test_the_include_file_is_generated_from_the_table() -> None:
    generated = subprocess.run([sys.executable, str(CONFIG / "ov7670_regs.py")], capture_output=True, text=True,
                               check=True).stdout
    assert (CONFIG / "ov7670_regs.vh").read_text() == generated, "rerun ov7670_regs.py > ov7670_regs.vh"
