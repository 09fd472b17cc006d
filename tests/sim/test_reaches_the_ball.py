# SPDX-License-Identifier: MIT
"""The closed loop's first promise: the follower apps' RTL, seeing a simulated still ball from a random start in
view, drives the simulated GoPiGo3 to it in at least 90 % of 20 seeded scenes."""

import pytest

from robobench.sim import loop
from robobench.sim.rtl import app_config

SCENES, SEED = 20, 2026


@pytest.mark.parametrize("app", ["follower_1cam", "follower_2cam"])
def test_a_still_ball_is_reached(app: str) -> None:
    config = app_config(app)
    results = loop.run_scenes(config, list(loop.scenes_of(config, SCENES, SEED, "still")), jobs=2)
    summary = loop.summarize(results, 0.0)
    missed = [(r.index, round(r.final_distance_m, 2)) for r in results if not r.reached]
    assert summary.success_rate >= 0.9, f"{app} reached {summary.reached} of {SCENES}; missed (scene, m): {missed}"
    reach = loop.reach_distance(config)
    for result in results:
        if result.reached:  # reached means where the motor law stops: at the ball, not through it
            assert result.final_distance_m <= reach and result.final_distance_m > loop.BALL_RADIUS_M
