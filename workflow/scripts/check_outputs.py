"""The run's own acceptance check (CI runs it with the smoke profile): every figure exists as a real PDF
and PNG, and every table has the rows the configuration implies (one per point, per N and rate, per
stability case, per claim family...). Writes results/tables/check.tsv (table, expected, found, ok) and
fails, naming each shortfall, if anything is off. Run by the check_outputs rule."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import wf  # noqa: E402


def main(sm):
    wf.check(sm.input.sums)
    problems, rows = [], []
    for path in sm.input.figures:
        with open(path, "rb") as f:
            head = f.read(8)
        ok = head.startswith(b"%PDF") if path.endswith(".pdf") else head == b"\x89PNG\r\n\x1a\n"
        if not ok or os.path.getsize(path) < 1000:
            problems.append(f"{path}: not a complete {'PDF' if path.endswith('.pdf') else 'PNG'}")
    for path, expected in sm.params.expected.items():
        found = len(wf.read_tsv(path))
        ok = found == expected
        rows.append(dict(table=path, expected=expected, found=found, ok=ok))
        if not ok:
            problems.append(f"{path}: {found} rows, expected {expected}")
    cols = [("table", "-", "table"), ("expected", "1", "rows the configuration implies"),
            ("found", "1", "rows present"), ("ok", "1", "1 when they agree")]
    wf.write_text(sm.output.table, wf.tsv(f"Output check (profile {sm.params.profile})", cols, rows))
    wf.seal(sm.output.sidecar, [sm.output.table])
    if problems:
        wf.fail("; ".join(problems))
    print(f"check_outputs: {len(sm.input.figures)} figure files and {len(rows)} tables as expected", file=sys.stderr)


if __name__ == "__main__":
    main(wf.snakemake_args())
