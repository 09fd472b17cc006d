# SPDX-License-Identifier: MIT
"""The apps' RTL as Verilator models the closed loop steps: here the followers, a camera frame at a time (the
self-balancing robot's is in balance.py; both are built by :func:`build`).

The model is the apps' own top level (``follower``, with the parameters of the app's ULX3S target) and the
simulation clock stand-in, driven by harness/follower_loop.cpp: Python hands it each camera's frame as sensor
bytes, it plays them on the pins and hands back the GoPiGo3 link's SPI messages. Two liberties, both stated:

- DISPLAY=0: the VGA screen reads the frame buffer and feeds nothing back, so the loop leaves it out (and
  the evaluation it costs every cycle). ``--param DISPLAY=1`` puts it back.
- The sensor scales: the board builds take the OV7670's 640x480 and keep every SCALE-th pixel of every SCALE-th
  line in the FPGA (ov7670_capture); the loop's model takes the sensor's output at the app's frame size, as the
  sensor's own QVGA and QQVGA modes give it (SRC_WIDTH x SRC_HEIGHT the frame, SCALE 1). The rest of the RTL is
  the same and sees the same pixels, so it sends the same messages, which tests/sim/test_harness.py checks against
  the app's own SCALE (``RtlConfig.sensor_scaled=False``); the decimation is the camera benches'. A frame then
  takes a quarter of the cycles at 160x120 and half at 320x240.
- Compressed camera timing: the blanking of :meth:`Timing.small` (the app benches run the capture RTL at it), and,
  at the app's own SCALE, the source lines ov7670_capture drops cut to DROPPED_LINE_BYTES bytes (the capture keeps
  the same pixels, which tests/sim/test_harness.py checks against whole lines). The world still moves a whole
  sensor frame period (FRAME_SECONDS) per frame, so the robot's dynamics are those of the real 30 fps camera.

The model is built once per parameter set (``build/closed_loop/<app>-<key>``, the key a hash of every input),
by default with gcc's profile-guided optimization trained on a few frames: 1.5x faster (41 instead of 27 frames/s
for follower_2cam here), for a second compile.
"""

from __future__ import annotations

import hashlib
import re
import shutil
import struct
import subprocess
import sys
from collections.abc import Callable, Mapping, Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field, replace
from functools import cache
from pathlib import Path
from typing import TypeVar

import numpy as np

from robobench.cores import hdl_include_dirs, hdl_source, hdl_sources, target_parameters
from robobench.errors import RobobenchError
from robobench.lock import holding
from robobench.project import current
from robobench.sim.ov7670 import DATASHEET, RGB444, SOURCE_HEIGHT, SOURCE_WIDTH, Timing, pixel_bytes
from robobench.toolchain.environment import tool_environment, verilator_version

HARNESS = Path(__file__).parent / "harness" / "follower_loop.cpp"
BUILD_ROOT = "closed_loop"  # in the project's build tree
TIMING = Timing.small()
DROPPED_LINE_BYTES = 2
CLK_HZ = 25_000_000
FRAME_SECONDS = DATASHEET.frame_pclks() / CLK_HZ  # the sensor's own frame period at a 25 MHz XCLK: 32 ms
APPS = ("follower_1cam", "follower_2cam", "tracker_3cam")
BOARD_TARGET = "ulx3s_vga"  # the app's parameters are those of its ULX3S build (the VGA one: no define)
LOOP_DEFAULTS = {"DISPLAY": 0}
CFLAGS = "-march=native -fno-stack-protector -fcf-protection=none -fno-plt"  # the model is ours: no hardening
VERILATOR_FLAGS = ("--cc", "--exe", "--build", "-O3", "--x-assign", "fast", "--x-initial", "fast", "--noassert",
                   "-Wno-fatal", "-Wno-lint", "-Wno-style", "-j", "2", "-MAKEFLAGS", "OPT_FAST=-O3 OPT_GLOBAL=-O3")
TRAINING_FRAMES = 12
T, R = TypeVar("T"), TypeVar("R")


@cache
def declared_parameters(verilog: Path) -> dict[str, int | None]:
    """The parameters a top module declares (what ``--param`` may set), with their defaults where those are plain
    numbers (``100``, ``25_000_000``, ``3'b100``)."""
    declared = re.findall(r"^\s*parameter\s+(?:integer\s+|\[[^]]*\]\s*)?(\w+)\s*=\s*([^,\n]+?)\s*,?\s*$",
                          verilog.read_text(), re.M)
    return {name: _number(value) for name, value in declared}


def follower_source() -> Path:
    """follower.v, the camera apps' one top-level module, as the apps' .core files list it."""
    return hdl_source(f"fpga-robotics:apps:{APPS[0]}", "follower.v", BOARD_TARGET)


def follower_parameters() -> dict[str, int | None]:
    return declared_parameters(follower_source())


def check_parameters(overrides: Mapping[str, int], verilog: Path) -> None:
    unknown = sorted(set(overrides) - set(declared_parameters(verilog)))
    if unknown:
        raise RobobenchError(f"{', '.join(unknown)} is not a parameter of {verilog.name} "
                             f"(it declares {', '.join(sorted(declared_parameters(verilog)))})")


def _number(verilog: str) -> int | None:
    plain = re.fullmatch(r"(\d[\d_]*)|\d*'([bdh])([0-9a-fA-F_]+)", verilog.strip())
    if plain is None:
        return None
    if plain.group(1):
        return int(plain.group(1).replace("_", ""))
    return int(plain.group(3).replace("_", ""), {"b": 2, "d": 10, "h": 16}[plain.group(2)])


@dataclass(frozen=True)
class RtlConfig:
    """One app's model: its Verilog parameters, and what the harness needs to know of them."""

    app: str
    parameters: Mapping[str, int] = field(default_factory=dict)  # the app's, as its board target sets them
    profiled: bool = True  # see ModelSpec
    sensor_scaled: bool = True  # the sensor gives the frame size (SCALE 1), not the FPGA (see the module's doc)

    @property
    def cameras(self) -> int:
        return self.parameters["FRONT"] + self.parameters.get("REAR", 0)

    @property
    def scale(self) -> int:
        return self.parameters["SCALE"]

    @property
    def width(self) -> int:
        return self.parameters.get("SRC_WIDTH", SOURCE_WIDTH) // self.scale

    @property
    def height(self) -> int:
        return self.parameters.get("SRC_HEIGHT", SOURCE_HEIGHT) // self.scale

    @property
    def model_parameters(self) -> dict[str, int]:
        """The model's parameters: the app's, with the sensor giving the frame size where ``sensor_scaled``."""
        if not self.sensor_scaled:
            return dict(self.parameters)
        return {**self.parameters, "SRC_WIDTH": self.width, "SRC_HEIGHT": self.height, "SCALE": 1}

    @property
    def harness_scale(self) -> int:
        """How many source pixels and lines the harness plays for each of the frame's."""
        return 1 if self.sensor_scaled else self.scale


def app_config(app: str, overrides: Mapping[str, int] | None = None, profiled: bool = True) -> RtlConfig:
    """The app's parameters as its ULX3S target sets them, the loop's defaults, then ``overrides``."""
    if app not in APPS:
        raise RobobenchError(f"no closed loop for {app!r}; the apps with one are {', '.join(APPS)} and self_balancing")
    declared = target_parameters(f"fpga-robotics:apps:{app}", BOARD_TARGET)
    parameters = {name: int(value["default"]) for name, value in declared.items() if "default" in value}
    check_parameters(overrides or {}, follower_source())
    parameters.update(LOOP_DEFAULTS)
    parameters.update(overrides or {})
    for name, value in list(parameters.items()):  # a default set by hand is the same model: one build serves both
        if "default" not in declared.get(name, {}) and name not in LOOP_DEFAULTS \
                and follower_parameters().get(name) == value:
            del parameters[name]
    if parameters.get("CLK_HZ", CLK_HZ) != CLK_HZ or parameters.get("CLK_IN_HZ", CLK_HZ) != CLK_HZ:
        raise RobobenchError(f"the loop's clock is {CLK_HZ} Hz (the cameras' XCLK); "
                             "CLK_HZ and CLK_IN_HZ cannot change")
    return RtlConfig(app, parameters, profiled)


def harness_arguments(config: RtlConfig, dropped_line_bytes: int = DROPPED_LINE_BYTES) -> list[str]:
    t = TIMING
    return [str(n) for n in (config.cameras, config.width, config.height, config.harness_scale, t.h_blank,
                             t.vsync_lines, t.back_porch_lines, t.front_porch_lines, dropped_line_bytes)]


def training_frames(config: RtlConfig) -> bytes:
    """The frames the instrumented model is profiled on: a red disc crossing a noisy grey picture on each camera."""
    rng = np.random.default_rng(0)
    requests = []
    for step in range(TRAINING_FRAMES):
        frames = []
        for _ in range(config.cameras):
            image = rng.integers(80, 160, size=(config.height, config.width, 3)).astype(np.uint8)
            ys, xs = np.mgrid[0:config.height, 0:config.width]
            cx = config.width * (step + 0.5) / TRAINING_FRAMES
            image[(xs - cx) ** 2 + (ys - config.height / 2) ** 2 <= (config.height / 4) ** 2] = (230, 30, 20)
            frames.append(pixel_bytes(image, RGB444).tobytes())
        requests.append(b"F" + b"".join(frames))
    return b"".join(requests) + b"Q"





@dataclass(frozen=True)
class ModelSpec:
    """A Verilator model for a loop: the app core (its sources), the top module and its parameters, the C++
    harness, and what the profile-guided build trains it on (the harness's arguments and requests)."""

    app: str
    top: str
    parameters: Mapping[str, int]
    harness: Path
    arguments: tuple[str, ...]
    training: Callable[[], bytes]
    profiled: bool = True  # worth its second compile (15 s instead of 6 here) only for a model that runs long

    def sources(self) -> list[Path]:
        return [*hdl_sources(f"fpga-robotics:apps:{self.app}"), *hdl_sources("fpga-robotics:board:direct_clock")]

    def include_dirs(self) -> list[Path]:
        return hdl_include_dirs(f"fpga-robotics:apps:{self.app}")

    def key(self) -> str:
        digest = hashlib.sha256()
        headers = sorted(p for d in self.include_dirs() for p in d.glob("*.vh"))
        for source in [*self.sources(), self.harness, *headers]:
            digest.update(source.name.encode() + b"\0" + source.read_bytes() + b"\0")
        digest.update(repr((self.top, sorted(self.parameters.items()), self.arguments, VERILATOR_FLAGS, CFLAGS,
                            self.profiled, verilator_version())).encode())
        digest.update(self.training())
        return digest.hexdigest()[:16]


def _verilate(spec: ModelSpec, directory: Path, cflags: str, ldflags: str, env: Mapping[str, str]) -> None:
    command = ["verilator", *VERILATOR_FLAGS, "--top-module", spec.top,
               *(f"-G{name}={value}" for name, value in spec.parameters.items()),
               *(f"-I{path}" for path in spec.include_dirs()), *map(str, spec.sources()), str(spec.harness),
               "-o", "loop", "-Mdir", str(directory), "-CFLAGS", cflags]
    if ldflags:
        command += ["-LDFLAGS", ldflags]
    done = subprocess.run(command, capture_output=True, text=True, env=dict(env))
    if done.returncode != 0:
        raise RobobenchError(f"verilator could not build {spec.app}'s loop model:\n"
                             f"{(done.stdout + done.stderr)[-3000:]}")


def build(spec: ModelSpec) -> Path:
    """The harness executable for ``spec``, built (and profiled) on first use, under build/closed_loop/. Where only
    a plain build is asked for and the profiled one exists, that serves: the same model, faster."""
    if not spec.profiled and (faster := _executable(replace(spec, profiled=True))).is_file():
        return faster
    executable = _executable(spec)
    directory = executable.parent
    if executable.is_file():
        return executable
    env = tool_environment()
    with holding(directory, "model build"):
        if executable.is_file():  # another process built it while this one waited
            return executable
        # the first run of an app's loop is otherwise silent for as long as this takes
        print(f"robobench sim: building the {spec.app} model (Verilator, then g++"
              f"{', profiled' if spec.profiled else ''}): about a minute the first time", file=sys.stderr, flush=True)
        objects = directory / "obj"
        shutil.rmtree(objects, ignore_errors=True)
        if spec.profiled:
            _profile(spec, objects, env)
        else:
            _verilate(spec, objects, CFLAGS, "", env)
        staged = directory / ".loop.tmp"
        shutil.copy2(objects / "loop", staged)
        staged.replace(executable)
    return executable


def _executable(spec: ModelSpec) -> Path:
    return current().build / BUILD_ROOT / f"{spec.app}-{spec.key()}" / "model"


def _profile(spec: ModelSpec, objects: Path, env: Mapping[str, str]) -> None:
    """gcc's profile-guided build: an instrumented model runs the training input, then the model is compiled
    again with what it measured."""
    _verilate(spec, objects, f"{CFLAGS} -fprofile-generate", "-fprofile-generate", env)
    trained = subprocess.run([str(objects / "loop"), *spec.arguments], input=spec.training(),
                             capture_output=True)
    if trained.returncode != 0:
        raise RobobenchError(f"the loop model of {spec.app} failed on its training input "
                             f"(exit {trained.returncode}): {trained.stderr.decode(errors='replace')[-2000:]}")
    for stale in (*objects.glob("*.o"), *objects.glob("*.a"), objects / "loop"):
        stale.unlink()
    _verilate(spec, objects, f"{CFLAGS} -fprofile-use -fprofile-correction -Wno-missing-profile", "", env)


def model_spec(config: RtlConfig, dropped_line_bytes: int = DROPPED_LINE_BYTES) -> ModelSpec:
    return ModelSpec(config.app, "follower", config.model_parameters, HARNESS,
                     tuple(harness_arguments(config, dropped_line_bytes)), lambda: training_frames(config),
                     config.profiled)


def build_model(config: RtlConfig) -> Path:
    """The follower loop's executable for ``config``."""
    return build(model_spec(config))


@dataclass(frozen=True)
class StepReport:
    """What one request did: the cycle count before and after, each SPI message with the cycle it ended on, the
    LEDs after."""

    start_cycle: int
    end_cycle: int
    messages: list[tuple[int, bytes]]
    led: int


class HarnessProcess:
    """A running harness (harness/*.cpp): requests go to its stdin, replies come from its stdout, 'Q' stops it."""

    def __init__(self, app: str, executable: Path, arguments: Sequence[str]) -> None:
        self.app = app
        self.process = subprocess.Popen([str(executable), *arguments], stdin=subprocess.PIPE, stdout=subprocess.PIPE)

    def __enter__(self) -> HarnessProcess:
        return self

    def __exit__(self, *_: object) -> None:
        self.close()

    def close(self) -> None:
        if self.process.poll() is None:
            self.process.stdin.write(b"Q")
            self.process.stdin.close()
            self.process.wait()

    def send(self, request: bytes) -> None:
        self.process.stdin.write(request)
        self.process.stdin.flush()

    def read(self, size: int) -> bytes:
        """Exactly ``size`` bytes of the reply; a harness that stopped is an error naming the app and the exit."""
        reply = self.process.stdout.read(size)
        if len(reply) != size:
            raise RobobenchError(f"the loop model of {self.app} stopped (exit {self.process.wait()})")
        return reply


def in_order(items: Sequence[T], play: Callable[[T], R], jobs: int, on_result: Callable[[R], None]) -> list[R]:
    """``play`` on every item, ``jobs`` at a time (each a harness process), the results in the items' order;
    on_result as each is taken."""
    with ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        results = []
        for result in pool.map(play, items):
            on_result(result)
            results.append(result)
        return results


class RtlRobot(HarnessProcess):
    """A running follower loop model: hand it each camera's picture, frame after frame."""

    def __init__(self, config: RtlConfig, dropped_line_bytes: int = DROPPED_LINE_BYTES) -> None:
        super().__init__(config.app, build_model(config), harness_arguments(config, dropped_line_bytes))
        self.config = config
        self.cycles = 0

    def __enter__(self) -> RtlRobot:
        return self

    def frame(self, images: Sequence[np.ndarray]) -> StepReport:
        """Play one frame: ``images`` are the cameras' (height, width, 3) 8-bit RGB pictures, camera 0 first."""
        shape = (self.config.height, self.config.width, 3)
        if len(images) != self.config.cameras or any(image.shape != shape for image in images):
            raise ValueError(f"{self.config.app} needs {self.config.cameras} pictures of shape {shape}")
        fmt = self.config.parameters.get("FORMAT", RGB444)
        return self._request(b"F" + b"".join(pixel_bytes(image, fmt).tobytes() for image in images))

    def idle(self, cycles: int) -> StepReport:
        return self._request(b"I" + struct.pack("<I", cycles))

    def _request(self, request: bytes) -> StepReport:
        self.send(request)
        read = self.read
        end, count = struct.unpack("<QI", read(12))
        messages = []
        for _ in range(count):
            cycle, length = struct.unpack("<QI", read(12))
            messages.append((cycle, read(length)))
        start, self.cycles = self.cycles, end
        return StepReport(start, end, messages, read(1)[0])
