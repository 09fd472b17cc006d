# SPDX-License-Identifier: MIT
"""icetime (IceStorm) timing report: ``Total path delay: X ns (Y MHz)`` of the critical path.

icetime names neither the device nor the clock, and checks no constraint: those fields stay empty.
"""

from __future__ import annotations

import re

from robobench.errors import ParseError
from robobench.parsers.common import Reader, RecordMaker, report_lines, require_complete
from robobench.records import Record
from robobench.taxonomy import OPEN_FLOW

TITLE = "icetime topological timing analysis report"
TOTAL = re.compile(r"^Total path delay: (?P<ns>\d+(?:\.\d+)?) ns \((?P<mhz>\d+(?:\.\d+)?) MHz\)\s*$")


def parse_report(text: str, path: str) -> list[Record]:
    require_complete(text, path)
    lines = report_lines(text)
    if not any(line.strip() == TITLE for line in lines[:5]):
        raise ParseError(path, 1, repr(TITLE), repr(lines[0][:40]))
    totals = [match for match in map(TOTAL.match, lines) if match]
    if not totals:
        raise ParseError(path, len(lines), "'Total path delay: X ns (Y MHz)'", "none")
    maker = RecordMaker(path, "icetime", None, None, OPEN_FLOW, family="iCE40")
    return [maker.fmax("critical path", None, float(totals[-1].group("mhz")), None, None)]


READERS = (Reader("icetime report", lambda n, h: TITLE in h[:300], parse_report, (".rpt",)),)
