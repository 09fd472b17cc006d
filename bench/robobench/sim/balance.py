# SPDX-License-Identifier: MIT
"""The self-balancing robot's closed loop: the app's RTL (self_balancing) under Verilator reads the tilt the IMU
would send over its serial line, and its two MC33926 drives push an inverted pendulum on wheels.

The robot, as parameters (BalanceModel): a point mass at the centre-of-mass height on a wheel axle, the wheels
driven by DC gear motors whose speed follows the bridge's mean output (PWM duty, signed by the direction pin)
through a first-order lag. The base's acceleration tips the pendulum back: theta'' = (g sin theta - a cos theta)
/ h, theta the forward lean. The IMU is read SAMPLE_HZ times a second and reports SETPOINT / 100 - theta in
degrees (upright is the set point; leaning forward reads less), with noise, as the two bytes angle_rx expects.
Mounted so, a forward lean is a positive error in pd_ctrl and a forward drive (dir 1), which is what catches it.

A PD law on the tilt alone leaves the base's speed free: the upright robot creeps, a little faster the longer it
runs (one slow unstable mode of the linearized loop), which the app's speed loop (self_balancing.v) stops; a run
reports how far it travelled as well as whether it stayed up.
"""

from __future__ import annotations

import math
import struct
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field, fields
from pathlib import Path

import numpy as np

from robobench.cores import hdl_source, target_parameters
from robobench.sim.rtl import HarnessProcess, ModelSpec, build, check_parameters, in_order

APP = "self_balancing"
HARNESS = Path(__file__).parent / "harness" / "balance_loop.cpp"
BOARD_TARGET = "alhambra2"
DEFAULTS = {"BAUD": 115_200, "SETPOINT": 9000}  # self_balancing.v's, which the harness and the IMU need to know
RUN_SECONDS = 10.0
FALLEN_DEG = 30.0  # a lean past this is a fall: the pendulum's base cannot catch it back in time
GRAVITY = 9.81


@dataclass(frozen=True)
class BalanceModel:
    com_height_m: float = 0.12
    wheel_radius_m: float = 0.035
    top_speed_rpm: float = 200.0  # the gear motor's no-load speed at full PWM
    time_constant_s: float = 0.05
    sample_hz: int = 200  # the IMU's rate (100 to 200 Hz, docs/algorithms.md part B); see the README for 100
    noise_deg: float = 0.05


@dataclass
class Pendulum:
    model: BalanceModel
    theta: float = 0.0  # forward lean, rad
    rate: float = 0.0
    wheel: float = 0.0  # wheel speed, rad/s
    x: float = 0.0  # the base's travel, m
    coupling: float = 1.0  # the base's acceleration tips the pendulum back; -1, a world where it tips it on (tests)

    def advance(self, seconds: float, drive: float) -> None:
        """Move for ``seconds`` with the bridge's mean output ``drive`` (-1 .. 1)."""
        m = self.model
        steps = max(1, math.ceil(seconds / 0.0005))
        dt = seconds / steps
        top = m.top_speed_rpm * 2 * math.pi / 60
        for _ in range(steps):
            spin_up = (drive * top - self.wheel) / m.time_constant_s
            self.wheel += spin_up * dt
            acceleration = spin_up * m.wheel_radius_m
            self.rate += (GRAVITY * math.sin(self.theta) - self.coupling * acceleration * math.cos(self.theta)) \
                / m.com_height_m * dt
            self.theta += self.rate * dt
            self.x += self.wheel * m.wheel_radius_m * dt


def imu_bytes(angle_deg: float) -> tuple[int, int]:
    """An angle as the IMU's microcontroller sends it: integer byte, then hundredths (100 when x.996 rounds up)."""
    angle_deg = min(max(angle_deg, 0.0), 255.99)
    integer = math.floor(angle_deg)
    return integer, round((angle_deg - integer) * 100)


def app_parameters(overrides: Mapping[str, int] | None = None) -> dict[str, int]:
    check_parameters(overrides or {}, hdl_source(f"fpga-robotics:apps:{APP}", f"{APP}.v", BOARD_TARGET))
    declared = target_parameters(f"fpga-robotics:apps:{APP}", BOARD_TARGET)
    parameters = {**DEFAULTS, **{n: int(v["default"]) for n, v in declared.items() if "default" in v}}
    parameters.update(overrides or {})
    return parameters


def model_spec(parameters: Mapping[str, int], profiled: bool = True) -> ModelSpec:
    arguments = (str(parameters["CLK_HZ"]), str(parameters["BAUD"]))
    period = parameters["CLK_HZ"] // BalanceModel().sample_hz

    def training() -> bytes:
        samples = [imu_bytes(parameters["SETPOINT"] / 100 + 3 * math.sin(k / 10)) for k in range(100)]
        return b"".join(b"S" + bytes(pair) + struct.pack("<I", period) for pair in samples) + b"Q"

    return ModelSpec(APP, APP, dict(parameters), HARNESS, arguments, training, profiled)


@dataclass
class BalanceResult:
    index: int
    start_tilt_deg: float
    stayed_up: bool
    fell_at_s: float | None
    max_tilt_deg: float
    travel_m: float
    simulated_s: float
    wall_s: float
    trace: list[tuple[float, float]] = field(repr=False, default_factory=list)  # (t, lean in degrees)

    def summary(self) -> dict[str, object]:
        return {f.name: getattr(self, f.name) for f in fields(self) if f.repr}  # the trace is repr=False


class BalanceRtl(HarnessProcess):
    """A running self_balancing model: one IMU sample in, the two bridges' mean outputs over its period out."""

    def __init__(self, parameters: Mapping[str, int], sample_hz: int, profiled: bool = True) -> None:
        spec = model_spec(parameters, profiled)
        super().__init__(APP, build(spec), spec.arguments)
        self.period = parameters["CLK_HZ"] // sample_hz

    def sample(self, angle_deg: float) -> tuple[float, float]:
        self.send(b"S" + bytes(imu_bytes(angle_deg)) + struct.pack("<I", self.period))
        _, left, right, _ = struct.unpack("<QqqB", self.read(25))
        return left / self.period, right / self.period


def start_tilts(count: int, seed: int) -> list[float]:
    """Seeded small start tilts: 1 to 5 degrees either way."""
    rng = np.random.default_rng(seed)
    return [float(rng.choice([-1, 1]) * rng.uniform(1.0, 5.0)) for _ in range(count)]


def run_balances(parameters: Mapping[str, int], tilts: list[float], seed: int, jobs: int = 2,
                 on_result: Callable[[BalanceResult], None] = lambda _: None,
                 model: BalanceModel | None = None, seconds: float = RUN_SECONDS) -> list[BalanceResult]:
    """One run of ``seconds`` per start tilt, ``jobs`` at a time, in order."""
    build(model_spec(parameters))  # once, before the runs start in parallel
    return in_order(range(len(tilts)), lambda k: run_balance(parameters, k, tilts[k], seconds, seed, model), jobs,
                    on_result)


def run_balance(parameters: Mapping[str, int], index: int, start_tilt_deg: float, seconds: float = RUN_SECONDS,
                seed: int = 0, model: BalanceModel | None = None, profiled: bool = True,
                coupling: float = 1.0) -> BalanceResult:
    model = model or BalanceModel()
    rng = np.random.default_rng([seed, index])
    robot = Pendulum(model, theta=math.radians(start_tilt_deg), coupling=coupling)
    dt = 1 / model.sample_hz
    trace, fell_at, start = [], None, time.perf_counter()
    with BalanceRtl(parameters, model.sample_hz, profiled) as rtl:
        for k in range(round(seconds * model.sample_hz)):
            lean = math.degrees(robot.theta)
            left, right = rtl.sample(parameters["SETPOINT"] / 100 - lean + rng.normal(0, model.noise_deg))
            robot.advance(dt, (left + right) / 2)
            trace.append(((k + 1) * dt, math.degrees(robot.theta)))
            if abs(trace[-1][1]) > FALLEN_DEG:
                fell_at = trace[-1][0]
                break
    return BalanceResult(index, start_tilt_deg, fell_at is None, fell_at, max(abs(t[1]) for t in trace), robot.x,
                         trace[-1][0], time.perf_counter() - start, trace)
