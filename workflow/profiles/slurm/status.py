#!/usr/bin/python3
"""Snakemake --cluster-status for SLURM: map a job's state (sacct, or scontrol while it is young) to
running / success / failed, so that jobs SLURM kills (time limit, memory, node failure) are seen as failed
instead of waited for. usage: status.py JOBID"""
import subprocess
import sys

job = sys.argv[1].split(";")[0]
RUNNING = {"PENDING", "CONFIGURING", "COMPLETING", "RUNNING", "SUSPENDED", "REQUEUED", "RESIZING", "PREEMPTED"}


def state():
    try:
        out = subprocess.run(["sacct", "-j", job, "--format", "State", "--noheader", "--parsable2", "-X"],
                             capture_output=True, text=True, timeout=30).stdout.split()
        if out:
            return out[0].split()[0]
    except (OSError, subprocess.TimeoutExpired):
        pass
    try:
        out = subprocess.run(["scontrol", "show", "job", job], capture_output=True, text=True, timeout=30).stdout
        for token in out.split():
            if token.startswith("JobState="):
                return token.split("=", 1)[1]
    except (OSError, subprocess.TimeoutExpired):
        pass
    return "PENDING"  # not visible yet: ask again later


s = state()
print("success" if s == "COMPLETED" else "running" if s in RUNNING else "failed")
