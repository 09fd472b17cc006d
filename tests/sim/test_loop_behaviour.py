# SPDX-License-Identifier: MIT
"""What else a robot user expects of the closed loop: a ball out of view is not chased, a moving ball is
followed, the tracker's turret keeps the rear ball centred, and the turret turned the wrong way fails that.
(Controllers and wiring that are wrong for reaching the ball: test_wrong_controllers.py.)"""

from robobench.sim import loop
from robobench.sim.rtl import app_config

SEED = 11
REAR_BEARING_BOUND_DEG = 5.0  # the turret's mean absolute error on a ball rolling across at 12 cm/s


NEAR = (0.95, 1.3)  # starts a little beyond the stop band: the behaviour, not the long approach, is the point


def play(app: str, kind: str, scenes: int, time_limit_s: float | None = None, stop_when_reached: bool = True,
         **parameters: int):
    config = app_config(app, parameters, profiled=not parameters)  # a variant runs briefly: one compile will do
    chosen = loop.scenes_of(config, scenes, SEED, kind, time_limit_s=time_limit_s, distances=NEAR)
    return loop.run_scenes(config, chosen, jobs=2, stop_when_reached=stop_when_reached)


def test_a_ball_behind_the_robot_is_not_chased() -> None:
    for result in play("follower_2cam", "behind", 2, time_limit_s=3.0):
        assert not result.reached
        assert result.travelled_m < 0.01, f"scene {result.index}: moved {result.travelled_m:.3f} m"


def test_a_moving_ball_is_followed() -> None:
    """A ball rolling across leaves a robot that does not turn within a few seconds; the follower keeps it in view
    and, once it has stopped, comes to rest by it."""
    config = app_config("follower_2cam")
    band = loop.stop_band(config)
    for result in play("follower_2cam", "line", 2, time_limit_s=10.0, stop_when_reached=False):
        assert result.in_view_share >= 0.95, f"scene {result.index}: in view {result.in_view_share:.0%} of the time"
        assert result.reached and band.near_m <= result.final_distance_m <= band.far_m, \
            (result.index, result.final_distance_m)


def test_the_turret_keeps_the_rear_ball_centred_while_the_front_follows() -> None:
    results = play("tracker_3cam", "still", 2, time_limit_s=5.0, stop_when_reached=False)
    assert all(r.in_view_share >= 0.95 for r in results), [r.in_view_share for r in results]
    errors = [r.rear_bearing_error_deg for r in results]
    assert max(errors) < REAR_BEARING_BOUND_DEG, errors


def test_the_turret_turned_the_wrong_way_fails_that() -> None:
    """The check above is not blind: the servo turned the wrong way through a parameter misses it threefold."""
    results = play("tracker_3cam", "still", 2, time_limit_s=4.0, SERVO_DIRECTION=-1)
    assert min(r.rear_bearing_error_deg for r in results) > 3 * REAR_BEARING_BOUND_DEG
