# SPDX-License-Identifier: MIT
"""How `robobench run` reports builds as they finish: a live progress bar on a terminal (rich), plain lines
elsewhere (CI logs, pipes), so a log reads the same whether or not anyone watched it, or one JSON object per
build (--json) for machines."""

from __future__ import annotations

import json
import sys
from collections.abc import Iterator
from contextlib import contextmanager

from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

from robobench.build import BuildOutcome
from robobench.results import Skipped


def describe(outcome: BuildOutcome) -> str:
    spec = outcome.spec
    if outcome.does_not_fit:
        return f"does not fit: {spec.design} for {spec.target} ({spec.part}) {outcome.does_not_fit}, see {outcome.log}"
    if outcome.status == "failed":
        return f"FAILED {spec.design} for {spec.target}: {outcome.reason}, see {outcome.log}"
    how = "unchanged, reused" if outcome.cached else f"built in {outcome.seconds:.1f} s"
    made = outcome.bitstream or "synthesis only"
    return f"{how}: {spec.design} for {spec.target} ({spec.part or spec.family}): {made}"


def json_line(outcome: BuildOutcome) -> str:
    spec = outcome.spec
    return json.dumps({"design": spec.design, "target": spec.target, "flow": spec.flow, "part": spec.part,
                       "status": outcome.status, "reason": outcome.reason,
                       "exit": outcome.returncode, "seconds": round(outcome.seconds, 3), "log": str(outcome.log),
                       "bitstream": str(outcome.bitstream) if outcome.bitstream else None,
                       "records": len(outcome.records)})


def skipped_line(skipped: Skipped, as_json: bool = False) -> str:
    """How a run says it skipped a build (a vendor tool not on PATH)."""
    if as_json:
        return json.dumps({"design": skipped.design, "target": skipped.target, "flow": skipped.flow,
                           "status": "skipped", "reason": skipped.reason})
    return f"skipped: {skipped.reason.split(' (')[0]} ({skipped.design} for {skipped.target})"


@contextmanager
def reporter(total: int, live: bool | None = None, as_json: bool = False) -> Iterator:
    """A function to call with each finished build's outcome."""
    if as_json:
        yield lambda outcome: print(json_line(outcome), flush=True)
        return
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
