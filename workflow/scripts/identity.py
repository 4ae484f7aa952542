"""A packing's identity, read back: the path of a packing below results/packings/ without its extension
(ls/n2000/g0.05/r1, lsa/n2000/g0.001/phi0.6/r1, jt/n2000/f0.85/c3e-06/r1, poisson/n2000/r1, exp/finney,
fcc/c4/eps1e-08, and the stability runs' ls/n250/g0.05/p1e+06 and jt/n250/c0.1). The workflow writes these
names in naming.smk; every rule and script that needs a part of one reads it here, by name, not by position.
Standard library only (snakemake and the aggregation scripts both import it)."""
import re

# After the kind, each part is a field: a lower-case prefix and its value.
FIELDS = {"n": "n", "g": "rate", "phi": "fraction", "f": "initial_fraction", "c": "contraction", "r": "replicate",
          "p": "pressure", "eps": "jitter"}
PART = re.compile(r"^(phi|eps|[a-z])(.+)$")


def parse(stem):
    """{kind, and the fields the name holds, as text}: e.g. parse("ls/n2000/g0.05/r1") =
    {"kind": "ls", "n": "2000", "rate": "0.05", "replicate": "1"}; an experiment's is {"kind": "exp",
    "name": ...}; a lattice's c is its cells per side (fcc/c<cells>/eps<jitter>)."""
    kind, _, rest = stem.partition("/")
    if kind == "exp":
        return {"kind": kind, "name": rest}
    out = {"kind": kind}
    for part in rest.split("/"):
        m = PART.match(part)
        if not m or m.group(1) not in FIELDS:
            raise ValueError(f"not a packing identity: {stem} (part {part!r})")
        out["cells" if kind == "fcc" and m.group(1) == "c" else FIELDS[m.group(1)]] = m.group(2)
    return out


def grains(stem):
    """N of a packing from its identity; None where the name does not say it (experiments)."""
    f = parse(stem)
    if "n" in f:
        return int(f["n"])
    if "cells" in f:
        return 4 * int(f["cells"]) ** 3
    return None
