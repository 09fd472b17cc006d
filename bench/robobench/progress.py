"""How `robobench run` reports builds as they finish: a live progress bar on a terminal (rich), plain lines
elsewhere (CI logs, pipes), so a log reads the same whether or not anyone watched it."""

from __future__ import annotations

import sys
from collections.abc import Iterator
from contextlib import contextmanager

from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

from robobench.build import BuildOutcome


def describe(outcome: BuildOutcome) -> str:
    spec = outcome.spec
    if outcome.returncode != 0:
        return f"FAILED {spec.design} for {spec.target}: exit {outcome.returncode}, see {outcome.log}"
    how = "unchanged, reused" if outcome.cached else f"built in {outcome.seconds:.1f} s"
    made = outcome.bitstream or "synthesis only"
    return f"{how}: {spec.design} for {spec.target} ({spec.part or spec.family}): {made}"


@contextmanager
def reporter(total: int, live: bool | None = None) -> Iterator:
    """A function to call with each finished build's outcome."""
    if live is None:
        live = sys.stdout.isatty()
    if not live:
        yield lambda outcome: print(describe(outcome), flush=True)
        return
    console = Console()
    columns = (TextColumn("builds"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn())
    with Progress(*columns, console=console, transient=True) as progress:
        task = progress.add_task("builds", total=total)

        def report(outcome: BuildOutcome) -> None:
            progress.console.print(describe(outcome), highlight=False, markup=False)
            progress.advance(task)

        yield report
