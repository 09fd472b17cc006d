# SPDX-License-Identifier: MIT
"""The plots, PNG and SVG (matplotlib, no display): Fig. 9 style grouped bars of each app's resource use in
percent of the part, toolchains side by side, and the same per device family for Table 5; each app's Fmax per
clock against its goal, a multiple of its constraint (goals.FMAX_MARGIN); and every tracked metric's trend over
the runs recorded in the store that changed it."""

from __future__ import annotations

import hashlib
import io
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING

import matplotlib
import pandas as pd

from robobench import family_table, paper
from robobench.digest import unless_written
from robobench.errors import RobobenchError
from robobench.fileio import write_atomically
from robobench.goals import FMAX_MARGIN
from robobench.paper import APPS
from robobench.schema import to_csv
from robobench.tables import CONFIGURATIONS, TABLES, long_table

if TYPE_CHECKING:
    from matplotlib.figure import Figure

matplotlib.use("Agg")  # no display: before pyplot is first imported
# SVG ids (clip paths, glyphs) are random unless salted: a fixed salt makes the same data the same file.
matplotlib.rcParams["svg.hashsalt"] = "fpga-robotics"

FORMATS = ("png", "svg")
# The figures are redrawn when the code that draws them changes, not only their data.
_SOURCE = hashlib.sha256(Path(__file__).read_bytes()).hexdigest()
# The report page shows a figure at its own size up to 1385 px (1400 less a scroll bar): a figure at most 14 inches
# wide (1344 px) is not scaled down, so its smallest text, 7 pt, is 9.3 px high there.
MAX_WIDTH = 14.0
TREND_METRICS = (("TRELLIS_COMB", "ECP5 TRELLIS_COMB (LUT4 sites), nextpnr"), ("DP16KD", "ECP5 DP16KD blocks, nextpnr"),
                 ("ICESTORM_LC", "iCE40 ICESTORM_LC (logic cells), nextpnr"))


def subplots(*grid: int, **options):
    """pyplot.subplots, without a display. pyplot is imported on the first figure drawn: a run whose figures are
    all drawn already (a no-op run) does not spend most of a second importing it."""
    from matplotlib import pyplot

    return pyplot.subplots(*grid, **options)


def save_figure(figure: Figure, directory: Path, name: str) -> list[Path]:
    """The figure as PNG and SVG; the SVG keeps its text as text (the page's test measures it, a reader can
    search and copy it)."""
    paths = []
    for fmt in FORMATS:
        buffer = io.BytesIO()
        with matplotlib.rc_context({"svg.fonttype": "none"}):
            figure.savefig(buffer, format=fmt, dpi=110, bbox_inches="tight",
                           metadata={"Date": None} if fmt == "svg" else {"Software": None})
        path = directory / f"{name}.{fmt}"
        write_atomically(path, buffer.getvalue())
        paths.append(path)
    from matplotlib import pyplot

    pyplot.close(figure)
    return paths


CLASSES = {"RAM16K": "memory", "BRAM 36K": "memory", "Memory bits": "memory", "Logic Slice": "logic",
           "SLICE, packed": "logic", "Slice LUTs": "logic", "Logic elements": "logic", "IO Slice": "IO",
           "Bonded IOB": "IO", "IO pins": "IO"}
DEFAULT_COMPARE = ("yosys+nextpnr", "diamond")  # the paper's Fig. 9: the open flow and Diamond on the same part


def check_compare(toolchains: tuple[str, ...]) -> None:
    """Each toolchain of the Fig. 9 plot must have a paper table."""
    known = [t.toolchain for t in TABLES]
    unknown = [t for t in toolchains if t not in known]
    if unknown:
        raise RobobenchError(f"--compare {' '.join(unknown)}: no paper table for that toolchain; one of "
                             f"{', '.join(known)}")


def fig9_series(results: pd.DataFrame, toolchains: tuple[str, ...] = DEFAULT_COMPARE) -> dict[str, pd.DataFrame]:
    """Percent of its part per app and resource class (memory, logic, IO), for each toolchain: this project's
    builds in both configurations where they exist, and the published numbers (Table 3 for its first board, the
    Nexys4 DDR). Each class takes the table's first row that has a percentage: for the open flow's logic, ours
    is packed SLICEs and the paper's its printed 'Logic Slice', as its Fig. 9 showed them."""
    check_compare(toolchains)
    published = paper.published()
    series = {}
    for toolchain in toolchains:
        spec = next(t for t in TABLES if t.toolchain == toolchain)
        table = long_table(results, spec, published)
        table = table[(table["board"] == spec.boards[0].name) & table["resource"].isin(list(CLASSES))]
        table = table.assign(resource=table["resource"].map(CLASSES))
        for configuration, label in CONFIGURATIONS:
            ours = table[(table["configuration"] == configuration) & (table["toolchain"] == toolchain)
                         & table["percent"].notna()]
            if len(ours):
                series[f"{label}, {toolchain}"] = ours.drop_duplicates(["resource", "app"]).pivot(
                    index="resource", columns="app", values="percent")
        own = table[(table["published_table"] == spec.number) & table["published_percent"].notna()]
        series[f"published, {toolchain}"] = own.drop_duplicates(["resource", "app"]).pivot(
            index="resource", columns="app", values="published_percent")
    return series


def _resolutions() -> dict[str, str]:
    rows = paper.published()
    return {app: str(group["resolution"].iloc[0]).replace("x", " \u00d7 ") for app, group in rows.groupby("app")}


def fig9(results: pd.DataFrame, directory: Path, toolchains: tuple[str, ...] = DEFAULT_COMPARE) -> list[Path]:
    series = fig9_series(results, toolchains)
    resources = ["memory", "logic", "IO"]
    names = {spec.toolchain: {CLASSES[r.name]: r.name for r in reversed(spec.rows) if r.name in CLASSES}
             for spec in TABLES}
    ticks = [" / ".join(dict.fromkeys(names[t].get(r, r) for t in toolchains)) for r in resources]
    if "yosys+nextpnr" in toolchains:  # ours is packed SLICEs, the paper's open flow printed a cell count there
        ticks[resources.index("logic")] += "\n(ours: packed SLICE sites)"
    resolutions = _resolutions()
    figure, axes = subplots(1, len(APPS), figsize=(min(4.6 * len(APPS), MAX_WIDTH), 4.2), sharey=True)
    width = 0.8 / len(series)
    for axis, app in zip(axes, APPS, strict=True):
        for k, (label, values) in enumerate(series.items()):
            heights = [float(values.loc[r, app]) if r in values.index and app in values and pd.notna(values.loc[r, app])
                       else 0.0 for r in resources]
            bars = axis.bar([x + k * width for x in range(len(resources))], heights, width, label=label)
            axis.bar_label(bars, labels=[f"{h:g}" if h else "" for h in heights], fontsize=7, padding=1)
        axis.set_xticks([x + width * (len(series) - 1) / 2 for x in range(len(resources))], ticks, fontsize=7)
        axis.set_title(f"{app} ({resolutions.get(app, '')})", fontsize=9)
    axes[0].set_ylabel("% of the part's capacity")
    figure.legend(*axes[0].get_legend_handles_labels(), loc="lower center", ncol=len(series), fontsize="small",
                  bbox_to_anchor=(0.5, -0.02))
    figure.suptitle(f"Resource use per app, as the paper's Fig. 9: {' vs '.join(toolchains)} (ours: rated capacity; "
                    f"published: as printed)", fontsize=10)
    figure.tight_layout(rect=(0, 0.08, 1, 0.95))
    return save_figure(figure, directory, "fig9_resources")


FAMILY_CLASSES = ("logic", "flip-flops", "block RAM", "IO")


def families(results: pd.DataFrame, directory: Path, layout: family_table.Layout = family_table.OWN) -> list[Path]:
    """Table 5 as bars: per app, each family's percent of its part's rated capacity per resource class, the
    families side by side (those with a build of the app); a class a part does not rate is left out."""
    if not layout.apps:
        return []
    table = family_table.long_table(results, layout=layout)
    rated = table[table["resource"].isin(FAMILY_CLASSES) & table["percent"].notna()]
    figure, axes = subplots(1, len(layout.apps), figsize=(min(3.5 * len(layout.apps), MAX_WIDTH), 4.2), sharey=True,
                            squeeze=False)
    axes = axes[0]
    names = [f.name for f in layout.families if f.name in set(rated["family"])]
    width = 0.8 / max(1, len(names))
    for axis, app in zip(axes, layout.apps, strict=True):
        for k, name in enumerate(names):
            mine = rated[(rated["app"] == app) & (rated["family"] == name)].set_index("resource")["percent"]
            heights = [float(mine.get(c, 0.0)) for c in FAMILY_CLASSES]
            # no value labels: seven families' bars are too narrow for them (Table 5 has the numbers)
            axis.bar([x + k * width for x in range(len(FAMILY_CLASSES))], heights, width, label=name)
        axis.set_xticks([x + width * (len(names) - 1) / 2 for x in range(len(FAMILY_CLASSES))], FAMILY_CLASSES,
                        fontsize=7)
        axis.set_title(app, fontsize=9)
    axes[0].set_ylabel("% of the part's rated capacity")
    figure.legend(*axes[0].get_legend_handles_labels(), loc="lower center", ncol=max(1, len(names)),
                  fontsize="small", bbox_to_anchor=(0.5, -0.02))
    figure.suptitle("Each app on each family (Table 5): percent of the part, open tools (an estimate is not placed; "
                    "an empty group: no build of the app for that family)", fontsize=10)
    figure.tight_layout(rect=(0, 0.08, 1, 0.95))
    return save_figure(figure, directory, "families")


MET, MISSED = "#4c9a2a", "#c0392b"  # a clock at or above its goal, one below it


def fmax(results: pd.DataFrame, directory: Path,
         designs: tuple[str, ...] | None = (*APPS, "self_balancing")) -> list[Path]:
    """A small multiple per device family: each app and target's clocks as bars (of ``designs``; None: every
    design), green at or above the goal (a black tick, FMAX_MARGIN x the clock's constraint), red below it."""
    clocks = results[(results["resource"] == "fmax_mhz")
                     & (results["design"].isin(designs) if designs is not None else True)]
    # in a fixed order: the table's rows come in the order the builds finished, which a fresh run changes
    clocks = clocks.sort_values(["family", "design", "target", "clock"], key=lambda column: column.astype(str))
    family_of = clocks["family"].fillna("unknown family").astype(str)
    families = list(dict.fromkeys(family_of))
    counts = [int((family_of == f).sum()) for f in families] or [1]
    # a row per family, each as wide as its bars need: the widths differ, the bars do not
    figure, axes = subplots(len(counts), 1, figsize=(min(max(8.0, 0.36 * max(counts)), MAX_WIDTH),
                                                     2.9 * len(counts)),
                            squeeze=False)
    flat = [row[0] for row in axes]
    if clocks.empty:
        flat[0].text(0.5, 0.5, "no app built", ha="center", va="center")
    for axis, family in zip(flat, families, strict=False):
        group = clocks[family_of == family]
        values = group["fmax_mhz"].astype(float).to_numpy()
        goals = FMAX_MARGIN * group["constraint_mhz"].astype(float).to_numpy()
        colors = [MISSED if value < goal else MET for value, goal in zip(values, goals, strict=True)]  # NaN: met
        positions = range(len(group))
        bars = axis.bar(positions, values, color=colors)
        axis.bar_label(bars, fmt="%.0f", fontsize=7, padding=1)
        axis.scatter(positions, goals, color="black", marker="_", s=300, zorder=3)
        # two lines a bar (the design and target, then the clock): three would not fit a bar's width
        labels = [f"{r.design} {r.target}\n{_short_clock(str(r.clock))}" for r in group.itertuples()]
        axis.set_xticks(list(positions), labels, fontsize=7, rotation=90)
        axis.set_xlim(-0.6, max(counts) - 0.4)  # every family's bars at one width
        axis.set_ylim(0, 1.2 * max(float(values.max()), float(pd.Series(goals).max(skipna=True) or 0)))
        axis.set_title(family, fontsize=9)
        axis.set_ylabel("MHz", fontsize=8)
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    figure.legend(handles=[Patch(color=MET, label="Fmax (nextpnr, after routing) at or above the goal"),
                           Patch(color=MISSED, label="below the goal"),
                           Line2D([], [], color="black", marker="_", linestyle="none", markersize=14,
                                  label=f"goal: {FMAX_MARGIN} x the clock's constraint")],
                  loc="lower center", ncol=3, fontsize="small", frameon=False, bbox_to_anchor=(0.5, -0.01))
    figure.suptitle("Fmax per app, target and clock, by device family (higher is better)", fontsize=10)
    figure.tight_layout(rect=(0, 0.05, 1, 0.96))
    return save_figure(figure, directory, "fmax")


def _short_clock(clock: str) -> str:
    """A clock's name as a tick label: the last dotted part nextpnr gives it (clocks.pll.CLKOP: CLKOP), at most
    16 characters."""
    name = clock.rsplit(".", 1)[-1] if "." in clock else clock
    return name if len(name) <= 16 else name[:15] + "~"


def trend_points(store: pd.DataFrame) -> pd.DataFrame:
    """Of each tracked metric of each build, the runs that changed it: its first run, then each whose count
    differs from the run before. A rerun that measured the same adds no point, so a no-op run draws nothing."""
    columns = ["design", "target", "native_name", "run_date", "used", "git_dirty"]
    natives = [native for native, _ in TREND_METRICS]
    rows = store[store["native_name"].isin(natives) & store["tool"].astype(str).str.startswith("nextpnr")]
    rows = rows.reindex(columns=columns).sort_values(["design", "target", "native_name", "run_date"], kind="stable")
    before = rows.groupby(["design", "target", "native_name"])["used"].shift()
    return rows[before.isna() | (rows["used"] != before)].reset_index(drop=True)


def trends(points: pd.DataFrame, directory: Path) -> list[Path]:
    """Each tracked metric over the runs that changed it (trend_points)."""
    from matplotlib import dates as mdates

    figure, axes = subplots(1, len(TREND_METRICS), figsize=(min(4.6 * len(TREND_METRICS), MAX_WIDTH), 3.8))
    for axis, (native, title) in zip(axes, TREND_METRICS, strict=True):
        rows = points[points["native_name"] == native]
        for (design, target), group in rows.groupby(["design", "target"]):  # one line per build
            dates = pd.to_datetime(group["run_date"])
            axis.plot(dates, group["used"].astype(float), marker="o", label=f"{design} ({target})")
            dirty = group["git_dirty"].fillna(False).astype(bool).to_numpy()
            if dirty.any():  # a run from a tree with uncommitted changes: not reproducible from its commit
                axis.scatter(dates[dirty], group["used"].astype(float)[dirty], facecolors="none",
                             edgecolors="red", s=80, zorder=3)
        axis.set_title(title, fontsize=9)
        axis.set_ylabel(native)
        # whole days, at most four, level; the first kept clear of the y axis' labels
        axis.xaxis.set_major_locator(mdates.AutoDateLocator(minticks=2, maxticks={
            mdates.YEARLY: 4, mdates.MONTHLY: 4, mdates.DAILY: 4, mdates.HOURLY: 0, mdates.MINUTELY: 0,
            mdates.SECONDLY: 0, mdates.MICROSECONDLY: 0}))
        axis.xaxis.set_major_formatter(mdates.DateFormatter("%Y-%m-%d"))
        axis.tick_params(axis="x", labelsize=7)
        axis.margins(x=0.12)
        if not rows.empty:  # under the axis: a line per build, each named
            axis.legend(fontsize=7, ncol=2, loc="upper center", bbox_to_anchor=(0.5, -0.3), frameon=False)
    figure.suptitle("Trends over the recorded runs that changed them (a red ring: a run from a dirty tree)")
    figure.tight_layout()
    return save_figure(figure, directory, "trends")


def _unless_drawn(directory: Path, name: str, data: str, options: str,
                  draw: Callable[[], list[Path]]) -> list[Path]:
    """``draw()``, unless the figure's files are those drawn last time from the same data (as CSV text) and
    options (digest.unless_written): a no-op run skips drawing, most of its time."""
    return unless_written([matplotlib.__version__, _SOURCE, data, options, str(directory.resolve()), name], draw)


def write_plots(results: pd.DataFrame, store: pd.DataFrame, directory: Path,
                compare: tuple[str, ...] = DEFAULT_COMPARE, paper: bool = True) -> list[Path]:
    """Every plot of the project's results; ``paper``: the project declares the paper's designs (Fig. 9's
    comparison with the published tables is drawn only then, and Table 5 and Fmax are of its apps)."""
    # These three draw no run's date, commit or host: a rerun that measured the same draws nothing new.
    drawn = to_csv(results.drop(columns=["run_date", "git_commit", "host"], errors="ignore"))
    points = trend_points(store)
    layout = family_table.OWN if paper else family_table.derived(results)  # the designs with numbers to draw
    with_paper = [*_unless_drawn(directory, "fig9_resources", drawn, " ".join(compare),
                                 lambda: fig9(results, directory, compare))] if paper else []
    return [*with_paper,
            *_unless_drawn(directory, "families", drawn, "" if paper else "derived",
                           lambda: families(results, directory, layout)),
            *_unless_drawn(directory, "fmax", drawn, "" if paper else "every design",
                           lambda: fmax(results, directory) if paper else fmax(results, directory, designs=None)),
            *_unless_drawn(directory, "trends", to_csv(points), "", lambda: trends(points, directory))]
