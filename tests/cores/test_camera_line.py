# SPDX-License-Identifier: MIT
"""camera_line under Verilator, driven by the OV7670 bus model: random scenes and the fault cases on small
frames (both byte formats, every scale), and one full 640x480 bus frame with the sensor's real timing.
The 300-scene detection sweep runs on color_detect's stream directly (test_color_detect.py), where a scene
costs a pixel per cycle instead of two bus bytes plus blanking."""

import pytest
from bench_parameters import SWEEP
from cocotb_run import BENCH_HDL, run_cocotb


def run(parameters: dict, scenes: int, testcase: str | None = None) -> None:
    run_cocotb("fpga-robotics:vision:camera_line", "camera_line_bench", "tb_camera_line", parameters,
               settings={"SCENES": scenes, "SEED": sum(parameters.values())}, testcase=testcase,
               extra_sources=[BENCH_HDL / "word_player.v", BENCH_HDL / "camera_line_bench.v"])


@pytest.mark.parametrize(("source", "scale", "fmt", "scenes"), [
    ((64, 48), 1, 1, 60), ((64, 48), 1, 0, 40), ((128, 96), 4, 0, 4), ((256, 192), 8, 1, 4)])
def test_small_frames(source: tuple[int, int], scale: int, fmt: int, scenes: int) -> None:
    # The fault cases (a few dozen frames) at scales 1 and 4, the line skipping they stress the same at any source
    # size; the scale-8 run, on the largest source, plays only scenes.
    run({"SRC_WIDTH": source[0], "SRC_HEIGHT": source[1], "SCALE": scale, "FORMAT": fmt}, scenes * SWEEP,
        testcase="scenes_match_the_model" if scale == 8 else None)


@pytest.mark.parametrize("processed", [0, 1], ids=["library", "paper architecture"])
def test_the_processed_frame(processed: int) -> None:
    # The library's own configuration is the RTL's default: left unset, the model is the 64x48 scenes' one.
    run({"SRC_WIDTH": 64, "SRC_HEIGHT": 48, "SCALE": 1, "FORMAT": 1, **({"PROCESSED_FRAME": 1} if processed else {})},
        0, testcase="the_processed_frame_holds_the_filtered_view")


def test_a_real_vga_frame_at_320x240() -> None:
    run({"SRC_WIDTH": 640, "SRC_HEIGHT": 480, "SCALE": 2, "FORMAT": 0}, SWEEP, testcase="scenes_match_the_model")
