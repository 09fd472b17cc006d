# SPDX-License-Identifier: MIT
"""The one record every parser emits: a resource count or a clock's Fmax, with provenance."""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields


@dataclass(frozen=True)
class Record:
    """One resource (or one clock's Fmax) that one tool reported in one file.

    ``resource`` is the normalized class (:mod:`robobench.taxonomy`); ``native_name`` and ``unit``
    keep what the tool called it. Fmax records have ``resource == "fmax_mhz"`` and ``used`` None.
    A breakdown line (Diamond's "PFU registers" under "Number of registers", Vivado's "LUT as Logic"
    under "Slice LUTs") names its ``parent``: totals sum only records without one.
    """

    file: str
    tool: str
    tool_version: str | None
    device: str | None
    family: str | None
    resource: str
    native_name: str
    unit: str | None
    used: float | None = None
    available: float | None = None
    percent: float | None = None
    clock: str | None = None
    fmax_mhz: float | None = None
    constraint_mhz: float | None = None
    met: bool | None = None
    capacity_source: str | None = None  # "rated" (robobench.taxonomy) or "tool" (the report's own)
    parent: str | None = None  # the native name this line is indented under (never sum a child with it)
    date: str | None = None  # when the tool wrote the report, as it printed it
    # an Fmax the report does not state but that is worked out from what it prints (ISE's clock-to-setup delay of a
    # design with no PERIOD constraint): True; None for every figure the report states
    derived: bool | None = None

    def as_dict(self) -> dict[str, object]:
        return asdict(self)


RECORD_COLUMNS = [f.name for f in fields(Record)]
