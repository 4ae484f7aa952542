# The configuration: workflow/config/config.yaml (the Snakefile's configfile), then the profile's file on top
# (Snakemake's own configfile merge: recursive, and --config is applied again after it), validated against
# the schema; and the figure registry (workflow/config/figures.yaml), checked against the configuration.
import sys
from pathlib import Path

import yaml
from snakemake.logging import logger
from snakemake.utils import validate

if not Path("workflow", "Snakefile").is_file():
    sys.exit("granpack workflow: run snakemake from the repository root (where workflow/Snakefile is)")
sys.path.insert(0, str(Path(workflow.basedir, "scripts")))
import identity  # noqa: E402  (a packing's name read back: shared with the scripts)


PROFILE = str(config.get("profile", "default"))
_profile_file = Path(workflow.basedir, "config", "profiles", f"{PROFILE}.yaml")
if not _profile_file.is_file():
    sys.exit(f"granpack workflow: unknown profile '{PROFILE}' (no {_profile_file})")


configfile: str(_profile_file)


validate(config, "../schemas/config.schema.yaml")

GRANPACK = config["granpack"]
JOB = "workflow/scripts/job.sh"
PYTHON = sys.executable  # Debian's /usr/bin/python3 (snakemake's own), never the python3 on PATH
S = config["static"]
GL = config["global"]
SP = config["speed"]
ST = config["stability"]


# --- the figure registry ---------------------------------------------------------------------------------
with open(Path(workflow.basedir, "config", "figures.yaml"), encoding="utf-8") as _f:
    FIGS = {fig: dict(entry, id=fig) for fig, entry in yaml.safe_load(_f).items()}
FIGURES = list(FIGS)
CHECKSUMMED_FIGURES = [f for f in FIGURES if FIGS[f].get("checksummed", True)]
_targets = sorted(f for f in FIGURES if "precision" in FIGS[f])
if sorted(config["precision"]) != _targets:
    sys.exit(f"granpack workflow: profile {PROFILE} sets precision targets for {', '.join(sorted(config['precision']))};"
             f" the figure registry (workflow/config/figures.yaml) asks for {', '.join(_targets)}")


def figures_of(rule_name):
    """The registry's entries of the figures a rule writes, in registry order."""
    return [FIGS[f] for f in FIGURES if FIGS[f]["rule"] == rule_name]


# --- experiments: present ones are used, missing ones reported ----------------------------------------------
EXPERIMENTS = {e["name"]: e for e in config["experiments"]}
PRESENT = [e["name"] for e in config["experiments"] if Path(e["path"]).is_file()]
MISSING = [e["name"] for e in config["experiments"] if e["name"] not in PRESENT]
if MISSING:
    logger.warning("granpack workflow: experimental samples missing (reported as missing in the figure tables, "
                   "not replaced): " + ", ".join(f"{m} ({EXPERIMENTS[m]['path']})" for m in MISSING))


def counts_at(table, known, what):
    """Check that every key of an override table (static.replicates_at, global.runs_at) names a point."""
    unknown = sorted(set(table) - set(known))
    if unknown:
        sys.exit(f"granpack workflow: {what} names {', '.join(unknown)}: not a point of profile {PROFILE}"
                 f" (its points: {', '.join(known)})")
    return table
