#!/usr/bin/python3
"""Split one granpack JSON object (the --json stdout of a subcommand) in two: the keys that are the same
between identical runs go to the stored, checksummed file; the timing keys (wall_seconds, anything per
second or in seconds of wall clock) go to the timing record under results/timing/, outside the manifest.
Key order and the 17-digit number text are kept: the stored part is copied, not re-formatted.

usage: split_json.py RAW STORED TIMING"""
import json
import os
import sys

import wf

TIMING_SUFFIXES = ("_seconds", "_per_second")


def is_timing(key):
    return key.endswith(TIMING_SUFFIXES)


def main(raw_path, stored_path, timing_path):
    with open(raw_path, encoding="utf-8") as f:
        text = f.read()
    try:
        # Keep each number's text exactly as granpack printed it (17 significant digits).
        obj = json.loads(text, parse_float=lambda s: _Number(s), parse_int=lambda s: _Number(s))
    except json.JSONDecodeError as e:
        sys.exit(f"split_json: {raw_path}: not one JSON object ({e})")
    if not isinstance(obj, dict):
        sys.exit(f"split_json: {raw_path}: expected a JSON object")
    stored = {k: v for k, v in obj.items() if not is_timing(k)}
    timing = {k: v for k, v in obj.items() if is_timing(k)}
    _write(stored_path, stored)
    _write(timing_path, timing)
    os.remove(raw_path)


class _Number(str):
    """A JSON number kept as its source text."""


def _dump(v):
    if isinstance(v, _Number):
        return str(v)
    if isinstance(v, dict):
        return "{" + ", ".join(json.dumps(k) + ": " + _dump(x) for k, x in v.items()) + "}"
    if isinstance(v, list):
        return "[" + ", ".join(_dump(x) for x in v) + "]"
    return json.dumps(v)


def _write(path, obj):
    wf.write_text(path, _dump(obj) + "\n")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
