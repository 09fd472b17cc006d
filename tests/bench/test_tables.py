# SPDX-License-Identifier: MIT
"""The paper's tables from real results: the committed open-flow run (both configurations) plus a real Diamond
report imported as follower_1cam on ulx3s_diamond. Cells, published numbers and ratios by hand; the paper
architecture's block RAM equals the published; every empty cell says why; the published tables' own
inconsistencies are measured; LaTeX compiles and fits the page where TeX is installed."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pandas as pd
import pytest

from conftest import FIXTURES
from repository import REPOSITORY
from robobench.paper import published
from robobench.parsers.detect import parse_file
from robobench.publish import write_every_table
from robobench.results import provenance, read_builds, records_table
from robobench.schema import RESULTS, read_table
from robobench.store import latest_runs
from robobench.tables import TABLES, build_reasons, long_table, render, write_tables

MRP = FIXTURES / "diamond" / "diamond3.13_lfe5u85f_sdr_hls_top_impl.mrp"
COMMITTED = REPOSITORY / "reports" / "results.csv"
BUILDS = read_builds(COMMITTED)


@pytest.fixture(scope="module")
def results() -> pd.DataFrame:
    opened = read_table(COMMITTED, RESULTS)
    diamond = records_table(parse_file(MRP), "follower_1cam", "ulx3s_diamond", "diamond", provenance())
    return latest_runs(pd.concat([opened, diamond], ignore_index=True))


def cell(table: pd.DataFrame, app: str, resource: str, configuration: str) -> pd.Series:
    hit = table[(table["app"] == app) & (table["resource"] == resource) & (table["configuration"] == configuration)]
    assert len(hit) == 1, (app, resource, configuration)
    return hit.iloc[0]


def test_the_paper_architecture_maps_to_the_published_block_ram(results: pd.DataFrame) -> None:
    """The same memory architecture as the published designs, through this toolchain: 114 / 60 / 90 DP16KD, as
    the paper's Table 1 printed; this library's one packed buffer per camera is at the physical limit, 921,600 bits
    of 320x240 x 12 in 18,432-bit blocks: 50; 160x120: 12.5, so 13 a camera."""
    table = long_table(results, TABLES[0], published())
    for app, blocks, limit in (("follower_1cam", 114, 50), ("follower_2cam", 60, 26), ("tracker_3cam", 90, 39)):
        paper = cell(table, app, "RAM16K", "paper")
        assert paper["used"] == paper["published_used"] == blocks and paper["ratio"] == 1
        assert cell(table, app, "RAM16K", "library")["used"] == limit


def test_table1_compares_like_with_like(results: pd.DataFrame) -> None:
    table = long_table(results, TABLES[0], published())
    cells = cell(table, "follower_1cam", "Logic Slice", "library")
    yosys = results[(results["design"] == "follower_1cam") & (results["target"] == "ulx3s_vga")
                    & (results["tool"] == "yosys") & ~results["resource"].isin(["seconds", "peak_memory_mb"])]
    assert cells["used"] == yosys["used"].sum() and cells["published_used"] == 1846  # cells against cells
    packed = cell(table, "follower_1cam", "SLICE, packed", "library")
    assert packed["published_used"] == 437 and packed["published_table"] == 2  # slices against Diamond's slices
    comb = results[(results["design"] == "follower_1cam") & (results["target"] == "ulx3s_vga")
                   & (results["native_name"] == "TRELLIS_COMB")]["used"].iloc[0]
    assert comb / 2 <= packed["used"] <= comb, "packed SLICEs lie between perfect packing and one LUT a slice"
    markdown = render(table, TABLES[0], "md")
    assert "| SLICE, packed (SLICE sites nextpnr used) | paper architecture |" in markdown
    assert "|  | published, Table 2 | 437 (1 %) | 912 (2 %) | 2208 (5 %) |" in markdown
    assert "ratio ours / published (below 1: fewer resources)" in markdown


def test_table2_from_an_imported_diamond_report(results: pd.DataFrame) -> None:
    spec = TABLES[1]
    table = long_table(results, spec, published(), build_reasons(BUILDS))
    # The report: 1681 of 41820 SLICEs, 1 of 208 block RAMs, 22 of 205 PIO sites; published: 437, 192, 43.
    slices = cell(table, "follower_1cam", "Logic Slice", "library")
    assert (slices["used"], slices["published_used"], slices["ratio"]) == (1681, 437, round(1681 / 437, 2))
    assert slices["percent"] == pytest.approx(100 * 1681 / 41820, abs=0.01)
    assert cell(table, "follower_1cam", "RAM16K", "library")["used"] == 1
    assert cell(table, "follower_1cam", "IO Slice", "library")["published_used"] == 43
    missing = cell(table, "follower_2cam", "Logic Slice", "library")
    assert pd.isna(missing["used"]) and missing["missing"].startswith("not built: diamondc not on PATH")
    markdown = render(table, spec, "md")
    assert "| Logic Slice (SLICEs) | paper architecture | not built (a) | not built (a) | not built (a) |" in markdown
    assert "|  | this library | 1681 (4.02 %) | not built (a) | not built (a) |" in markdown
    assert "|  | ratio, this library / published | 3.85 |  |  |" in markdown
    assert ("- (a) not built: diamondc not on PATH (run on a licensed machine, or `robobench import` its "
            "reports)") in markdown


def test_every_format_is_written_with_its_reasons_and_checks(results: pd.DataFrame, tmp_path: Path) -> None:
    written = write_tables(results, tmp_path, BUILDS)
    assert sorted(p.name for p in written) == sorted(f"table{n}.{f}" for n in range(1, 5)
                                                     for f in ("md", "html", "tex", "csv"))
    tex = (tmp_path / "table2.tex").read_text()
    assert "\\toprule" in tex and "1681 (4.02 \\%)" in tex and "follower\\_1cam" in tex
    assert "\\label{tab:robobench-table2}" in tex and "(320$\\times$240)" in tex
    html = (tmp_path / "table3.html").read_text()
    assert html.count('class="missing"') == 3 * 4 * 2 + 3 * 4  # Vivado: Nexys4 both configurations, Zybo one
    assert "vivado not on PATH" in html
    table3 = (tmp_path / "table3.md").read_text()
    estimates = [line for line in table3.splitlines() if "| yosys-xc7 estimate," in line]
    assert len(estimates) == 4 * 2 + 4 and not [line for line in estimates if "not built" in line]
    assert "| BRAM 36K (36 Kbit tiles) | yosys-xc7 estimate, this library | 0 (0 %) | 0 (0 %) | 0 (0 %) |" in \
        table3, "a headless synthesis that lists no RAMB cell used none: yosys' stat prints only what is there"
    assert ("the XC7Z020's capacities (463 / 53200 = 0.87 %, 370 / 106400 = 0.35 %, 72 / 140 = 51.43 %, "
            "43 / 125 = 34.40 %") in table3, "the Nexys4 DDR's percentages are of the Zybo's part"
    assert "follower_2cam's Slice LUTs (463) repeats follower_1cam's" in table3
    assert "(114 / 208 = 54.81 %, printed 54" in (tmp_path / "table1.md").read_text()
    assert "| 1\u202f843\u202f200 (66 %) | 921\u202f600 (33 %) | 1\u202f267\u202f200 (45 %) |" in \
        (tmp_path / "table4.md").read_text(), "memory bits as integers with thousands separators"
    assert "55.2 %" in table3 and "34.40 %" in table3, "the paper's own precision"
    table4 = pd.read_csv(tmp_path / "table4.csv")
    assert table4[table4["resource"] != "M9K blocks"]["published_used"].notna().all(), "the paper printed no M9K"
    estimate = table4[table4["toolchain"] == "yosys-intel"]
    assert set(estimate[estimate["used"].isna()]["resource"]) == {"Memory bits"}, "yosys' M9K cells give no bits"


def test_latex_compiles_and_fits_the_page(results: pd.DataFrame, tmp_path: Path) -> None:
    """pdflatex on the five tables in a plain article: no error, no line wider than the text (the command:
    `pdflatex` a document with \\usepackage{booktabs,array} that \\input's reports/tables/table{1..5}.tex)."""
    if shutil.which("pdflatex") is None:
        pytest.skip("skipped: pdflatex not on PATH (.ci/run installs texlive-latex-base and -recommended)")
    write_every_table(results, tmp_path, BUILDS)
    document = tmp_path / "tables.tex"
    document.write_text("\\documentclass{article}\n\\usepackage{booktabs,array}\n\\begin{document}\n"
                        + "".join(f"\\input{{table{n}.tex}}\n" for n in range(1, 6)) + "\\end{document}\n")
    done = subprocess.run(["pdflatex", "-interaction=nonstopmode", "-halt-on-error", document.name],
                          cwd=tmp_path, capture_output=True, text=True, timeout=300)
    log = (tmp_path / "tables.log").read_text(errors="replace")
    assert done.returncode == 0, log[-3000:]
    assert "Overfull \\hbox" not in log, [line for line in log.splitlines() if "Overfull" in line]


def test_a_report_of_another_part_is_shown_with_its_part() -> None:
    """A Diamond map report of an LFE5UM-45F imported as follower_1cam: Table 2 is the LFE5U-85F's, so the cell
    names the part it was measured on and its percentage is of that part (6150 of the 45F's 21924 SLICEs)."""
    other = records_table(parse_file(FIXTURES / "diamond" / "diamond3.12.1_lfe5um45f_versa_ecp5_ae53.mrp"),
                          "follower_1cam", "ulx3s_diamond", "diamond", provenance())
    markdown = render(long_table(other, TABLES[1], published()), TABLES[1], "md",
                      parts={"ULX3S": "LFE5U-85F-6BG381C"})
    assert "|  | this library | 6150 (28.05 %) (b) |" in markdown
    assert ("- (b) measured on LFE5UM-45F-8BG381C, not the LFE5U-85F-6BG381C of this table: its percentages are "
            "of that part") in markdown


def test_tables_are_rendered_again_exactly_when_what_they_show_changes(results: pd.DataFrame, tmp_path: Path,
                                                                       monkeypatch) -> None:
    """A rerun that measured the same (only its date, commit and host are new) renders no table; a changed count
    renders them all, and their files are what a first render writes."""
    first = write_every_table(results, tmp_path, BUILDS)
    written = {path: path.read_bytes() for path in first}
    rendered = []
    monkeypatch.setattr("robobench.publish.write_tables", lambda *args: rendered.append(args) or [])
    rerun = results.assign(run_date="2030-01-01T00:00:00+00:00", git_commit="0" * 40, host="elsewhere")
    assert write_every_table(rerun, tmp_path, BUILDS) == first and rendered == []
    assert {path: path.read_bytes() for path in first} == written
    changed = results.copy()
    changed.loc[changed["used"].notna().idxmax(), "used"] += 1
    write_every_table(changed, tmp_path, BUILDS)
    assert len(rendered) == 1
