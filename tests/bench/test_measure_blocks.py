# SPDX-License-Identifier: MIT
"""measure_blocks: a hierarchical yosys stat made into blocks, each with its instances and its cells, sub-blocks
included; on a hand-made stat, and on the LED demo's ULX3S build, whose eight LEDs are eight pwm blocks."""

from __future__ import annotations

from repository import REPOSITORY
from robobench.measure_blocks import block_name, instances, synthesize, table, top_module, totals

# top holds two A and a plain module C (named without its backslash where it is used); each A holds one B.
STAT = {"modules": {
    "\\top": {"num_cells_by_type": {"LUT4": 1, "$paramod$ab12\\A": 2, "C": 1}},
    "$paramod$ab12\\A": {"num_cells_by_type": {"LUT4": 3, "$paramod\\B\\W=s32'1": 1}},
    "$paramod\\B\\W=s32'1": {"num_cells_by_type": {"TRELLIS_FF": 2}},
    "\\C": {"num_cells_by_type": {"CCU2C": 5}},
}}


def test_blocks_of_a_hand_made_hierarchy() -> None:
    assert top_module(STAT) == "\\top"
    assert [block_name(m) for m in STAT["modules"]] == ["top", "A", "B", "C"]
    whole = totals(STAT)
    assert whole["$paramod$ab12\\A"] == {"LUT4": 3, "TRELLIS_FF": 2}
    assert whole["\\top"] == {"LUT4": 1 + 2 * 3, "TRELLIS_FF": 2 * 2, "CCU2C": 5}
    assert instances(STAT, "\\top") == {"\\top": 1, "$paramod$ab12\\A": 2, "$paramod\\B\\W=s32'1": 2, "\\C": 1}
    rows = table(STAT)
    assert rows[2].startswith("| **top** (the app, kept hierarchical) | 1 | 16 | 7 | 5 | 4 |")
    assert [row.split(" | ")[0] for row in rows[3:]] == ["| A", "| C", "| B"], "most cells first: 10, 5, 4"


def test_the_led_demo_has_a_pwm_block_per_led(led_demo_build) -> None:
    stat = synthesize(REPOSITORY / led_demo_build.spec.work_root)
    (pwm,) = [name for name in stat["modules"] if block_name(name) == "pwm"]
    assert instances(stat, top_module(stat))[pwm] == 8, "LEDS=8 on the ULX3S target"
    whole = totals(stat)
    assert sum(whole[pwm].values()) > 0 and whole[top_module(stat)]["TRELLIS_FF"] >= 8 * whole[pwm]["TRELLIS_FF"]
