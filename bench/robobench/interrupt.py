# SPDX-License-Identifier: MIT
"""Ctrl-C and SIGTERM: a command stops its children (each with the processes it started) and ends in one line.

Every child process a command starts for long work (a build's fusesoc, a closed loop's model) goes through
:func:`call` or :func:`started`, which register it. The command line's signal handler (:func:`handling`) stops them
all at once and raises KeyboardInterrupt in the main thread; a worker thread whose child was stopped, or that would
start one after the stop, gets :class:`Stopped`, so no build is taken for finished because its child said 0 (fusesoc
exits 0 on Ctrl-C). fusesoc's own SIGINT handler is replaced for as long as the command runs.
"""

from __future__ import annotations

import os
import signal
import subprocess
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager, suppress
from pathlib import Path

GRACE_SECONDS = 5.0  # a stopped child's time to end on SIGTERM before SIGKILL

_stop = threading.Event()
_children: set[subprocess.Popen] = set()
_lock = threading.Lock()


class Stopped(Exception):
    """A child was stopped, or would have been started after the stop: its work is discarded."""


class NotStarted(Stopped):
    """Work that a stop came before: it never began."""


def requested() -> bool:
    return _stop.is_set()


def check(begun: bool = True) -> None:
    """Raise Stopped once a stop was asked for (NotStarted for work that has not ``begun``)."""
    if _stop.is_set():
        raise Stopped("interrupted") if begun else NotStarted("interrupted")


@contextmanager
def started(command: list[str], **popen: object) -> Iterator[subprocess.Popen]:
    """``subprocess.Popen(command, **popen)``, registered so that a stop ends it with its descendants."""
    with _lock:
        check()
        child = subprocess.Popen(command, **popen)  # type: ignore[call-overload]
        _children.add(child)
    try:
        yield child
    finally:
        with _lock:
            _children.discard(child)
        if child.poll() is None:  # left early (an error in the caller): the child must not outlive it
            _end(child.pid)
            child.wait()


def call(command: list[str], **popen: object) -> int:
    """:func:`subprocess.call` for long work: its exit status, or Stopped if it was stopped (whatever it said)."""
    with started(command, **popen) as child:
        status = child.wait()
    check()
    return status


def _descendants(pid: int) -> list[int]:
    """``pid``'s descendants, children first, from /proc (Linux); none where there is no /proc."""
    parents: dict[int, list[int]] = {}
    for entry in Path("/proc").glob("[0-9]*"):
        try:
            stat = (entry / "stat").read_text()
        except OSError:
            continue
        parent = int(stat[stat.rindex(")") + 2:].split()[1])  # the field after the state, past the name
        parents.setdefault(parent, []).append(int(entry.name))
    found, frontier = [], [pid]
    while frontier:
        children = [child for parent in frontier for child in parents.get(parent, [])]
        found += children
        frontier = children
    return found


def _signal(pids: list[int], number: int) -> None:
    for pid in pids:
        with suppress(ProcessLookupError, PermissionError):
            os.kill(pid, number)


def _end(pid: int) -> None:
    """SIGTERM to ``pid`` and its descendants, SIGKILL to what is left after the grace time."""
    tree = [pid, *_descendants(pid)]
    _signal(tree, signal.SIGTERM)
    deadline = time.monotonic() + GRACE_SECONDS
    while time.monotonic() < deadline and any(_alive(p) for p in tree):
        time.sleep(0.05)
    _signal([p for p in tree if _alive(p)], signal.SIGKILL)


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return False
    return state[state.rindex(")") + 2] != "Z"  # a zombie has ended: its parent has yet to wait for it


def stop() -> None:
    """Stop every registered child and its descendants; later :func:`check` calls raise Stopped."""
    _stop.set()
    with _lock:
        children = list(_children)
    for child in children:
        if child.poll() is None:
            _end(child.pid)


def _handler(number: int, _frame: object) -> None:
    signal.signal(number, signal.SIG_IGN)  # a second Ctrl-C while the children are stopped changes nothing
    stop()
    raise KeyboardInterrupt


@contextmanager
def handling() -> Iterator[None]:
    """SIGINT and SIGTERM stop the children and raise KeyboardInterrupt, for the block (in the main thread)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    before = {number: signal.getsignal(number) for number in (signal.SIGINT, signal.SIGTERM)}
    _stop.clear()
    for number in before:
        signal.signal(number, _handler)
    try:
        yield
    finally:
        for number, handler in before.items():
            signal.signal(number, handler)


@contextmanager
def deferred() -> Iterator[None]:
    """SIGINT and SIGTERM held back for the block (a commit of files that must land together), then delivered."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    numbers = {signal.SIGINT, signal.SIGTERM}
    signal.pthread_sigmask(signal.SIG_BLOCK, numbers)
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_UNBLOCK, numbers)


class Interrupted(KeyboardInterrupt):
    """A command stopped by Ctrl-C or SIGTERM, and what it finished and kept (the command line's one line)."""
