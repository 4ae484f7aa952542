"""Reading the workflow's figure tables (TSV) for the paper's claims and macros.

The paper's numbers come only from these tables, so a table that lacks a column the claims need, or holds a value
that is not a number, is a hard error naming the file, the line and the column: a silently skipped row would turn
into a wrong verdict. Empty cells, NA, nan and null mean "not measured" and read as None.
"""
import math
import sys

MISSING = {"", "na", "nan", "null", "none", "-"}


class TableError(Exception):
    """A table the paper needs is absent, malformed, or lacks a column."""


def die(message):
    """One-line failure, as every project tool reports it."""
    sys.stderr.write(f"paper: {message}\n")
    sys.exit(1)


def read_table(path, required=(), numeric=()):
    """Rows of a TSV file with a header line, as dicts; `#` lines are comments.

    `required` columns must be present; `numeric` columns (a subset of the header) are parsed as floats, missing
    values becoming None. Non-finite numbers other than the missing markers are errors.
    """
    try:
        with open(path, encoding="utf-8") as f:
            lines = [line.rstrip("\n") for line in f]
    except OSError as e:
        raise TableError(f"{path}: cannot read ({e.strerror})") from None
    body = [(i + 1, line) for i, line in enumerate(lines) if line and not line.startswith("#")]
    if not body:
        raise TableError(f"{path}: no header line")
    header_no, header_line = body[0]
    header = header_line.split("\t")
    if len(set(header)) != len(header):
        raise TableError(f"{path}:{header_no}: duplicate column names")
    absent = [c for c in required if c not in header]
    if absent:
        raise TableError(f"{path}: missing column(s) {', '.join(absent)} (has: {', '.join(header)})")
    rows = []
    for no, line in body[1:]:
        cells = line.split("\t")
        if len(cells) != len(header):
            raise TableError(f"{path}:{no}: {len(cells)} cells, header has {len(header)}")
        row = dict(zip(header, cells))
        for c in numeric:
            if c in row:
                row[c] = parse_number(row[c], f"{path}:{no}: column {c}")
        rows.append(row)
    return rows


def parse_number(text, where):
    if text.strip().lower() in MISSING:
        return None
    try:
        value = float(text)
    except ValueError:
        raise TableError(f"{where}: not a number: {text!r}") from None
    if not math.isfinite(value):
        raise TableError(f"{where}: not finite: {text!r}")
    return value
