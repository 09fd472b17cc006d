# SPDX-License-Identifier: MIT
"""Every option of every command, given its edge values (zero, negative, not a number, empty, a directory where a
file goes, a name that is none), either works or ends in exit 2 with one line: never a traceback, never a
half-written file outside the test's directory. The nonsense the issue found is refused by name; a closed pipe
ends quietly."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import FIXTURES
from repository import REPOSITORY
from robobench.cli import main, parser

EDGES = {  # what each kind of option is given
    "count": ["0", "-1", "2.5", "x", ""],
    "number": ["0", "-5", "nan", "inf", "x", ""],
    "path": ["", "{tmp}", "{tmp}/no/such/dir/x"],
    "name": ["", "nosuch", "-x"],
    "setting": ["", "x", "K_STEER=", "=1", "K_STEER=1,2"],
}
SETTINGS = {"--param", "--world", "--sweep"}


def bases(tmp: Path, led_demo: Path) -> dict[str, list[str]]:
    """A cheap successful command line of each command, in the test's own directories."""
    reports, other = tmp / "reports", tmp / "other"
    return {
        "env": ["env"],
        "run": ["run", "--core", "pwm", "--target", "synth_ecp5", "--results-only", "--reports", str(reports)],
        "plan": ["plan"],
        "parse": ["parse", str(FIXTURES / "icetime")],
        "import": ["import", str(led_demo), "--design", "pwm_leds", "--target", "ulx3s", "--reports", str(other)],
        "goals": ["goals", "--reports", str(reports)],
        "regress": ["regress", "--reports", str(reports)],
        "merge": ["merge", str(reports / "results.csv"), "--reports", str(other)],
        "tables": ["tables", "--reports", str(reports)],
        "report": ["report", "--reports", str(reports)],
        "sim": ["sim", "follower_1cam", "--scenes", "1", "--time-limit", "0.05", "--reports", str(other)],
        "program": ["program", "pwm_leds", "--target", "ulx3s", "--dry-run"],
    }


def options() -> list[tuple[str, str, str, int]]:
    """(command, option, kind, how many values) of every option of every command, from the parser itself."""
    found = []
    for command, sub in parser()._subparsers._group_actions[0].choices.items():
        for action in sub._actions:
            if not action.option_strings or action.dest == "help":
                continue
            option = action.option_strings[-1]
            if action.nargs == 0:
                found.append((command, option, "flag", 0))
                continue
            name = getattr(action.type, "__name__", "")
            kind = ("setting" if option in SETTINGS else "count" if "whole number" in name else
                    "number" if "number" in name else "path" if "path" in name or "file" in name or
                    "directory" in name else "name")
            found.append((command, option, kind, action.nargs if isinstance(action.nargs, int) else 1))
    return found


CASES = [(command, option, value) for command, option, kind, _ in options()
         for value in (EDGES.get(kind) or [None])]


def with_option(base: list[str], option: str, value: str | None, count: int) -> list[str]:
    """``base`` with ``option`` set to ``value`` (replacing it where the base sets it)."""
    words = list(base)
    if option in words:
        at = words.index(option)
        del words[at:at + 1 + count]
    if value is None:
        return [*words, option]
    if count == 1:
        return [*words, f"{option}={value}"]  # "=" so that "-1" is a value, not an option
    return [*words, option, *[value] * count]


@pytest.fixture(scope="module")
def workplace(tmp_path_factory, led_demo_build) -> tuple[Path, dict[str, list[str]]]:
    tmp = tmp_path_factory.mktemp("bad_input")
    reports = tmp / "reports"
    reports.mkdir()
    for name in ("results.csv", "builds.csv", "store.csv", "store_reuses.csv"):
        shutil.copy(REPOSITORY / "reports" / name, reports / name)
    shutil.copytree(REPOSITORY / "reports" / "baseline", reports / "baseline")
    return tmp, bases(tmp, led_demo_build.spec.directory)


def tracked_state() -> str:
    return subprocess.run(["git", "status", "--porcelain"], cwd=REPOSITORY, capture_output=True, text=True,
                          check=True).stdout


def outcome(argv: list[str], capsys) -> tuple[int, str]:
    try:
        status = main(argv)
    except SystemExit as ended:  # argparse's own exits (a usage error, --help)
        status = ended.code if isinstance(ended.code, int) else 2
    return status, capsys.readouterr().err


@pytest.mark.parametrize(("command", "option", "value"), CASES, ids=[f"{c} {o}={v!r}" for c, o, v in CASES])
def test_an_edge_value_works_or_is_one_line(command: str, option: str, value: str | None, workplace, capsys,
                                             monkeypatch) -> None:
    tmp, base = workplace
    monkeypatch.chdir(tmp)  # a relative path an option names lands here, not in the repository
    count = next(n for c, o, _, n in options() if (c, o) == (command, option))
    before = tracked_state()
    argv = ["--project", str(REPOSITORY), *with_option(base[command], option,
                                                        None if value is None else value.format(tmp=tmp), count)]
    status, err = outcome(argv, capsys)
    assert "Traceback" not in err, err
    assert status in (0, 1, 2), (status, err)
    if status == 2:
        said = [line for line in err.splitlines() if not line.startswith("note: ")]
        assert len(said) == 1 and said[0].startswith("robobench"), err
    assert tracked_state() == before, f"{argv} changed the repository"


@pytest.mark.parametrize(("argv", "says"), [
    (["run", "--list", "-j", "0"], "robobench run: argument -j/--jobs: expected a whole number of at least 1, found 0"),
    (["run", "--list", "-j=-1"], "robobench run: argument -j/--jobs: expected a whole number of at least 1, found -1"),
    (["regress", "--summary", "/no/such/dir/x.md"], "robobench: --summary /no/such/dir/x.md: no directory"),
    (["sim", "follower_1cam", "--time-limit=-5"], "robobench sim: argument --time-limit: expected a number above 0"),
    (["sim", "follower_1cam", "--lighting=-1"], "robobench sim: argument --lighting: expected a number above 0"),
    (["sim", "follower_1cam", "-j", "0"], "robobench sim: argument -j/--jobs: expected a whole number of at least 1"),
    (["sim", "follower_2cam", "--sweep", "K_STEER=1,2", "--param", "K_STEER=5"],
     "robobench: --sweep and --param both set K_STEER"),
    (["program", "nosuchapp", "--target", "ulx3s", "--dry-run"], "robobench: nosuchapp: no such design in the matrix"),
    (["program", "pwm_leds", "--target", "ulx3s_nosuch", "--dry-run"], "robobench: pwm_leds --target ulx3s_nosuch: "
                                                                       "no such target of pwm_leds"),
    (["run", "--list", "--cores-root", "/nonexistent"], "robobench: --cores-root /nonexistent: no such directory"),
    (["run", "--list", "--rebuild"], "robobench: --list only lists the builds; it builds nothing, so --rebuild"),
    (["sim", "self_balancing", "--kind", "line"], "robobench: --kind: the followers' options"),
    (["run", "--list", "--reports", ""], "robobench run: argument --reports: expected a directory, found an empty"),
])
def test_the_nonsense_found_is_refused_by_name(argv: list[str], says: str, capsys) -> None:
    status, err = outcome(argv, capsys)
    assert status == 2 and err.startswith(says) and err.count("\n") == 1, err


@pytest.mark.parametrize("command", [["run", "--list"], ["env"], ["plan"], ["parse", str(FIXTURES / "diamond")],
                                     ["parse", "--json", str(FIXTURES / "vivado")]])
def test_output_piped_to_head_ends_quietly(command: list[str]) -> None:
    """`robobench ... | head -c 10`: the reader goes away; robobench says nothing of it."""
    done = subprocess.run(f"{sys.executable} -m robobench.cli {' '.join(command)} | head -c 10 > /dev/null",
                          shell=True, cwd=REPOSITORY, capture_output=True, text=True, timeout=120)
    assert "Traceback" not in done.stderr and "Broken" not in done.stderr and "Exception" not in done.stderr, \
        done.stderr
