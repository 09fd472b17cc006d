# SPDX-License-Identifier: MIT
"""Only the right controller passes the loop. On the same seeded scenes (starts 0.95 to 1.6 m, 12 s each) where the
follower reaches at least 90 %, a robot that does not steer (K_STEER=0), one that does not drive (K_MAGN=0), one
with its motors swapped left for right, and one with both motors wired the other way round each reach under 30 %;
on scenes that start nearer than the stop band, a drive that cannot turn its wheels backwards runs into the ball
where the right one backs off."""

import pytest

from robobench.sim import loop
from robobench.sim.rtl import app_config
from robobench.sim.world import Faults

APP = "follower_2cam"  # the fastest loop; the law is every follower's
SEED = 7
SCENES = 10
# Starts beyond the stop band (so a robot must drive) and near enough that the right one settles within 12 s.
DISTANCES, TIME_LIMIT_S = (0.95, 1.6), 12.0
NEAR = [(0.4, bearing) for bearing in (-0.9, -0.7, -0.5, -0.3, -0.1, 0.1, 0.3, 0.5, 0.7, 0.9)]  # inside 0.42 m


def rate(results: list[loop.SceneResult]) -> float:
    return loop.summarize(results, 0.0).success_rate


def play(faults: Faults | None = None, near: bool = False, **parameters: int) -> list[loop.SceneResult]:
    config = app_config(APP, parameters, profiled=not parameters)  # a variant runs briefly: one compile will do
    scenes = ([loop.make_scene(config, SEED, k, "still", start=start, faults=faults) for k, start in enumerate(NEAR)]
              if near else loop.scenes_of(config, SCENES, SEED, time_limit_s=TIME_LIMIT_S, faults=faults,
                                          distances=DISTANCES))
    return loop.run_scenes(config, scenes, jobs=2)


def test_wrong_controllers_and_wrong_wiring_fail_where_the_right_one_passes() -> None:
    right = play()
    assert rate(right) >= 0.9, [(r.index, round(r.final_distance_m, 2)) for r in right if not r.reached]
    wrong = {"K_STEER=0": play(K_STEER=0), "K_MAGN=0": play(K_MAGN=0),
             "motors swapped left for right": play(Faults(swapped=True)),
             "both motors reversed": play(Faults(reversed=True))}
    rates = {name: rate(results) for name, results in wrong.items()}
    assert all(value < 0.3 for value in rates.values()), rates


def test_a_drive_that_cannot_reverse_runs_into_a_near_ball() -> None:
    right = play(near=True)
    assert rate(right) >= 0.9 and not any(r.collided for r in right), \
        [(r.index, round(r.final_distance_m, 2), r.collided) for r in right if not r.reached]
    forward_only = play(Faults(no_reverse=True), near=True)
    assert rate(forward_only) < 0.3 and sum(r.collided for r in forward_only) >= 7, \
        [(r.index, r.reached, r.collided) for r in forward_only]


@pytest.mark.parametrize("faults", [Faults(swapped=True), Faults(reversed=True), Faults(no_reverse=True)])
def test_a_fault_changes_what_the_wheels_do(faults: Faults) -> None:
    """The faults themselves, against what the GoPiGo3 would do with one message: the left wheel told 300 dps."""
    from robobench.sim import gopigo3
    from robobench.sim.world import Robot

    robot = Robot(faults=faults)
    robot.command(gopigo3.Command(gopigo3.SET_MOTOR_DPS, gopigo3.MOTOR_LEFT, -300))
    expected = {Faults(swapped=True): [0.0, -300.0], Faults(reversed=True): [300.0, 0.0],
                Faults(no_reverse=True): [300.0, 0.0]}[faults]
    assert robot.target_dps == expected
