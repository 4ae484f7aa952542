#!/usr/bin/python3
"""Snakemake --cluster-status for SLURM: map a job's state (sacct, or scontrol where accounting is off or the
job is young) to running / success / failed, so that jobs SLURM kills (time limit, memory, node failure) are
seen as failed instead of waited for. A job the controller no longer knows (scontrol: invalid job id; it
forgets finished jobs after MinJobAge) and accounting cannot name is failed: snakemake only asks about jobs
sbatch submitted, so it existed, and the outputs' sidecars decide whether the rerun had anything to redo.
usage: status.py JOBID"""
import subprocess
import sys

job = sys.argv[1].split(";")[0]
RUNNING = {"PENDING", "CONFIGURING", "COMPLETING", "RUNNING", "SUSPENDED", "REQUEUED", "RESIZING", "PREEMPTED"}


def run(cmd):
    try:
        return subprocess.run(cmd, capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.TimeoutExpired):
        return None


def state():
    r = run(["sacct", "-j", job, "--format", "State", "--noheader", "--parsable2", "-X"])
    if r is not None and r.returncode == 0 and r.stdout.split():
        return r.stdout.split()[0]
    r = run(["scontrol", "show", "job", job])
    if r is None:
        return "PENDING"  # the controller did not answer: ask again later
    for token in r.stdout.split():
        if token.startswith("JobState="):
            return token.split("=", 1)[1]
    if "Invalid job id" in r.stderr:
        return "FORGOTTEN"
    return "PENDING"


s = state()
print("success" if s == "COMPLETED" else "running" if s in RUNNING else "failed")
