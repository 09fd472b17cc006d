# SPDX-License-Identifier: MIT
"""The plots and the HTML report of the committed run: every plot in PNG and SVG, one self-contained page with the
gate, the goals, the five tables and the plots inline; rendered by headless Chromium where one is installed."""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from repository import REPOSITORY
from robobench.cli import main
from robobench.plots import _unless_drawn, trend_points
from robobench.report import browser, write_report
from robobench.results import read_builds, read_results
from robobench.schema import RESULTS, read_table, to_csv

COMPARED = ("--compare", "quartus", "diamond")


@pytest.fixture(scope="module")
def reports(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("reports")
    shutil.copytree(REPOSITORY / "reports" / "baseline", out / "baseline")
    shutil.copytree(REPOSITORY / "reports" / "sim", out / "sim")  # `robobench sim`'s committed pictures
    # Fig. 9 of another pair than its default (the open flow and Diamond), which `robobench run` draws in other tests
    assert main(["report", "--results", str(REPOSITORY / "reports" / "results.csv"), "--reports", str(out),
                 *COMPARED]) == 0
    return out


def test_every_plot_in_both_formats(reports: Path) -> None:
    names = sorted(p.name for p in (reports / "plots").iterdir())
    assert names == sorted(f"{n}.{f}" for n in ("fig9_resources", "families", "fmax", "trends")
                           for f in ("png", "svg"))
    for png in (reports / "plots").glob("*.png"):
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000


def test_the_page_is_self_contained(reports: Path) -> None:
    page = (reports / "report.html").read_text()
    run = page[:page.index("<h2>Closed loop")]
    assert run.count("<svg") == 4 and page.count('class="paper-table"') == 5
    assert "Regression gate" in page and "PASS" in page  # the committed run against its own baseline
    assert not re.search(r'(src|href)="(https?:|file:|/)', page), "nothing fetched when the page opens"
    results = pd.read_csv(REPOSITORY / "reports" / "results.csv")
    assert str(results["git_commit"].iloc[0]) in page


def test_the_page_shows_the_closed_loop(reports: Path) -> None:
    """With `robobench sim`'s pictures under reports/sim (the committed ones), the page shows them inline too."""
    svgs, gifs = list((reports / "sim").glob("*.svg")), list((reports / "sim").glob("*.gif"))
    assert svgs and gifs
    page = (reports / "report.html").read_text()
    section = page[page.index("<h2>Closed loop"):]
    assert section.count("<svg") == len(svgs) and section.count('src="data:image/gif;base64,') == len(gifs)


def test_the_page_shows_what_the_gate_finds(reports: Path, tmp_path: Path) -> None:
    """The committed run against a baseline where follower_1cam took one DP16KD fewer: the page's gate fails and
    names the regression (against its own baseline the committed run passes: the test above). The page alone is
    written again, beside the run's plots and tables: the baseline changes nothing else."""
    shutil.copytree(REPOSITORY / "reports" / "baseline", tmp_path / "baseline")
    accepted = tmp_path / "baseline" / "results.csv"
    table = pd.read_csv(accepted, dtype=str, keep_default_na=False)
    block = ((table["design"] == "follower_1cam") & (table["target"] == "ulx3s") & (table["tool"] == "nextpnr-ecp5")
             & (table["native_name"] == "DP16KD"))
    assert block.sum() == 1
    table.loc[block, "used"] = str(float(table.loc[block, "used"].iloc[0]) - 1)
    table.to_csv(accepted, index=False)
    results_csv = REPOSITORY / "reports" / "results.csv"
    tables = [path.read_text() for path in sorted((reports / "tables").glob("*.html"))]
    plots = sorted((reports / "plots").glob("*.svg"))
    page = write_report(read_results(results_csv), tables, plots, tmp_path / "baseline", tmp_path / "report.html",
                        read_builds(results_csv), reports / "sim").read_text()
    assert "Regression gate" in page and "FAIL" in page
    rows = re.findall(r"<tr>(.*?)</tr>", page, re.S)
    assert [r for r in rows if "regression" in r and "follower_1cam" in r and "DP16KD" in r and ">ulx3s<" in r]


def test_headless_chromium_renders_it(reports: Path, tmp_path: Path) -> None:
    if browser() is None:
        pytest.skip("skipped: chromium not found (apt-get install chromium)")
    shot = tmp_path / "report.png"
    assert main(["report", "--results", str(REPOSITORY / "reports" / "results.csv"), "--reports", str(reports),
                 *COMPARED, "--screenshot", str(shot)]) == 0
    assert shot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and shot.stat().st_size > 20_000


# Run in the page once it has laid out at 1400 px: where the verdict, the goal counts and the first table stand in
# document order, every element reaching past the viewport, and every text of the pipeline's plots (the "Plots"
# section; matplotlib keeps them as SVG text) drawn under 9 px high.
MEASURE = """<script>
window.addEventListener("load", function () {
  var width = document.documentElement.clientWidth, all = Array.from(document.querySelectorAll("body *"));
  var first = function (test) { return all.findIndex(test); };
  var plots = all.filter(function (e) { return e.tagName === "H2" && e.textContent === "Plots"; })[0];
  var out = {
    width: width,
    verdict: first(function (e) { return e.tagName === "STRONG" && /^(PASS|FAIL)$/.test(e.textContent); }),
    counts: first(function (e) { return e.tagName === "P" && / goals met, /.test(e.textContent); }),
    table: first(function (e) { return e.tagName === "TABLE"; }),
    wide: all.filter(function (e) { return e.getBoundingClientRect().right > width + 0.5; })
             .map(function (e) { return e.tagName + "#" + (e.id || e.className || ""); }),
    texts: 0, small: []
  };
  for (var e = plots.nextElementSibling; e && e.tagName !== "H2"; e = e.nextElementSibling) {
    e.querySelectorAll("svg text").forEach(function (t) {
      var h = t.getBoundingClientRect().height;
      out.texts += 1;
      if (h < 9) out.small.push(h.toFixed(1) + " px: " + t.textContent.slice(0, 30));
    });
  }
  var pre = document.createElement("pre"); pre.id = "measured"; pre.textContent = JSON.stringify(out);
  document.body.appendChild(pre);
});
</script>"""


def measured_page(page: Path, tmp_path: Path) -> dict:
    import json

    chromium = browser()
    if chromium is None:
        pytest.skip("skipped: chromium not found (apt-get install chromium)")
    probe = tmp_path / "measured.html"
    probe.write_text(page.read_text().replace("</body>", MEASURE + "</body>"))
    dom = subprocess.run([chromium, "--headless", "--no-sandbox", "--disable-gpu", "--window-size=1400,1000",
                          "--virtual-time-budget=10000", "--dump-dom", probe.as_uri()],
                         capture_output=True, text=True, timeout=120).stdout
    found = re.search(r'<pre id="measured">(.*?)</pre>', dom, re.S)
    assert found, dom[-500:]
    return json.loads(found.group(1).replace("&amp;", "&").replace("&lt;", "<").replace("&gt;", ">"))


def test_the_page_reads_at_1400_px(reports: Path, tmp_path: Path) -> None:
    """In headless Chromium at 1400 px: the gate's verdict and the goal counts come before any table, nothing is
    wider than the window, and no text of a plot is under 9 px high."""
    seen = measured_page(reports / "report.html", tmp_path)
    assert 0 <= seen["verdict"] < seen["table"] and 0 <= seen["counts"] < seen["table"], seen
    assert seen["wide"] == []
    assert seen["texts"] > 300 and seen["small"] == []


def test_the_measure_can_fail(reports: Path, tmp_path: Path) -> None:
    """The same measure on a page whose first table comes before the verdict, with a plot too wide and its text
    too small, says all three."""
    page = (reports / "report.html").read_text()
    table = '<table><tr><td>x</td></tr></table>'
    tiny = '<figure><svg width="300" height="20"><text x="0" y="10" style="font-size:5px">tiny</text></svg></figure>'
    wide = '<div id="too-wide" style="width: 3000px">x</div>'
    wrong = page.replace("<h2>Regression gate</h2>", table + "<h2>Regression gate</h2>", 1) \
                .replace("<h2>Plots</h2>", "<h2>Plots</h2>" + tiny + wide, 1)
    (tmp_path / "wrong.html").write_text(wrong)
    seen = measured_page(tmp_path / "wrong.html", tmp_path)
    assert seen["table"] < seen["verdict"], seen
    assert "DIV#too-wide" in seen["wide"], seen["wide"]
    assert [text for text in seen["small"] if text.endswith(": tiny")], seen["small"]


def test_fig9_compares_any_two_toolchains(reports: Path, tmp_path: Path) -> None:
    from robobench.plots import fig9_series

    results = pd.read_csv(REPOSITORY / "reports" / "results.csv")
    series = fig9_series(results, ("yosys+nextpnr", "vivado"))
    assert list(series) == ["paper architecture, yosys+nextpnr", "this library, yosys+nextpnr",
                            "published, yosys+nextpnr", "published, vivado"]
    assert series["paper architecture, yosys+nextpnr"].loc["memory", "follower_1cam"] == 54.81  # 114 of 208
    assert series["published, vivado"].loc["logic", "tracker_3cam"] == 3.88  # Table 3, Nexys4 DDR, Slice LUTs
    assert series["published, yosys+nextpnr"].loc["memory", "follower_1cam"] == 54  # Table 1, RAM16K
    drawn = (reports / "plots" / "fig9_resources.svg").read_text()  # the module's report, with --compare
    assert "published, quartus" in drawn and "published, diamond" in drawn and "yosys+nextpnr" not in drawn
    assert main(["report", "--reports", str(tmp_path), "--compare", "icecube", "diamond"]) == 2


def test_the_same_results_render_to_the_same_bytes(reports: Path, tmp_path: Path) -> None:
    """A `robobench report` process writes byte-identical files to the module's render of the same results in
    another directory (plots included: SVG ids are salted, dates left out; the page names its baseline's path),
    so a commit of unchanged results shows no diff."""
    shutil.copytree(REPOSITORY / "reports" / "baseline", tmp_path / "baseline")
    shutil.copytree(REPOSITORY / "reports" / "sim", tmp_path / "sim")
    done = subprocess.run([sys.executable, "-m", "robobench.cli", "report", "--results",
                           str(REPOSITORY / "reports" / "results.csv"), "--reports", str(tmp_path), *COMPARED],
                          capture_output=True, text=True, cwd=REPOSITORY, timeout=300)
    assert done.returncode == 0, done.stderr

    def rendered(directory: Path) -> dict[Path, bytes]:
        return {p.relative_to(directory): p.read_bytes().replace(str(directory).encode(), b"REPORTS")
                for p in sorted(directory.rglob("*"))
                if p.is_file() and not {"baseline", "sim"} & set(p.relative_to(directory).parts)}

    mine, theirs = rendered(tmp_path), rendered(reports)
    assert mine.keys() == theirs.keys() and len(mine) > 20, sorted(mine)
    assert [name for name in mine if mine[name] != theirs[name]] == []


def test_a_figure_is_drawn_again_exactly_when_its_data_or_its_files_change(tmp_path: Path) -> None:
    """A no-op run skips drawing; new data, a figure's file edited or removed, each draws it again."""
    drawn = []

    def draw(data: pd.DataFrame) -> list[Path]:
        drawn.append(len(data))
        paths = [tmp_path / "figure.png", tmp_path / "figure.svg"]
        for path in paths:
            path.write_text(f"{len(data)} rows")
        return paths

    results = read_table(REPOSITORY / "reports" / "results.csv", RESULTS)
    fewer = results.head(10)
    for data in (results, results, fewer, fewer):
        _unless_drawn(tmp_path, "figure", to_csv(data), "", lambda data=data: draw(data))
    assert drawn == [len(results), len(fewer)]
    (tmp_path / "figure.svg").write_text("edited")
    _unless_drawn(tmp_path, "figure", to_csv(fewer), "", lambda: draw(fewer))
    (tmp_path / "figure.png").unlink()
    _unless_drawn(tmp_path, "figure", to_csv(fewer), "", lambda: draw(fewer))
    _unless_drawn(tmp_path, "figure", to_csv(fewer), "other options", lambda: draw(fewer))
    assert drawn == [len(results), len(fewer), len(fewer), len(fewer), len(fewer)]


def test_a_trend_has_a_point_per_run_that_changed_it() -> None:
    """A rerun that measured the same count adds no point (so a no-op run draws no new trend); a change does, and
    a count that comes back is a change too."""
    row = {"target": "ulx3s", "tool": "nextpnr-ecp5", "native_name": "TRELLIS_COMB", "git_dirty": False}
    runs = [("a", "2026-01-0{}T00:00:00", used) for used in (100, 100, 90, 90, 100)]
    store = pd.DataFrame([{**row, "design": design, "run_date": date.format(day), "used": float(used)}
                          for day, (design, date, used) in enumerate(runs, start=1)]
                         + [{**row, "design": "a", "native_name": "SB_LUT4", "run_date": "2026-01-01T00:00:00",
                             "used": 5.0, "tool": "yosys"}])
    points = trend_points(store)
    assert points["used"].tolist() == [100, 90, 100]
    assert points["run_date"].tolist() == ["2026-01-01T00:00:00", "2026-01-03T00:00:00", "2026-01-05T00:00:00"]
