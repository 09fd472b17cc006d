# SPDX-License-Identifier: MIT
"""Each plot of the committed run, drawn as a run draws it: no two of its texts overlap (matplotlib's own text
extents, as drawn), and every series it draws is named in a legend."""

from __future__ import annotations

from pathlib import Path

import pytest

from repository import REPOSITORY
from robobench import plots
from robobench.results import read_results
from robobench.store import latest_runs, measured

RESULTS = read_results(REPOSITORY / "reports" / "results.csv")
STORE = measured(REPOSITORY / "reports" / "store.csv")


def drawn(monkeypatch: pytest.MonkeyPatch, draw) -> list[dict]:
    """What the checks find in each figure ``draw`` saves, measured as it is about to be saved."""
    found = []
    save = plots.save_figure

    def keep(figure, directory: Path, name: str) -> list[Path]:
        figure.canvas.draw()
        found.append({"texts": len(texts(figure)), "overlaps": overlaps(figure), "unnamed": unnamed_series(figure)})
        return save(figure, directory, name)

    monkeypatch.setattr(plots, "save_figure", keep)
    draw()
    return found


def texts(figure) -> list:
    """Every text the figure shows: titles, tick labels, bar labels, legends."""
    return [t for t in figure.findobj(match=lambda a: a.__class__.__name__ in ("Text", "Annotation"))
            if t.get_visible() and t.get_text().strip()]


def overlaps(figure) -> list[tuple[str, str]]:
    renderer = figure.canvas.get_renderer()
    boxes = [(t.get_text(), t.get_window_extent(renderer)) for t in texts(figure)]
    hits = []
    for i, (first, a) in enumerate(boxes):
        for second, b in boxes[i + 1:]:
            if a.width and b.width and a.overlaps(b) and first != second:
                hits.append((first, second))
    return hits


def unnamed_series(figure) -> list[str]:
    """Every labelled bar group and line of the figure whose label no legend of it shows."""
    legends = [*figure.legends, *(axis.get_legend() for axis in figure.axes if axis.get_legend())]
    shown = {text.get_text() for legend in legends for text in legend.get_texts()}
    labels = {artist.get_label() for axis in figure.axes for artist in [*axis.containers, *axis.lines]}
    return sorted(label for label in labels if label and not label.startswith("_") and label not in shown)


LATEST = latest_runs(STORE)
FIGURES = {
    "fig9_resources": lambda d: plots.fig9(LATEST, d),
    "families": lambda d: plots.families(LATEST, d),
    "fmax": lambda d: plots.fmax(LATEST, d),
    "trends": lambda d: plots.trends(plots.trend_points(STORE), d),
}


@pytest.mark.parametrize("name", FIGURES)
def test_a_plot_is_readable(name: str, monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    (seen,) = drawn(monkeypatch, lambda: FIGURES[name](tmp_path))
    assert seen["texts"] > 10
    assert seen["overlaps"] == []
    assert seen["unnamed"] == []


def test_the_checks_can_fail() -> None:
    """Two labels drawn on one spot overlap; a labelled line with no legend is unnamed."""
    figure, axis = plots.subplots()
    axis.text(0.5, 0.5, "one")
    axis.text(0.5, 0.5, "two")
    axis.plot([0, 1], [0, 1], label="a series")
    figure.canvas.draw()
    assert ("one", "two") in overlaps(figure)
    assert unnamed_series(figure) == ["a series"]
