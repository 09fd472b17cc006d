"""The regression gate: a run's results against the committed baseline (reports/baseline/results.csv), per the
rules of reports/baseline/rules.toml. Counts compare exactly, Fmax and run time within a relative band; a metric
whose tool version differs from the baseline's is reported as incomparable instead of compared."""

from __future__ import annotations

import fnmatch
import math
import tomllib
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from robobench.errors import RobobenchError

KEY = ["design", "target", "device", "toolchain", "tool", "resource", "native_name", "clock"]


@dataclass(frozen=True)
class Rule:
    resource: str
    kind: str = "equal"      # equal | range
    tolerance: float = 0.0   # relative, for range
    floor: float = 0.0       # absolute change that is always noise
    better: str = "lower"    # lower | higher

    def judge(self, base: float, new: float) -> str:
        """same, improved or regression."""
        change = new - base
        if change == 0 or abs(change) <= self.floor:
            return "same"
        if self.kind == "range" and base != 0 and abs(change) / abs(base) <= self.tolerance:
            return "same"
        return "improved" if (change < 0) == (self.better == "lower") else "regression"


def load_rules(path: Path) -> list[Rule]:
    try:
        data = tomllib.loads(path.read_text())
        rules = [Rule(**entry) for entry in data["rules"]]
    except FileNotFoundError:
        raise RobobenchError(f"{path}: no rules file") from None
    except (tomllib.TOMLDecodeError, KeyError, TypeError) as error:
        raise RobobenchError(f"{path}: expected [[rules]] tables of resource, kind, tolerance, floor, better: "
                             f"{error}") from None
    for rule in rules:
        if rule.kind not in ("equal", "range") or rule.better not in ("lower", "higher"):
            raise RobobenchError(f"{path}: rule for {rule.resource!r}: kind must be equal or range, "
                                 f"better lower or higher")
    return rules


def _rule_for(resource: str, rules: list[Rule]) -> Rule:
    return next((r for r in rules if fnmatch.fnmatchcase(resource, r.resource)), Rule("*"))


def _metrics(results: pd.DataFrame) -> pd.DataFrame:
    """One value per key: fmax for clock rows, used otherwise; rows that carry neither are dropped."""
    table = results.copy()
    for column in [*KEY, "tool_version"]:
        if column not in table:
            table[column] = None
    table["value"] = table["fmax_mhz"].where(table["resource"] == "fmax_mhz", table["used"])
    table = table[pd.to_numeric(table["value"], errors="coerce").notna()]
    table["value"] = table["value"].astype(float)
    table[KEY] = table[KEY].fillna("").astype(str)
    return table[[*KEY, "tool_version", "value"]].drop_duplicates(KEY, keep="last")


def compare(current: pd.DataFrame, baseline: pd.DataFrame, rules: list[Rule]) -> pd.DataFrame:
    """Every metric of either table with its status: same, improved, regression, new, missing, incomparable."""
    merged = _metrics(baseline).merge(_metrics(current), on=KEY, how="outer", suffixes=("_base", "_new"),
                                      indicator="presence")
    built = set(zip(current["design"], current["target"], strict=True))
    statuses = []
    for row in merged.itertuples(index=False):
        if row.presence == "left_only":
            statuses.append("missing" if (row.design, row.target) in built else "not run")
        elif row.presence == "right_only":
            statuses.append("new")
        elif str(row.tool_version_base) != str(row.tool_version_new):
            statuses.append("incomparable")
        else:
            statuses.append(_rule_for(row.resource, rules).judge(row.value_base, row.value_new))
    merged["status"] = statuses
    return merged.drop(columns="presence")


FAILING = ("regression", "missing")


def render(changes: pd.DataFrame) -> str:
    """A Markdown report: the counts, then a row per metric that is not unchanged."""
    counts = changes["status"].value_counts()
    verdict = "FAIL" if any(counts.get(s, 0) for s in FAILING) else "PASS"
    lines = [f"## Regression gate: {verdict}", "",
             ", ".join(f"{counts[s]} {s}" for s in ("regression", "missing", "improved", "incomparable", "new",
                                                  "not run", "same") if counts.get(s, 0)), ""]
    shown = changes[changes["status"] != "same"]
    if len(shown):
        lines += ["| status | design | target | tool | resource | native name | clock | baseline | now | change |",
                  "|---|---|---|---|---|---|---|---|---|---|"]
        order = {s: k for k, s in enumerate(("regression", "missing", "incomparable", "improved", "new", "not run"))}
        for row in shown.sort_values("status", key=lambda s: s.map(order)).itertuples(index=False):
            base, new = row.value_base, row.value_new
            change = "" if _nan(base) or _nan(new) else f"{new - base:+g}" + (
                f" ({100 * (new - base) / base:+.1f} %)" if base else "")
            if row.status == "incomparable":
                change = f"tools {row.tool_version_base} -> {row.tool_version_new}"
            lines.append(f"| {row.status} | {row.design} | {row.target} | {row.tool} | {row.resource} | "
                         f"{row.native_name} | {row.clock} | {_num(base)} | {_num(new)} | {change} |")
    return "\n".join(lines) + "\n"


def _nan(value: object) -> bool:
    return value is None or (isinstance(value, float) and math.isnan(value))


def _num(value: object) -> str:
    return "" if _nan(value) else f"{value:g}"


def failed(changes: pd.DataFrame) -> bool:
    return bool(changes["status"].isin(FAILING).any())
