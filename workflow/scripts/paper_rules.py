"""The claims table's frozen rules (workflow/config/claims.yaml), read once and checked for the keys used.

The workflow validates the whole file against workflow/schemas/claims.schema.yaml when it starts; this reader
repeats the check of what the scripts need, so that a script run by hand on an edited file fails loudly too.
"""
import os

import yaml

DEFAULT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "config", "claims.yaml")
SECTIONS = ("intervals", "windows", "fit", "branches", "values", "transitions", "calibration")


class RulesError(Exception):
    """The rules file is absent or lacks a section."""


def load(path=DEFAULT):
    try:
        with open(path, encoding="utf-8") as f:
            rules = yaml.safe_load(f)
    except OSError as e:
        raise RulesError(f"{path}: cannot read ({e.strerror})") from None
    if not isinstance(rules, dict):
        raise RulesError(f"{path}: not a mapping")
    absent = [s for s in SECTIONS if s not in rules]
    if absent:
        raise RulesError(f"{path}: missing section(s) {', '.join(absent)}")
    for cid, t in rules["transitions"].items():
        for key in ("column", "interval", "window", "sign", "kind", "size"):
            if key not in t:
                raise RulesError(f"{path}: transitions.{cid} lacks {key}")
        if t["interval"] not in rules["intervals"] or t["window"] not in rules["windows"]:
            raise RulesError(f"{path}: transitions.{cid} names an unknown interval or window")
    return rules
