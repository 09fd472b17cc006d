# SPDX-License-Identifier: MIT
import pytest

from repository import REPOSITORY
from robobench.build import BuildOutcome, load_spec
from robobench.cache import build_or_reuse
from robobench.lock import holding
from robobench.toolchain import tool_environment

FIXTURES = REPOSITORY / "tests" / "fixtures" / "reports"  # real reports, with SOURCES.tsv naming each origin


@pytest.fixture
def fixture_text():
    """Read a real report from tests/fixtures/reports."""
    def read(relative: str) -> tuple[str, str]:
        path = FIXTURES / relative
        assert path.is_file(), f"missing fixture {path}"
        return path.read_text(encoding="utf-8", errors="replace"), str(path)
    return read


@pytest.fixture(scope="session")
def led_demo_build() -> BuildOutcome:
    """The LED demo's ULX3S build, for the tests that read a build rather than test building one: under
    build/tests/, built once and reused while the pipeline's build key (sources, tools, options) is the same; a
    worker that finds another building it waits."""
    build_root = REPOSITORY / "build" / "tests"
    spec = load_spec("fpga-robotics:demo:pwm_leds", "ulx3s", build_root=build_root)
    with holding(build_root, "test build"):
        outcome = build_or_reuse(spec, tool_environment())
    assert outcome.returncode == 0, outcome.log.read_text()[-3000:]
    return outcome
