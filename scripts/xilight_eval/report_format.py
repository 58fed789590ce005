"""Number and table formatting shared by the report's sections (report.py and the modules it reads).

Everything here turns a measured value into the text docs/results.md quotes: significant digits,
milliseconds, signed biases, Markdown tables, the span of a sorted list, and the mark of an
extrapolated value. ``_by`` selects a sweep's points by their fields.
"""

from __future__ import annotations

import numpy as np

from . import compare


def _f(x: float, digits: int = 3) -> str:
    """Significant digits, never scientific notation for the magnitudes in this report."""
    if x == 0 or not np.isfinite(x):
        return f"{x:g}"
    decimals = max(0, digits - 1 - int(np.floor(np.log10(abs(x)))))
    return f"{x:.{decimals}f}"


def _ms(x: float) -> str:
    return f"{x:.0f}" if x >= 100 else _f(x)


def _table(header: list[str], rows: list[list[str]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(lines)


def _by(points: list[dict], **where) -> list[dict]:
    return [p for p in points if all(p[k] == v for k, v in where.items())]


def _signed(x: float) -> str:
    return ("+" if x >= 0 else "-") + _f(abs(x), 2)


def _span(values: list[tuple[str, dict]]) -> str:
    """'a (point) to b (point)', or 'a (point)' when there is one."""
    words = [f"{v} ({p['label']})" for v, p in (values[0], values[-1])]
    return words[0] if len(values) == 1 else f"{words[0]} to {words[1]}"


def _extrapolated(value: compare.Interpolated) -> str:
    return " (extrapolated)" if value.extrapolated else ""
