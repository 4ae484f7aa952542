"""Reading the workflow's figure tables (TSV) for the paper's claims and macros.

The paper's numbers come only from these tables, so a table that lacks a column the claims need, or holds a value
that is not a number, is a hard error naming the file, the line and the column: a silently skipped row would turn
into a wrong verdict. Empty cells, NA, nan and null mean "not measured" and read as None.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import wf  # noqa: E402  (the scripts' one TSV reader)

MISSING = {"", "na", "nan", "null", "none", "-"}


TableError = wf.TableError  # a table the paper needs is absent, malformed, or lacks a column


def die(message):
    """One-line failure, as every project tool reports it."""
    sys.stderr.write(f"paper: {message}\n")
    sys.exit(1)


def read_table(path, required=(), numeric=()):
    """Rows of a TSV file with a header line, as dicts (wf.parse_tsv); `#` lines are comments.

    `required` columns must be present; `numeric` columns (a subset of the header) are parsed as floats, missing
    values becoming None. Non-finite numbers other than the missing markers are errors.
    """
    header, table, numbers = wf.parse_tsv(path)
    absent = [c for c in required if c not in header]
    if absent:
        raise TableError(f"{path}: missing column(s) {', '.join(absent)} (has: {', '.join(header)})")
    rows = []
    for no, row in zip(numbers, table):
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
