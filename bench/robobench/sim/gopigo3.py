# SPDX-License-Identifier: MIT
"""The GoPiGo3's side of the SPI link: a chip-select frame as the board's firmware reads it.

The layout is the vendor driver's (PyPI gopigo3 1.1.1, ``spi_transfer_array``): the board's address, a message
type of the driver's SPI_MESSAGE_TYPE, then the arguments. Those the apps send: SET_MOTOR_DPS [address, 14, port,
hi, lo] of the speed in encoder ticks per second (the driver multiplies degrees per second by
MOTOR_TICKS_PER_DEGREE, 2), SET_MOTOR_PWM [address, 10, port, percent] (signed; -128 lets the motor float),
SET_SERVO [address, 9, servo, hi, lo] in microseconds, SET_LED [address, 6, led, red, green, blue]. Ports are
bit masks: MOTOR_LEFT 1, MOTOR_RIGHT 2 (both 3)."""

from __future__ import annotations

from dataclasses import dataclass

ADDRESS = 8
SET_LED, SET_SERVO, SET_MOTOR_PWM, SET_MOTOR_DPS = 6, 9, 10, 14
MOTOR_LEFT, MOTOR_RIGHT = 1, 2
TICKS_PER_DEGREE = 2
LENGTHS = {SET_LED: 6, SET_SERVO: 5, SET_MOTOR_PWM: 4, SET_MOTOR_DPS: 5}
WHEEL_DIAMETER_M = 0.0665  # the driver's WHEEL_DIAMETER, 66.5 mm
WHEEL_BASE_M = 0.117  # the driver's WHEEL_BASE_WIDTH, 117 mm


class MessageError(ValueError):
    """A frame the board would not take."""


@dataclass(frozen=True)
class Command:
    """A decoded message: its type, the port (motor mask, servo or LED number) and the value in the driver's
    units: degrees per second, percent, microseconds, or (red, green, blue)."""

    kind: int
    port: int
    value: int | tuple[int, int, int]


def _signed16(high: int, low: int) -> int:
    value = high << 8 | low
    return value - (1 << 16) if value >> 15 else value


def decode(frame: bytes) -> Command:
    """One chip-select frame, as the board reads it; MessageError names what is wrong."""
    if len(frame) < 2:
        raise MessageError(f"a {len(frame)}-byte frame: too short for an address and a message type")
    if frame[0] != ADDRESS:
        raise MessageError(f"address {frame[0]}, the GoPiGo3 is {ADDRESS}")
    kind = frame[1]
    if kind not in LENGTHS:
        raise MessageError(f"message type {kind}: not one the apps send ({sorted(LENGTHS)})")
    if len(frame) != LENGTHS[kind]:
        raise MessageError(f"message type {kind} has {LENGTHS[kind]} bytes, this frame {len(frame)}: {list(frame)}")
    port = frame[2]
    if kind == SET_MOTOR_DPS:
        return Command(kind, port, _signed16(frame[3], frame[4]) // TICKS_PER_DEGREE)
    if kind == SET_SERVO:
        return Command(kind, port, frame[3] << 8 | frame[4])
    if kind == SET_MOTOR_PWM:
        return Command(kind, port, frame[3] - 256 if frame[3] > 127 else frame[3])
    return Command(kind, port, (frame[3], frame[4], frame[5]))
