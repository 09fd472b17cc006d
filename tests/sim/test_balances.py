# SPDX-License-Identifier: MIT
"""The self-balancing app's closed loop: the RTL, reading the tilt an IMU would send, keeps the simulated
inverted pendulum up for 10 s from a small tilt with the default gains, and without gains it falls. The pendulum
and the serial bytes are checked against hand-computed values and the IMU trace model's format first."""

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


def test_the_robot_stays_up_from_a_small_tilt() -> None:
    result = balance.run_balance(balance.app_parameters(), 0, -2.0)
    assert result.stayed_up, f"fell at {result.fell_at_s} s"
    assert result.simulated_s == pytest.approx(balance.RUN_SECONDS)
    assert result.max_tilt_deg < 5.0


def test_without_gains_it_falls() -> None:
    """The check above can fail: the same loop with KP = KD = 0 drives nothing and the pendulum falls in a second."""
    result = balance.run_balance(balance.app_parameters({"KP": 0, "KD": 0}), 0, 2.0, profiled=False)
    assert not result.stayed_up and result.fell_at_s < 1.0
