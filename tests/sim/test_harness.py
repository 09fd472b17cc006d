# SPDX-License-Identifier: MIT
"""The closed loop's parts against independent references: the GoPiGo3 messages against the vendor driver's own
bytes, the drive against hand-computed kinematics, the compressed camera timing against whole sensor lines, and
the command line."""

import json
import math
from dataclasses import replace

import imageio.v3 as iio
import numpy as np
import pandas as pd
import pytest

from models import gopigo3_driver as driver
from robobench.cli import main
from robobench.sim import gopigo3, loop
from robobench.sim.gopigo3 import Command, MessageError, decode
from robobench.sim.rtl import FRAME_SECONDS, RtlRobot, app_config
from robobench.sim.world import DriveModel, Robot

MOTOR_LEFT, MOTOR_RIGHT = driver.DRIVER.MOTOR_LEFT, driver.DRIVER.MOTOR_RIGHT


@pytest.mark.parametrize("dps", [-1000, -75, -1, 0, 1, 125, 999])
def test_a_wheel_speed_reads_as_the_driver_sent_it(dps: int) -> None:
    assert decode(bytes(driver.set_motor_dps(MOTOR_LEFT, dps))) == Command(gopigo3.SET_MOTOR_DPS, 1, dps)
    assert decode(bytes(driver.set_motor_dps(MOTOR_RIGHT, dps))) == Command(gopigo3.SET_MOTOR_DPS, 2, dps)


def test_powers_servos_and_leds_read_as_the_driver_sent_them() -> None:
    for power in (-128, -100, -1, 0, 55, 100):
        assert decode(bytes(driver.set_motor_power(MOTOR_RIGHT, power))) == Command(gopigo3.SET_MOTOR_PWM, 2, power)
    for us in (500, 1000, 1500, 2000, 2500):
        assert decode(bytes(driver.set_servo(driver.DRIVER.SERVO_1, us))) == Command(gopigo3.SET_SERVO, 1, us)
    led = driver.set_led(driver.DRIVER.LED_EYE_LEFT, 255, 0, 10)
    assert decode(bytes(led)) == Command(gopigo3.SET_LED, driver.DRIVER.LED_EYE_LEFT, (255, 0, 10))


def test_the_drive_has_the_drivers_dimensions() -> None:
    assert gopigo3.WHEEL_DIAMETER_M == driver.DRIVER.WHEEL_DIAMETER / 1000
    assert gopigo3.WHEEL_BASE_M == driver.DRIVER.WHEEL_BASE_WIDTH / 1000
    assert gopigo3.TICKS_PER_DEGREE == driver.DRIVER.MOTOR_TICKS_PER_DEGREE


@pytest.mark.parametrize(("frame", "says"), [(b"\x07\x0e\x01\x00\x00", "address 7"),
                                             (b"\x08\x0e\x01\x00", "type 14 has 5 bytes"),
                                             (b"\x08\x63\x01", "message type 99"), (b"\x08", "too short")])
def test_a_frame_the_board_would_not_take_says_why(frame: bytes, says: str) -> None:
    with pytest.raises(MessageError, match=says):
        decode(frame)


def test_the_robot_drives_and_turns_as_the_kinematics_say() -> None:
    tau, seconds = 0.1, 3.0
    robot = Robot(drive=DriveModel(time_constant_s=tau))
    for port in (MOTOR_LEFT, MOTOR_RIGHT):
        robot.command(decode(bytes(driver.set_motor_dps(port, 360))))  # one wheel turn a second
    robot.advance(seconds)
    speed = math.pi * 0.0665  # m/s
    assert robot.x == pytest.approx(speed * (seconds - tau * (1 - math.exp(-seconds / tau))), rel=1e-4)
    assert robot.y == pytest.approx(0.0, abs=1e-12)
    spin = Robot(drive=DriveModel(time_constant_s=tau))
    spin.command(decode(bytes(driver.set_motor_dps(MOTOR_LEFT, -180))))
    spin.command(decode(bytes(driver.set_motor_dps(MOTOR_RIGHT, 180))))
    spin.advance(seconds)
    rate = 2 * (speed / 2) / 0.117  # rad/s: the wheels' speed difference over the wheel base
    assert spin.heading == pytest.approx(rate * (seconds - tau * (1 - math.exp(-seconds / tau))), rel=1e-4)
    assert math.hypot(spin.x, spin.y) == pytest.approx(0.0, abs=1e-9)


def moving_ball_frames(config) -> list[list[np.ndarray]]:
    """Six frames of noisy grey with a red ball that crosses the cameras, then none."""
    rng = np.random.default_rng(5)
    frames = []
    for x in (0.1, 0.3, 0.45, 0.55, 0.8, None):
        pictures = [np.clip(rng.normal(120, 15, (config.height, config.width, 3)), 0, 255).astype(np.uint8)
                    for _ in range(config.cameras)]
        if x is not None:
            camera, u = (0, x * 2) if x < 0.5 else (1, x * 2 - 1)
            ys, xs = np.ogrid[0:config.height, 0:config.width]
            pictures[camera][(xs - u * config.width) ** 2 + (ys - 60) ** 2 <= 25 ** 2] = (230, 30, 20)
        frames.append(pictures)
    return frames


def commands(config, frames: list[list[np.ndarray]], dropped_line_bytes: int = 2) -> list[bytes]:
    """Every message, in order (the frames' ends fall at other moments, so the frame a message lands in may
    differ), after a millisecond more for the last one."""
    with RtlRobot(config, dropped_line_bytes) as rtl:
        reports = [rtl.frame(pictures) for pictures in frames] + [rtl.idle(25_000)]
    return [message for report in reports for _, message in report.messages]


def test_the_compressed_camera_timing_gives_the_rtl_the_same_pictures() -> None:
    """At the app's own SCALE the loop cuts the source lines the capture drops to two bytes: the RTL's commands must
    be those it sends when every line comes whole (a wrong guess of which lines it keeps would blank the picture)."""
    config = replace(app_config("follower_2cam"), sensor_scaled=False, profiled=False)
    frames = moving_ball_frames(config)
    compressed, whole = commands(config, frames, 2), commands(config, frames, 0)
    assert compressed == whole
    speeds = [decode(m).value for m in compressed if decode(m).kind == gopigo3.SET_MOTOR_DPS]
    assert len(set(speeds)) > 3, f"the pictures should have moved the wheels: {speeds}"


def test_the_sensor_scaled_model_sends_what_the_apps_own_scale_sends() -> None:
    """The loop's model takes the frame at its size from the sensor (SCALE 1) where the board builds decimate
    640x480 in the FPGA: the same frames must give the same messages."""
    config = app_config("follower_2cam")
    frames = moving_ball_frames(config)
    scaled = commands(config, frames)
    assert scaled == commands(replace(config, sensor_scaled=False, profiled=False), frames)
    assert len({decode(m).value for m in scaled if decode(m).kind == gopigo3.SET_MOTOR_DPS}) > 3


def test_messages_arrive_within_the_frame_they_are_applied_in() -> None:
    config = app_config("follower_1cam")
    with RtlRobot(config) as rtl:
        report = rtl.frame([np.full((config.height, config.width, 3), 120, np.uint8)])
    assert report.messages, "the power-up messages"
    assert (report.end_cycle - report.start_cycle) / 25e6 < FRAME_SECONDS


def test_robobench_sim_prints_scenes_and_a_summary(tmp_path, capsys) -> None:
    video = tmp_path / "scene0.gif"
    assert main(["sim", "follower_2cam", "--scenes", "2", "--seed", "3", "--json", "--reports", str(tmp_path),
                 "--video", str(video)]) == 0
    lines = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    scenes, summary = [line["scene"] for line in lines[:-1]], lines[-1]
    assert [s["index"] for s in scenes] == [0, 1]
    assert summary["summary"]["scenes"] == 2
    assert summary["summary"]["reached"] == sum(s["reached"] for s in scenes)
    band = loop.stop_band(app_config("follower_2cam"))
    assert summary["band"] == {"near_m": band.near_m, "far_m": band.far_m, "facing_rad": band.facing_rad,
                               "closest_m": band.closest_m}
    assert sorted(p.name for p in tmp_path.iterdir()) == ["scene0.gif", "sim"]
    assert sorted(p.name for p in (tmp_path / "sim").iterdir()) == ["follower_2cam_mixed_trajectories.png",
                                                                  "follower_2cam_mixed_trajectories.svg"]
    animation = iio.imread(video, index=None)
    assert len(animation) == math.ceil(scenes[0]["frames"] / 3)  # every third camera frame


@pytest.mark.parametrize(("arguments", "says"), [
    (["--param", "K_STEER"], "expected NAME=VALUE"),
    (["--param", "NO_SUCH=1"], "NO_SUCH is not a parameter of follower.v"),
    (["--kind", "bouncing"], "one of still, line, random, mixed, behind"),
    (["--world", "bogus=1"], "NAME one of time_constant_s, limit_dps, servo_dps"),
    (["--sweep", "K_STEER=1,x"], "expected NAME=V1,V2,..."),
    (["--sweep", "A=1", "--sweep", "B=1", "--sweep", "C=1"], "one or two parameters"),
])
def test_robobench_sim_says_what_is_wrong(arguments: list[str], says: str, capsys) -> None:
    assert main(["sim", "follower_2cam", *arguments]) == 2
    assert says in capsys.readouterr().err


def test_a_self_balancing_parameter_is_checked_too(capsys) -> None:
    assert main(["sim", "self_balancing", "--param", "K_STEER=1"]) == 2
    assert "K_STEER is not a parameter of self_balancing.v (it declares BAUD, CLK_HZ" in capsys.readouterr().err


def test_a_sweep_compares_the_points_on_the_same_scenes(tmp_path, capsys) -> None:
    """Steering the wrong way and the right way over the same seeded scenes: the CSV has both points, and the right
    way reaches more often."""
    assert main(["sim", "follower_2cam", "--scenes", "2", "--seed", str(11), "--sweep", "K_STEER=-25,25",
                 "--time-limit", "5", "--reports", str(tmp_path)]) == 0
    table = pd.read_csv(tmp_path / "sim" / "follower_2cam_mixed_sweep_K_STEER.csv")
    assert table["K_STEER"].tolist() == [-25, 25] and table["scenes"].tolist() == [2, 2]
    assert table.loc[1, "success_rate"] > table.loc[0, "success_rate"]
    assert (tmp_path / "sim" / "follower_2cam_mixed_sweep_K_STEER.svg").is_file()
    assert "K_STEER=25: reached" in capsys.readouterr().out


def test_a_time_limit_stops_a_scene_not_reached(tmp_path, capsys) -> None:
    assert main(["sim", "follower_2cam", "--scenes", "1", "--kind", "behind", "--time-limit", "0.5", "--json",
                 "--reports", str(tmp_path)]) == 0
    scene = json.loads(capsys.readouterr().out.splitlines()[0])["scene"]
    assert not scene["reached"] and 0.5 <= scene["simulated_s"] < 0.5 + FRAME_SECONDS
