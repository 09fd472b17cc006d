# SPDX-License-Identifier: MIT
"""pulse_data_sync under Verilator, on its own: the destination clock slower than the source (as camera_line's
system clock can be than a camera's PCLK), faster, and the same rate at an unrelated phase."""

import pytest
from cocotb_run import run_cocotb


@pytest.mark.parametrize(("src_ns", "dst_ns"), [(10, 37), (37, 10), (40, 41)],
                         ids=["destination slower", "destination faster", "same rate"])
def test_pulse_data_sync(src_ns: int, dst_ns: int) -> None:
    run_cocotb("fpga-robotics:util:pulse_data_sync", "pulse_data_sync", "tb_pulse_data_sync", {"BITS": 8},
               settings={"SRC_NS": src_ns, "DST_NS": dst_ns, "SEED": src_ns * 100 + dst_ns})
