# SPDX-License-Identifier: MIT
"""The nightly's jobs: the build matrix as GitHub Actions matrix entries, each a `robobench run --core ...
--target ...` whose filters select exactly its builds.

GitHub runs at most 256 jobs per matrix. Within that, each build is a job of its own. Past it, a job takes whole
cores (every target of a core in one job, so its --core and --target filters can select no build of another job),
the cores dealt to the least loaded job, largest first, so the jobs' build counts stay even. Vendor builds go only
to the self-hosted runners the repository has, a matrix of their own per runner; a runner is labelled after its
vendor flow (diamond, vivado, quartus: robobench.flows).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from robobench.matrix import MatrixEntry

MATRIX_LIMIT = 256  # jobs per matrix, GitHub Actions' limit


@dataclass(frozen=True)
class Job:
    id: str                  # unique within the plan: the job's artifact name
    name: str                # what the Actions page shows
    cores: tuple[str, ...]   # --core filters
    targets: tuple[str, ...]  # --target filters
    builds: int
    runner: str | None = None  # a vendor job's self-hosted runner label

    def as_json(self) -> dict[str, object]:
        return {"id": self.id, "name": self.name, "cores": list(self.cores), "targets": list(self.targets),
                "builds": self.builds, **({"runner": self.runner} if self.runner else {})}


def _job(prefix: str, index: int, entries: Sequence[MatrixEntry], runner: str | None) -> Job:
    designs = sorted({e.design for e in entries})
    name = (f"{entries[0].design} on {entries[0].target}" if len(entries) == 1
            else f"{', '.join(designs)} ({len(entries)} builds)")
    return Job(f"{prefix}-{index:03d}", name + (f" ({runner})" if runner else ""),
               tuple(sorted({e.core_name for e in entries})), tuple(sorted({e.target for e in entries})),
               len(entries), runner)


def jobs(entries: Sequence[MatrixEntry], limit: int = MATRIX_LIMIT, prefix: str = "open",
         runner: str | None = None) -> list[Job]:
    """At most ``limit`` jobs covering every entry once: one build each if they fit, else whole cores each."""
    if limit < 1:
        raise ValueError(f"a plan needs at least one job, not {limit}")
    if len(entries) <= limit:
        groups = [[entry] for entry in entries]
    else:
        by_core: dict[str, list[MatrixEntry]] = {}
        for entry in entries:
            by_core.setdefault(entry.core_name, []).append(entry)
        groups = [[] for _ in range(min(limit, len(by_core)))]
        for core in sorted(by_core.values(), key=len, reverse=True):
            min(groups, key=len).extend(core)
    return [_job(prefix, index, group, runner) for index, group in enumerate(groups, start=1)]


def nightly_plan(entries: Sequence[MatrixEntry], runners: set[str], limit: int = MATRIX_LIMIT) -> dict[str, list[Job]]:
    """The open builds' jobs, and the vendor builds' jobs for the runners the repository has (each runner's
    matrix within the limit on its own)."""
    open_builds = [e for e in entries if e.program is None]
    vendor: list[Job] = []
    for runner in sorted(runners & {e.flow for e in entries if e.program}):
        vendor += jobs([e for e in entries if e.program and e.flow == runner], limit, prefix=runner, runner=runner)
    return {"open": jobs(open_builds, limit), "vendor": vendor}
