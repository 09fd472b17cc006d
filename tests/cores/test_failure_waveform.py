# SPDX-License-Identifier: MIT
"""A failing cocotb bench leaves an FST waveform next to its results, and the failure says where it is and when
the first check failed (tests/cores/cocotb_run.py); a passing bench leaves none."""

from __future__ import annotations

import re
import struct
from pathlib import Path

import cocotb_run
import pytest
from cocotb_run import SIM_BUILD, run_cocotb
from tb_wrong_on_purpose import FAIL_AT_NS

BUILD = SIM_BUILD / "pwm" / "PERIOD15_WIDTH4"

FST_HEADER_BLOCK, FST_HEADER_LENGTH = 0, 329  # the FST format's header block: its type byte and section length


def fst_header(path: Path) -> dict[str, int]:
    """The FST header block's fields that say what the trace holds (the format's fixed big-endian layout)."""
    data = path.read_bytes()[:1 + FST_HEADER_LENGTH]
    block, length, start, end = struct.unpack(">BQQQ", data[:25])
    scopes, hierarchy_vars, variables = struct.unpack(">QQQ", data[41:65])
    timescale = struct.unpack(">b", data[73:74])[0]
    return {"block": block, "length": length, "start": start, "end": end, "scopes": scopes, "vars": variables,
            "hierarchy_vars": hierarchy_vars, "timescale": timescale}


def failing_run(trace: Path) -> str:
    trace.unlink(missing_ok=True)
    with pytest.raises(AssertionError) as failure:
        run_cocotb("fpga-robotics:io:pwm", "pwm", "tb_wrong_on_purpose", {"WIDTH": 4, "PERIOD": 15})
    said = str(failure.value)
    assert f"the first, expects_the_wrong_level, at {FAIL_AT_NS:.1f} ns" in said
    assert "pwm_out is low (this bench expects it high on purpose)" in said
    assert re.search(rf"waveform: {re.escape(str(trace))} \(open it with `surfer ", said)
    return said


def test_a_failing_bench_leaves_an_fst_waveform() -> None:
    if cocotb_run.trace_format() != "fst":
        pytest.skip("skipped: lz4.h not found (Verilator's FST writer needs it: apt install liblz4-dev)")
    trace = BUILD / "tb_wrong_on_purpose.fst"
    failing_run(trace)
    header = fst_header(trace)
    assert (header["block"], header["length"]) == (FST_HEADER_BLOCK, FST_HEADER_LENGTH)
    assert header["timescale"] == -12  # the benches' 1 ps precision
    assert header["end"] >= FAIL_AT_NS * 1000  # in ps: it reaches the failing check
    assert header["vars"] >= 4  # clk, rst, duty, pwm_out at least


def test_without_lz4_the_waveform_is_a_vcd(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(cocotb_run, "trace_format", lambda: "vcd")
    trace = BUILD / "tb_wrong_on_purpose.vcd"
    failing_run(trace)
    text = trace.read_text()
    assert "$timescale 1ps $end" in text.replace("\n", " ").replace("  ", " ")
    names = set(re.findall(r"\$var \w+ \d+ \S+ (\w+)", text))
    assert {"clk", "rst", "duty", "pwm_out"} <= names
    times = [int(t) for t in re.findall(r"^#(\d+)$", text, flags=re.MULTILINE)]
    assert max(times) >= FAIL_AT_NS * 1000  # in ps: it reaches the failing check


def test_a_passing_bench_leaves_no_waveform() -> None:
    run_cocotb("fpga-robotics:io:pwm", "pwm", "tb_pwm", {"WIDTH": 4, "PERIOD": 15})
    assert not list(BUILD.glob("tb_pwm.*cd")) and not list(BUILD.glob("tb_pwm.fst"))
    assert not list((SIM_BUILD / "pwm").glob("*-waves/tb_pwm*"))
