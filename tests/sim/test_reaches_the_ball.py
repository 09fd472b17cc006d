# SPDX-License-Identifier: MIT
"""The closed loop's first promise: the follower apps' RTL, seeing a simulated still ball from a start in view,
drives the simulated GoPiGo3 to it. The suite plays the six corner starts (nearest and farthest, ahead and at either
edge of the view), every one to be reached; the nightly run (ROBOBENCH_SWEEP=1) plays 200 random seeded scenes, at
least 90 % of them reached. Either way, reached means stopped at the ball, not through it."""

import os

import pytest

from robobench.sim import loop
from robobench.sim.rtl import app_config

SEED = 2026
NIGHTLY = os.environ.get("ROBOBENCH_SWEEP") == "1"


@pytest.mark.parametrize("app", ["follower_1cam", "follower_2cam"])
def test_a_still_ball_is_reached(app: str) -> None:
    config = app_config(app)
    scenes = loop.scenes_of(config, 200, SEED, "still") if NIGHTLY else loop.corner_scenes(config, SEED)
    results = loop.run_scenes(config, scenes, jobs=2)
    summary = loop.summarize(results, 0.0)
    missed = [(r.index, round(r.final_distance_m, 2)) for r in results if not r.reached]
    wanted = 0.9 if NIGHTLY else 1.0
    assert summary.success_rate >= wanted, f"{app} reached {summary.reached} of {len(results)}; missed (scene, m): " \
                                           f"{missed}"
    reach = loop.reach_distance(config)
    for result in results:
        if result.reached:
            assert result.final_distance_m <= reach and result.final_distance_m > loop.BALL_RADIUS_M
