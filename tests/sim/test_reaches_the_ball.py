# SPDX-License-Identifier: MIT
"""The closed loop's first promise, as a robot user means it: the follower apps' RTL brings the simulated GoPiGo3 to
rest by the ball, facing it, at the distance its own proximity thresholds imply (loop.StopBand), and it stays
there; it never runs into the ball. The scenes need the whole controller: starts anywhere in view from 0.4 m (the
robot must reverse) out to where the detector still sees the ball, balls that roll or wander and then stop,
distractors of near colours, lighting from 0.6 to 1.3. The suite plays 20 seeded scenes per app, the nightly run
(ROBOBENCH_SWEEP=1) 200; at least 90 % of them reached."""

import os

import pytest

from robobench.sim import loop
from robobench.sim.rtl import app_config

SEED = 2026
NIGHTLY = os.environ.get("ROBOBENCH_SWEEP") == "1"
SCENES = 200 if NIGHTLY else 20


@pytest.mark.parametrize("app", ["follower_1cam", "follower_2cam"])
def test_the_ball_is_reached_and_the_robot_stays_by_it(app: str) -> None:
    config = app_config(app)
    results = loop.run_scenes(config, loop.scenes_of(config, SCENES, SEED), jobs=2)
    summary = loop.summarize(results, 0.0)
    missed = [(r.index, round(r.final_distance_m, 2), round(r.final_bearing_deg, 1)) for r in results if not r.reached]
    assert summary.success_rate >= 0.9, f"{app} reached {summary.reached} of {len(results)}; missed (scene, m, " \
                                        f"deg): {missed}"
    assert not [r.index for r in results if r.collided], "it ran into the ball"
    assert all(r.stayed for r in results if r.reached), "once at rest by the ball, it stays there"
    band = loop.stop_band(config)
    assert all(r.closest_m >= band.closest_m for r in results)
