# SPDX-License-Identifier: MIT
"""The self-balancing app's closed loop: the RTL, reading the tilt an IMU would send, keeps the simulated
inverted pendulum up for 10 s from tilts of 1 to 4 degrees either way, near where it started; without gains it
falls, with the published PD law alone (no speed loop) it creeps off and falls from 4 degrees, and in a world whose
base tips the pendulum on instead of back it falls: so each check can fail. The pendulum and the serial bytes are
checked against hand-computed values and the IMU trace model's format first."""

import math

import pytest

from models.imu_serial import balancing_trace
from robobench.sim import balance
from robobench.sim.balance import BalanceModel, Pendulum, imu_bytes


def test_the_pendulum_falls_as_the_linear_model_says() -> None:
    """No drive, a small lean: theta(t) = theta0 cosh(sqrt(g / h) t)."""
    model = BalanceModel()
    robot = Pendulum(model, theta=math.radians(0.1))
    robot.advance(0.3, 0.0)
    expected = math.radians(0.1) * math.cosh(math.sqrt(9.81 / model.com_height_m) * 0.3)
    assert robot.theta == pytest.approx(expected, rel=0.01)
    assert robot.x == 0.0


def test_a_full_drive_spins_the_wheels_up_to_top_speed() -> None:
    model = BalanceModel()
    robot = Pendulum(model)
    robot.advance(model.time_constant_s, 1.0)
    top = model.top_speed_rpm * 2 * math.pi / 60
    assert robot.wheel == pytest.approx(top * (1 - math.exp(-1)), rel=0.01)


def test_the_imu_bytes_are_those_of_the_trace_model() -> None:
    """The integer byte, then hundredths rounded, 100 when x.996 rounds up, as models/imu_serial sends them."""
    assert imu_bytes(90.0) == (90, 0)
    assert imu_bytes(12.34) == (12, 34)
    assert imu_bytes(90.996) == (90, 100)
    assert imu_bytes(-3.0) == (0, 0) and imu_bytes(300.0) == (255, 99)
    assert all(0 <= integer <= 255 and 0 <= decimal <= 100 for integer, decimal in balancing_trace(200, 1))


TILTS = [-4.0, -3.0, -2.0, -1.0, 1.0, 2.0, 3.0, 4.0]


def test_the_robot_stays_up_from_tilts_of_1_to_4_degrees_either_way() -> None:
    results = balance.run_balances(balance.app_parameters(), TILTS, 0)
    fallen = [(r.start_tilt_deg, r.fell_at_s) for r in results if not r.stayed_up]
    assert not fallen, f"fell (start tilt, s): {fallen}"
    for result in results:
        assert result.simulated_s == pytest.approx(balance.RUN_SECONDS)
        assert result.max_tilt_deg < abs(result.start_tilt_deg) + 1.0, "it leans no further than it started"
        assert abs(result.travel_m) < 1.0, f"from {result.start_tilt_deg} deg it rolled {result.travel_m:.2f} m"


def test_the_pd_law_alone_creeps_off_and_falls() -> None:
    """The speed loop is what keeps it up: the published PD law alone (SPEED_LOOP=0) leaves the base's speed free."""
    result = balance.run_balance(balance.app_parameters({"SPEED_LOOP": 0}), 0, 4.0, profiled=False)
    assert not result.stayed_up and abs(result.travel_m) > 1.0, (result.fell_at_s, result.travel_m)


def test_without_gains_it_falls() -> None:
    """The same loop with KP = KD = 0 drives nothing and the pendulum falls in a second."""
    result = balance.run_balance(balance.app_parameters({"KP": 0, "KD": 0}), 0, 2.0, profiled=False)
    assert not result.stayed_up and result.fell_at_s < 1.0


def test_with_the_coupling_flipped_it_falls() -> None:
    """A world whose base, accelerating, tips the pendulum on rather than back: the right law fails in it, so the
    sign of the coupling is checked, not assumed."""
    result = balance.run_balance(balance.app_parameters(), 0, 2.0, coupling=-1.0)
    assert not result.stayed_up and result.fell_at_s < 2.0, result.fell_at_s
