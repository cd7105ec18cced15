"""The project's file formats: CSV, JSON, Markdown and LaTeX tables, each written atomically.

Every file a job or a sweep leaves is written to a temporary file beside it and renamed in one
step (``write_atomic``), so that a run cut off never leaves a file that looks finished. The
Markdown and LaTeX writers format a frame's cells the same way: NaN blank, booleans and
integers as they are, other reals in ``floatfmt``.
"""

from __future__ import annotations

import json
import math
import numbers
import os
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pandas as pd

FLOAT_FORMAT = "%.9g"
"""Every real number in a CSV file: nine significant digits, enough to read back the same text."""


def write_atomic(path: Path, write: Callable[[Path], None]) -> None:
    """``write(temporary path)`` next to ``path``, then rename it to ``path`` in one step."""
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        write(tmp)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


def write_csv(frame: pd.DataFrame, path: Path) -> None:
    """``frame`` as CSV, without its index, reals in ``FLOAT_FORMAT``, atomically."""
    write_atomic(path, lambda tmp: frame.to_csv(tmp, index=False, float_format=FLOAT_FORMAT))


def write_json(data: dict, path: Path) -> None:
    """``data`` as indented JSON, atomically."""
    write_atomic(path, lambda tmp: tmp.write_text(json.dumps(data, indent=2, sort_keys=True)))


def _cell(value: object, floatfmt: str) -> str:
    """One table cell: NaN/None blank, booleans and integers as is, other reals in ``floatfmt``."""
    if value is None or (isinstance(value, numbers.Real) and math.isnan(value)):
        return ""
    if isinstance(value, bool | np.bool_ | numbers.Integral):
        return str(value)
    if isinstance(value, numbers.Real):
        return format(float(value), floatfmt)
    return str(value)


def _cells(df: pd.DataFrame, floatfmt: str) -> tuple[list[str], list[list[str]], list[bool]]:
    """Header, formatted rows and which columns are numeric (right-aligned); no index."""
    header = [str(column) for column in df.columns]
    rows = [[_cell(v, floatfmt) for v in record] for record in df.itertuples(index=False)]
    numeric = [
        pd.api.types.is_numeric_dtype(df[c]) and not pd.api.types.is_bool_dtype(df[c])
        for c in df.columns
    ]
    return header, rows, numeric


def to_markdown(df: pd.DataFrame, floatfmt: str = ".3g") -> str:
    """``df`` as a GitHub Markdown table (no index; NaN blank); needs no ``tabulate``."""
    header, rows, numeric = _cells(df, floatfmt)

    def line(cells: list[str]) -> str:
        return "| " + " | ".join(cell.replace("|", r"\|") for cell in cells) + " |"

    rule = ["---:" if right else "---" for right in numeric]
    return "\n".join([line(header), line(rule), *map(line, rows)]) + "\n"


LATEX_ESCAPES = {
    "\\": r"\textbackslash{}",
    "&": r"\&",
    "%": r"\%",
    "$": r"\$",
    "#": r"\#",
    "_": r"\_",
    "{": r"\{",
    "}": r"\}",
    "~": r"\textasciitilde{}",
    "^": r"\textasciicircum{}",
}


def _latex_escape(text: str) -> str:
    return "".join(LATEX_ESCAPES.get(char, char) for char in text)


def to_latex(df: pd.DataFrame, floatfmt: str = ".3g") -> str:
    """``df`` as a booktabs ``tabular`` (no index; NaN blank); needs ``\\usepackage{booktabs}``.

    Written by hand: pandas' ``Styler.to_latex`` needs jinja2, which the project does not
    install.
    """
    header, rows, numeric = _cells(df, floatfmt)

    def line(cells: list[str]) -> str:
        return " & ".join(map(_latex_escape, cells)) + r" \\"

    spec = "".join("r" if right else "l" for right in numeric)
    body = [rf"\begin{{tabular}}{{{spec}}}", r"\toprule", line(header), r"\midrule"]
    return "\n".join([*body, *map(line, rows), r"\bottomrule", r"\end{tabular}"]) + "\n"
