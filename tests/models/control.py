# SPDX-License-Identifier: MIT
"""Reference models of the decision cores, written from the laws in docs/algorithms.md and the modules' stated
choices (not from the RTL): the centroid offset, the follower's motor law, the pan servo, the PD law."""

from __future__ import annotations

from dataclasses import dataclass, field


def centroid_offset(centroid: int) -> int:
    """c = lowest + highest set bit - 7 (bit 0 the leftmost bin); 0 for no bit."""
    bits = [k for k in range(8) if centroid >> k & 1]
    return bits[0] + bits[-1] - 7 if bits else 0


def clamp(value: int, low: int, high: int) -> int:
    return max(low, min(high, value))


def motor_law(proximity: int, centroid: int, k_magn: int, k_steer: int, limit: int) -> tuple[int, int]:
    """(v_left, v_right) of Eq. 1 and 2, saturated to +-limit; both 0 without an object."""
    if proximity == 0:
        return 0, 0
    magnitude = k_magn * (5 - proximity)
    steering = k_steer * centroid_offset(centroid)
    return clamp(magnitude + steering, -limit, limit), clamp(magnitude - steering, -limit, limit)


@dataclass
class MotorController:
    """The law with the lost-object hold: a proximity-0 result reuses the last detection hold_frames times."""

    k_magn: int
    k_steer: int
    limit: int
    hold_frames: int
    held: tuple[int, int] = (0, 0)
    lost: int = 0

    def step(self, proximity: int, centroid: int) -> tuple[int, int]:
        if proximity:
            self.held, self.lost = (proximity, centroid), 0
            return motor_law(proximity, centroid, self.k_magn, self.k_steer, self.limit)
        if self.lost < self.hold_frames:
            self.lost += 1
            return motor_law(*self.held, self.k_magn, self.k_steer, self.limit)
        return 0, 0


@dataclass
class ServoPan:
    """Pulse width in us: turns gain * c per frame, clamped to center +- range; sweeps search_us per frame while
    the object is lost, first toward where the object last pulled it, reversing at each limit."""

    center_us: int = 1500
    range_us: int = 500
    gain: int = 8
    search_us: int = 0
    position: int = 0
    sweep_right: bool = True
    history: list[int] = field(default_factory=list)

    def step(self, centroid: int) -> int:
        if centroid:
            step = self.gain * centroid_offset(centroid)
            if step:
                self.sweep_right = step > 0
        else:
            step = self.search_us if self.sweep_right else -self.search_us
            if self.position + step > self.range_us:
                self.sweep_right = False
            elif self.position + step < -self.range_us:
                self.sweep_right = True
        self.position = clamp(self.position + step, -self.range_us, self.range_us)
        return self.center_us + self.position


def pd_law(angles: list[tuple[int, int]], setpoint: int, kp: int, kd: int, shift: int, limit: int) -> list[int]:
    """u per sample: e = setpoint - (int * 100 + dec); (kp * e + kd * (e - e_prev)) // 2**shift, saturated;
    the first sample has no D term."""
    outputs, previous = [], None
    for integer, decimal in angles:
        error = setpoint - (integer * 100 + decimal)
        change = 0 if previous is None else error - previous
        outputs.append(clamp((kp * error + kd * change) >> shift, -limit, limit))
        previous = error
    return outputs


def balance_law(angles: list[tuple[int, int]], setpoint: int, kp: int, kd: int, shift: int, limit: int,
                speed_shift: int, lean_shift: int, speed_loop: bool = True) -> list[int]:
    """u per sample of the self-balancing app (its header): the PD law on e = setpoint' - angle, where setpoint' is
    setpoint + (speed >> lean_shift) with speed the drive's exponential average over 2**speed_shift samples (kept
    with speed_shift fraction bits, updated by each u after it is computed); e_prev is the previous sample's e, its
    own setpoint' included. Without the speed loop, pd_law."""
    outputs, previous, speed_sum = [], None, 0
    for integer, decimal in angles:
        speed = speed_sum >> speed_shift
        target = setpoint + ((speed >> lean_shift) if speed_loop else 0)
        error = target - (integer * 100 + decimal)
        change = 0 if previous is None else error - previous
        u = clamp((kp * error + kd * change) >> shift, -limit, limit)
        outputs.append(u)
        previous = error
        speed_sum += u - speed
    return outputs

