# SPDX-License-Identifier: MIT
"""The regression gate: a run's results against the committed baseline (reports/baseline/results.csv), per the
rules of the baseline's rules.toml (robobench's own rules.toml where it has none). Counts and Fmax compare exactly
(the tools are pinned, their results deterministic); run time and memory, which follow the machine's load, are
reported and never fail. A metric whose tool version differs from the baseline's is reported as incomparable
instead of compared. Only the builds of the run count (its build list, reports/builds.csv): rows the results table
kept from earlier runs are "not rebuilt", not compared. A gate that compared nothing fails, unless rules.toml says
``[gate] allow_nothing_compared = true``."""

from __future__ import annotations

import fnmatch
import tomllib
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from robobench.errors import RobobenchError
from robobench.fileio import write_atomically
from robobench.results import key_strings, update
from robobench.schema import RESULTS, blank, cell_text, empty, read_table, to_csv

KEY = ["design", "target", "device", "toolchain", "tool", "resource", "native_name", "clock"]
BUILD = ["design", "target", "toolchain"]


@dataclass(frozen=True)
class Rule:
    resource: str
    kind: str = "equal"      # equal | range | report (shown when it changes, never a regression)
    tolerance: float = 0.0   # relative, for range
    floor: float = 0.0       # absolute change that is always noise
    better: str = "lower"    # lower | higher

    def judge(self, base: float, new: float) -> str:
        """same, improved, regression, or reported (a change of a metric that is shown, not gated)."""
        change = new - base
        if change == 0 or abs(change) <= self.floor:
            return "same"
        if self.kind == "report":
            return "reported"
        if self.kind == "range" and base != 0 and abs(change) / abs(base) <= self.tolerance:
            return "same"
        return "improved" if (change < 0) == (self.better == "lower") else "regression"


@dataclass(frozen=True)
class Rules:
    """The per-metric rules, and whether a comparison that compared nothing may pass ([gate] in rules.toml)."""

    rules: list[Rule]
    allow_nothing_compared: bool = False

    def rule_for(self, resource: str) -> Rule:
        return next((r for r in self.rules if fnmatch.fnmatchcase(resource, r.resource)), Rule("*"))


KINDS = ("equal", "range", "report")


def load_rules(path: Path) -> Rules:
    try:
        data = tomllib.loads(path.read_text())
        rules = [Rule(**entry) for entry in data["rules"]]
        gate = data.get("gate", {})
        allow = gate.get("allow_nothing_compared", False)
        unknown = set(gate) - {"allow_nothing_compared"}
    except FileNotFoundError:
        raise RobobenchError(f"{path}: no rules file") from None
    except (tomllib.TOMLDecodeError, KeyError, TypeError, AttributeError) as error:
        raise RobobenchError(f"{path}: expected [[rules]] tables of resource, kind, tolerance, floor, better: "
                             f"{error}") from None
    if unknown or not isinstance(allow, bool):
        raise RobobenchError(f"{path}: [gate] takes allow_nothing_compared = true or false only")
    for rule in rules:
        if rule.kind not in KINDS or rule.better not in ("lower", "higher"):
            raise RobobenchError(f"{path}: rule for {rule.resource!r}: kind must be {', '.join(KINDS)}, "
                                 f"better lower or higher")
    return Rules(rules, allow)


def _metrics(results: pd.DataFrame) -> pd.DataFrame:
    """One value per key: fmax for clock rows, used otherwise; rows that carry neither are dropped."""
    table = results.reindex(columns=[*KEY, "tool_version", "fmax_mhz", "used"]).copy()
    table["value"] = table["fmax_mhz"].where(table["resource"] == "fmax_mhz", table["used"])
    table = table[pd.to_numeric(table["value"], errors="coerce").notna()]
    table["value"] = table["value"].astype(float)
    table[KEY] = table[KEY].fillna("").astype(str)
    # A clock is its source (nextpnr.clock_sources), not nextpnr's name for its net, which the RTL's edits change.
    clocks = table["resource"] == "fmax_mhz"
    table.loc[clocks, "native_name"] = table.loc[clocks, "clock"]
    table["tool_version"] = table["tool_version"].fillna("").astype(str)
    return table[[*KEY, "tool_version", "value"]].drop_duplicates(KEY, keep="last")


def _builds(table: pd.DataFrame) -> set[tuple[str, str, str]]:
    frame = table.reindex(columns=BUILD).fillna("").astype(str)
    return set(frame.itertuples(index=False, name=None))


COMPARED = ("same", "improved", "regression", "reported")


def compare(current: pd.DataFrame, baseline: pd.DataFrame, rules: Rules,
            ran: pd.DataFrame | None = None) -> pd.DataFrame:
    """Every metric of either table with its status: same, improved, regression (compared); missing (the build
    ran, the metric is gone); new; incomparable (other tool versions); not run (the build is in neither this run
    nor the results); not rebuilt (the row is in the results, kept from an earlier run, not this run's).

    ``ran`` is the run's build list (design, target, toolchain): without it every build in ``current`` counts
    as run."""
    merged = _metrics(baseline).merge(_metrics(current), on=KEY, how="outer", suffixes=("_base", "_new"),
                                      indicator="presence")
    this_run = _builds(ran if ran is not None else current)
    statuses = []
    for row in merged.itertuples(index=False):
        in_run = (row.design, row.target, row.toolchain) in this_run
        if row.presence == "left_only":
            statuses.append("missing" if in_run else "not run")
        elif row.presence == "right_only":
            statuses.append("new" if in_run else "not rebuilt")
        elif not in_run:
            statuses.append("not rebuilt")
        elif row.tool_version_base != row.tool_version_new:
            statuses.append("incomparable")
        else:
            statuses.append(rules.rule_for(row.resource).judge(row.value_base, row.value_new))
    merged["status"] = pd.Series(statuses, index=merged.index, dtype="object")
    return merged.drop(columns="presence")


FAILING = ("regression", "missing")
SHOWN = ("regression", "missing", "incomparable", "improved", "new", "reported")  # the others are counted


def nothing_compared(changes: pd.DataFrame) -> str | None:
    """Why the comparison compared no metric, or None when it compared at least one."""
    if changes["status"].isin(COMPARED).any():
        return None
    counts = changes["status"].value_counts()
    reasons = []
    incomparable = changes[changes["status"] == "incomparable"]
    if len(incomparable):
        pairs = (incomparable["tool"] + " " + incomparable["tool_version_base"] + " -> "
                 + incomparable["tool_version_new"]).drop_duplicates()
        reasons.append(f"{len(incomparable)} metrics incomparable because the tool versions differ "
                       f"({', '.join(sorted(pairs)[:4])})")
    if counts.get("new", 0):
        reasons.append(f"{counts['new']} metrics new, with no baseline (accept them with --update-baseline)")
    if counts.get("not rebuilt", 0) or counts.get("not run", 0):
        reasons.append(f"{counts.get('not rebuilt', 0) + counts.get('not run', 0)} metrics of builds this run "
                       f"did not run")
    return "nothing compared: " + ("; ".join(reasons) if reasons else "no metric in the run or the baseline")


def failed(changes: pd.DataFrame, rules: Rules) -> bool:
    return bool(changes["status"].isin(FAILING).any()) or (
        nothing_compared(changes) is not None and not rules.allow_nothing_compared)


def render(changes: pd.DataFrame, rules: Rules, baseline_name: str = "the baseline") -> str:
    """A Markdown report: the verdict, the counts, then a row per metric that changed or could not be compared."""
    counts = changes["status"].value_counts()
    verdict = "FAIL" if failed(changes, rules) else "PASS"
    lines = [f"## Regression gate: {verdict}", "", f"Compared with {baseline_name}.", "",
             ", ".join(f"{counts[s]} {s}" for s in ("regression", "missing", "improved", "incomparable", "new",
                                                  "reported", "same", "not rebuilt", "not run") if counts.get(s, 0)),
             ""]
    empty_reason = nothing_compared(changes)
    if empty_reason:
        lines += [f"**{empty_reason}**" + (" (allowed by [gate] allow_nothing_compared)"
                                           if rules.allow_nothing_compared else ""), ""]
    shown = changes[changes["status"].isin(SHOWN)]
    if len(shown):
        lines += ["| status | design | target | tool | resource | native name | clock | baseline | now | change |",
                  "|---|---|---|---|---|---|---|---|---|---|"]
        order = {s: k for k, s in enumerate(SHOWN)}
        for row in shown.sort_values("status", key=lambda s: s.map(order), kind="stable").itertuples(index=False):
            base, new = row.value_base, row.value_new
            change = "" if blank(base) or blank(new) else f"{new - base:+g}" + (
                f" ({100 * (new - base) / base:+.1f} %)" if base else "")
            if row.status == "incomparable":
                change = f"tools {row.tool_version_base} -> {row.tool_version_new}"
            lines.append(f"| {row.status} | {row.design} | {row.target} | {row.tool} | {row.resource} | "
                         f"{row.native_name} | {row.clock} | {cell_text(base)} | {cell_text(new)} | {change} |")
    return "\n".join(lines) + "\n"




@dataclass(frozen=True)
class Verdict:
    changes: pd.DataFrame
    rules: Rules
    baseline: Path
    name: str  # how the report names the baseline's table (a path relative to the project)

    @property
    def failed(self) -> bool:
        return failed(self.changes, self.rules)

    def markdown(self) -> str:
        return render(self.changes, self.rules, self.name)


BASELINE_NAME, RULES_NAME = "results.csv", "rules.toml"
DEFAULT_RULES = Path(__file__).with_name(RULES_NAME)  # where a baseline directory has none of its own


def rules_of(baseline: Path) -> Path:
    """The rules a baseline directory is gated by: its own rules.toml, else robobench's default."""
    own = baseline / RULES_NAME
    return own if own.is_file() else DEFAULT_RULES


def evaluate(current: pd.DataFrame, baseline: Path, ran: pd.DataFrame | None = None,
             name: str | None = None) -> Verdict:
    """The gate's verdict on ``current`` against the baseline directory (its results.csv and rules.toml); ``ran``
    is the run's builds (results.this_run of its build list); ``name`` how the report names the baseline."""
    table = baseline / BASELINE_NAME
    if not table.is_file():
        raise RobobenchError(f"{table}: no baseline; accept a run with `robobench regress --update-baseline`")
    rules = load_rules(rules_of(baseline))
    return Verdict(compare(current, read_table(table, RESULTS), rules, ran), rules, baseline, name or str(table))


def accept(current: pd.DataFrame, baseline: Path, destination: Path | None = None,
           ran: pd.DataFrame | None = None) -> tuple[Path, pd.DataFrame]:
    """Make the run the baseline: the rows of its builds (``ran``, else every build in ``current``) replace theirs
    in ``baseline``/results.csv, the others stay; written to ``destination`` (``baseline`` unless given, with
    ``baseline``'s rules beside it). Returns the file and the whole new baseline."""
    destination = destination or baseline
    path = baseline / BASELINE_NAME
    base = read_table(path, RESULTS) if path.exists() else empty(RESULTS)
    ran = ran if ran is not None else current
    # Only the run's builds: the results table also holds the rows of builds this run did not run, which the
    # baseline keeps as they were (adding them again would count each of those metrics twice).
    rows = current[key_strings(current).isin(set(key_strings(ran)))]
    accepted = update(base, rows, ran)
    if destination != baseline and not (destination / RULES_NAME).is_file():
        write_atomically(destination / RULES_NAME, rules_of(baseline).read_text())
    write_atomically(destination / BASELINE_NAME, to_csv(accepted))
    return destination / BASELINE_NAME, accepted
