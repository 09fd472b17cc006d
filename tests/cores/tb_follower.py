# SPDX-License-Identifier: MIT
"""Smoke test of the follower apps' top level (through tests/cores/hdl/follower_bench.v): camera models play
scenes, a test-side GoPiGo3 SPI decoder reads the wheel and servo commands, and they must do what a robot should:
ball to the right, the left wheel faster; to the left, the reverse; no ball, both stopped; ball close, backwards;
a lost ball's last command held for exactly HOLD_FRAMES frames, then both stopped; the rear camera's ball to the
right turns the servo that way. The LEDs show what the header says (proximity, seen,
configured, the front color), and the color button steps the front color in the documented order."""

from __future__ import annotations

import cocotb
import numpy as np
from bench_parameters import param
from cocotb.clock import Clock
from cocotb.triggers import Combine, Timer
from spi_monitor import decode_frames

from models import ov7670
from models.scenes import _paint_disc

FRONT, REAR, SRC_W, SRC_H, SCALE, SCK_HZ, BUTTON_HZ, HOLD_FRAMES = (
    param(n) for n in ("FRONT", "REAR", "SRC_WIDTH", "SRC_HEIGHT", "SCALE", "SCK_HZ", "BUTTON_HZ", "HOLD_FRAMES"))
CLOCK_NS = 40  # the bench's 25 MHz system clock
# A frame's detection is decided after its last line, so the stop a lost ball's (HOLD_FRAMES + 1)-th empty frame
# causes goes out on the link while the frame after it plays.
RESULT_LATENCY_FRAMES = 1
# The header's color order, as {red, green, blue} codes: red, green, blue, yellow, cyan, magenta, white.
COLOR_ORDER = [0b100, 0b010, 0b001, 0b110, 0b011, 0b101, 0b111]
RED, GREEN = (230, 30, 20), (25, 220, 30)  # the default front and rear colors


def picture(ball: tuple[float, float, float] | None, rgb: tuple[int, int, int] = RED) -> np.ndarray:
    """A grey room with one ball at (x, y) of radius r, in fractions of the frame width."""
    image = np.full((SRC_H, SRC_W, 3), 120, dtype=np.uint8)
    if ball is not None:
        x, y, r = ball
        _paint_disc(image, x * SRC_W, y * SRC_H, r * SRC_W, np.array(rgb, dtype=np.uint8))
    return image


class Robot:
    def __init__(self, dut) -> None:
        self.dut = dut
        cocotb.start_soon(Clock(dut.clk, CLOCK_NS, unit="ns").start())
        self.cameras = [ov7670.Ov7670(*(getattr(dut, f"cam{k}_{pin}") for pin in ("pclk", "play", "length", "busy")),
                                      f"cam{k}.hex", ov7670.RGB444, ov7670.Timing.small(), period_ns=40 + 2 * k)
                        for k in range(FRONT + REAR)]
        for k in range(FRONT + REAR, 3):
            getattr(dut, f"cam{k}_pclk").value = 0
        dut.btn.value = 0
        self.commands: dict[tuple[int, int], int] = {}  # (message type, port) -> last value sent
        self.frames_played = 0
        self.stopped_after: int | None = None  # frames played when both wheels were last commanded to stop
        cocotb.start_soon(decode_frames(dut.spi_sck, dut.spi_mosi, dut.spi_cs_n, SCK_HZ, 10, self.on_frame))

    def on_frame(self, frame: list[int]) -> None:
        assert frame[0] == 8, "GoPiGo3 address"
        if frame[1] in (14, 9):  # SET_MOTOR_DPS (2 * dps), SET_SERVO (us), 16-bit big-endian
            value = frame[3] << 8 | frame[4]
            value = value - (1 << 16) if value >> 15 else value
            moving = self.wheels != (0, 0)
            self.commands[(frame[1], frame[2])] = value // 2 if frame[1] == 14 else value
            if moving and self.wheels == (0, 0):
                self.stopped_after = self.frames_played

    @property
    def leds(self) -> dict[str, int]:
        value = int(self.dut.led.value)
        return {"proximity": value & 7, "seen": value >> 3 & 1, "configured": value >> 4 & 1, "color": value >> 5}

    @property
    def wheels(self) -> tuple[int, int]:
        return self.commands.get((14, 1), 0), self.commands.get((14, 2), 0)

    async def show(self, front: list[np.ndarray], rear: np.ndarray | None = None, frames: int = 3) -> None:
        """Every camera plays its picture for a few frames, then the link has time to send what changed."""
        pictures = front + ([picture(None) if rear is None else rear] if REAR else [])
        for _ in range(frames):
            await Combine(*(cocotb.start_soon(camera.frame(image)) for camera, image in zip(self.cameras, pictures,
                                                                                               strict=True)))
            self.frames_played += 1
        await Timer(600, unit="us")  # a few messages at SCK_HZ


def front_view(ball: tuple[float, float, float] | None) -> list[np.ndarray]:
    """The front cameras' pictures of one ball: x is across the whole front view (two cameras side by side, no
    overlap, split at x = 0.5), y and the radius are in each camera's own frame (the same lens on each)."""
    if FRONT == 1 or ball is None:
        return [picture(ball) for _ in range(FRONT)]
    x, y, r = ball
    return [picture((2 * x - side, y, r)) for side in (0, 1)]


@cocotb.test()
async def follows_the_ball(dut) -> None:
    robot = Robot(dut)
    await robot.show(front_view(None))
    assert robot.wheels == (0, 0), "no ball: stand still"
    assert (robot.leds["proximity"], robot.leds["seen"], robot.leds["color"]) == (0, 0, 0b100), robot.leds
    await robot.show(front_view((0.85, 0.5, 0.08)))
    left, right = robot.wheels
    assert left > right > 0, f"ball far to the right: turn right going forward, got {robot.wheels}"
    assert robot.leds["seen"] == 1 and robot.leds["proximity"] > 0, robot.leds
    await robot.show(front_view((0.15, 0.5, 0.08)))
    left, right = robot.wheels
    assert right > left > 0, f"ball far to the left: turn left going forward, got {robot.wheels}"
    await robot.show(front_view((0.5, 0.5, 0.45)))
    left, right = robot.wheels
    assert left < 0 and right < 0, f"ball close: back off, got {robot.wheels}"
    lost_after = robot.frames_played
    await robot.show(front_view(None), frames=HOLD_FRAMES + RESULT_LATENCY_FRAMES + 2)
    assert robot.wheels == (0, 0), "ball gone: stop"
    held = robot.stopped_after - lost_after - RESULT_LATENCY_FRAMES
    assert held == HOLD_FRAMES, f"the lost ball's command held for {held} empty frames, want HOLD_FRAMES={HOLD_FRAMES}"


@cocotb.test(skip=REAR == 0)
async def turret_turns_toward_the_rear_ball(dut) -> None:
    robot = Robot(dut)
    await robot.show(front_view(None), picture(None))
    # centred: sent once at power-up and unchanged since (the cocotb tests share one power-up)
    assert robot.commands.get((9, 1), 1500) == 1500, "servo centred while the rear sees nothing"
    await robot.show(front_view(None), picture((0.9, 0.5, 0.1), GREEN), frames=4)
    turned = robot.commands[(9, 1)]
    assert turned > 1500, f"rear ball on the right: the servo turns right, got {turned} us"
    await robot.show(front_view(None), picture((0.1, 0.5, 0.1), GREEN), frames=6)
    assert robot.commands[(9, 1)] < turned, "and back toward the left"


@cocotb.test()
async def the_color_button_steps_through_the_colors_in_order(dut) -> None:
    """Seven presses of btn[0] step red, green, blue, yellow, cyan, magenta, white and back to red (the LEDs 7:5
    show it); a press is seen once however long it is held."""
    robot = Robot(dut)
    for _ in range(300):  # LED 4 once the cameras' registers are written (a few ms of SCCB at 100 kHz)
        if robot.leds["configured"]:
            break
        await Timer(100, unit="us")
    assert robot.leds["configured"] == 1, "the cameras are configured within 30 ms of power-up"
    tick_ns = CLOCK_NS * (25_000_000 // BUTTON_HZ)  # the follower's default 25 MHz CLK_HZ, which the bench keeps
    assert robot.leds["color"] == COLOR_ORDER[0], robot.leds
    for step in range(1, len(COLOR_ORDER) + 1):
        dut.btn.value = 1
        await Timer((3 + step % 3) * tick_ns, unit="ns")  # held for 3 to 5 samples: one press
        dut.btn.value = 0
        await Timer(4 * tick_ns, unit="ns")
        want = COLOR_ORDER[step % len(COLOR_ORDER)]
        assert robot.leds["color"] == want, f"press {step}: color {robot.leds['color']:03b}, want {want:03b}"
