#!/usr/bin/python3
"""Compare this run's manifest with a committed reference manifest (CI: the smoke profile's hashes must
not change unless results change). Every path of the reference must appear with the same sha256.
A file that cannot be bitwise identical across platforms has its reference copy committed beside the
manifest (workflow/reference/<profile>/<path>); when its hash differs, its numbers are compared with the
copy's within a relative tolerance instead (docs/workflow.md, "Checksummed intermediates"). Paths this run made that the
reference lacks are listed (a new output needs a new reference), as are reference paths it did not make.
usage: compare_manifest.py REFERENCE_MANIFEST [MANIFEST] [--rtol 1e-9]   (exit 1 on any difference)"""
import math
import os
import sys


def read_manifest(path):
    out = {}
    with open(path, encoding="utf-8") as f:
        for line in f:
            digest, _, p = line.rstrip("\n").partition("  ")
            out[p] = digest
    return out


def numbers_close(ref_path, path, rtol):
    """Same text apart from numbers, numbers within rtol (or both NaN). Returns (ok, first difference)."""
    with open(ref_path, encoding="utf-8") as a, open(path, encoding="utf-8") as b:
        la, lb = a.read().split("\n"), b.read().split("\n")
    if len(la) != len(lb):
        return False, f"{len(la)} lines in the reference, {len(lb)} here"
    for i, (x, y) in enumerate(zip(la, lb), 1):
        tx, ty = x.replace("\t", " ").split(" "), y.replace("\t", " ").split(" ")
        if len(tx) != len(ty):
            return False, f"line {i}: different fields"
        for u, v in zip(tx, ty):
            if u == v:
                continue
            try:
                fu, fv = float(u), float(v)
            except ValueError:
                return False, f"line {i}: '{u}' against '{v}'"
            if math.isnan(fu) and math.isnan(fv):
                continue
            if not abs(fu - fv) <= rtol * max(abs(fu), abs(fv)):
                return False, f"line {i}: {u} against {v} (beyond relative {rtol:g})"
    return True, ""


def main(argv):
    rtol = 1e-9
    if "--rtol" in argv:
        i = argv.index("--rtol")
        rtol = float(argv[i + 1])
        argv = argv[:i] + argv[i + 2:]
    if not 1 <= len(argv) <= 2:
        sys.exit(__doc__)
    ref_path = argv[0]
    here = argv[1] if len(argv) == 2 else "results/MANIFEST.sha256"
    ref, got = read_manifest(ref_path), read_manifest(here)
    copies = os.path.splitext(ref_path)[0]  # workflow/reference/MANIFEST.smoke -> ...MANIFEST.smoke/<path>
    bad = 0
    for p, digest in sorted(ref.items()):
        if p not in got:
            print(f"compare: {p}: in the reference, not made by this run", file=sys.stderr)
            bad += 1
        elif got[p] != digest:
            copy = os.path.join(copies, p)
            if os.path.isfile(copy):
                ok, why = numbers_close(copy, p, rtol)
                if ok:
                    print(f"compare: {p}: bytes differ, numbers within {rtol:g} of the reference copy")
                    continue
                print(f"compare: {p}: DIFFERS from the reference copy: {why}", file=sys.stderr)
            else:
                print(f"compare: {p}: sha256 DIFFERS from the reference", file=sys.stderr)
            bad += 1
    for p in sorted(set(got) - set(ref)):
        print(f"compare: {p}: made by this run, not in the reference", file=sys.stderr)
        bad += 1
    if bad:
        print(f"compare: {bad} difference(s) against {ref_path}", file=sys.stderr)
        return 1
    print(f"compare: all {len(ref)} files match {ref_path}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
