#!/usr/bin/python3
"""The outcome of a command that is allowed to fail (the stability jobs: where a method breaks is a result):
{"exit_status": N, "message": last stderr line}, progress records ("progress: ...", which carry timings) skipped.
usage: status_json.py STATUS STDERR_FILE"""
import json
import sys

status, err_path = int(sys.argv[1]), sys.argv[2]
with open(err_path, encoding="utf-8", errors="replace") as f:
    lines = [line.strip() for line in f if line.strip() and not line.startswith("progress:")]
print(json.dumps({"exit_status": status, "message": lines[-1] if lines else ""}))
