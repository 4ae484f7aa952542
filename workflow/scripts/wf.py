"""What the aggregation scripts share: checking the sidecars of what they read, sealing what they write
(atomically: temporary + rename, then the sidecar last), TSV tables whose header names each column's unit,
and the bootstrap. Standard library only; run by Debian's /usr/bin/python3 (snakemake's own interpreter)."""
import hashlib
import json
import math
import os
import random
import secrets
import socket
import sys

NAN = float("nan")


class WorkflowError(SystemExit):
    """A one-line failure of an aggregation step."""


def fail(message):
    raise WorkflowError(f"{os.path.basename(sys.argv[0] or 'aggregate')}: {message}")


# --- checksums ---------------------------------------------------------------------------------------------
def sha256_file(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def check(sidecars):
    """Rehash every file the sidecars list; stop naming each mismatch or missing file."""
    bad = []
    for s in sidecars:
        if not os.path.isfile(s):
            bad.append(f"{s}: no sidecar")
            continue
        with open(s, encoding="utf-8") as f:
            for line in f:
                digest, _, path = line.rstrip("\n").partition("  ")
                if not os.path.isfile(path):
                    bad.append(f"{path}: missing (listed in {s})")
                elif sha256_file(path) != digest:
                    bad.append(f"{path}: MISMATCH against {s} (changed after it was made)")
    if bad:
        fail("checksum: " + "; ".join(bad))


def seal(sidecar, files):
    """Write the sidecar (sha256sum format, repository-relative paths) of files already in place."""
    for p in files:
        if os.path.isabs(p):
            fail(f"{p}: paths must be repository-relative")
    write_text(sidecar, "".join(f"{sha256_file(p)}  {p}\n" for p in files))


def write_text(path, text):
    """Write text to path atomically and exclusively (docs/io-rules.md): a temporary beside it that no one can
    predict, created with O_EXCL|O_NOFOLLOW, renamed over path only when complete; a path that exists and is
    not a regular file is refused."""
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    if os.path.islink(path) or (os.path.lexists(path) and not os.path.isfile(path)):
        fail(f"refusing to write {path}: it exists and is not a regular file")
    host = "".join(c if c.isalnum() or c == "-" else "_" for c in socket.gethostname())[:64] or "unknown"
    tmp = f"{path}.tmp.{host}.{os.getpid()}.{secrets.token_hex(8)}"
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_NOFOLLOW, 0o666)
    try:
        with open(fd, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        if os.path.lexists(tmp):
            os.unlink(tmp)
        raise


def read_json(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


# --- tables ------------------------------------------------------------------------------------------------
def number(x):
    """A table cell: integers as integers, floats at 17 significant digits (they round-trip), NaN as NaN."""
    if x is None:
        return "NaN"
    if isinstance(x, bool):
        return "1" if x else "0"
    if isinstance(x, int):
        return str(x)
    if isinstance(x, float):
        return "NaN" if not math.isfinite(x) else format(x, ".17g")
    return str(x)


def tsv(title, columns, rows, notes=()):
    """A table: '#' lines (title, notes, then 'column: unit, meaning' for each column), one header line of
    column names, then one tab-separated line per row. columns = [(name, unit, meaning)]."""
    out = [f"# {title}"]
    out += [f"# {n}" for n in notes]
    out += [f"# {name}: {unit}; {meaning}" for name, unit, meaning in columns]
    out.append("\t".join(name for name, _, _ in columns))
    for r in rows:
        out.append("\t".join(number(r.get(name)) for name, _, _ in columns))
    return "\n".join(out) + "\n"


class TableError(ValueError):
    """A table is absent or malformed; the message names the file (and the line)."""


def parse_tsv(path):
    """The one TSV reader of the scripts: (header, rows as dicts of strings, each row's line number) of a table
    with one header line ('#' lines and empty lines skipped; NaN kept as 'NaN'). A row whose cell count is not
    the header's, or a repeated column name, is an error: a silently shifted cell would be a wrong number."""
    try:
        with open(path, encoding="utf-8") as f:
            lines = [line.rstrip("\n") for line in f]
    except OSError as e:
        raise TableError(f"{path}: cannot read ({e.strerror})") from None
    body = [(i + 1, line) for i, line in enumerate(lines) if line and not line.startswith("#")]
    if not body:
        raise TableError(f"{path}: no header line")
    header_no, header_line = body[0]
    header = header_line.split("\t")
    if len(set(header)) != len(header):
        raise TableError(f"{path}:{header_no}: duplicate column names")
    rows, numbers = [], []
    for no, line in body[1:]:
        cells = line.split("\t")
        if len(cells) != len(header):
            raise TableError(f"{path}:{no}: {len(cells)} cells, header has {len(header)}")
        rows.append(dict(zip(header, cells)))
        numbers.append(no)
    return header, rows, numbers


def read_tsv(path):
    """Rows of a table written by tsv() as dicts of strings (NaN kept as 'NaN')."""
    return parse_tsv(path)[1]


def to_float(s):
    try:
        return float(s)
    except (TypeError, ValueError):
        return NAN


# --- statistics --------------------------------------------------------------------------------------------
def mean(xs):
    xs = [x for x in xs if x is not None and math.isfinite(x)]
    return sum(xs) / len(xs) if xs else NAN


def std(xs):
    xs = [x for x in xs if x is not None and math.isfinite(x)]
    if len(xs) < 2:
        return NAN
    m = sum(xs) / len(xs)
    return math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1))


def rng_for(base_seed, label):
    """A Mersenne Twister seeded from the base seed and what is being resampled: the same resamples on
    every machine (random.Random's algorithm and its seeding from an int are fixed)."""
    digest = hashlib.sha256(f"{base_seed}/{label}".encode()).digest()
    return random.Random(int.from_bytes(digest[:8], "big"))


def bootstrap(samples, statistic, resamples, rng):
    """Standard error of statistic(samples) by resampling the samples with replacement; NaN with fewer
    than 2 samples (a single sample has no replicate scatter)."""
    n = len(samples)
    if n < 2:
        return NAN
    values = []
    for _ in range(resamples):
        v = statistic([samples[rng.randrange(n)] for _ in range(n)])
        if v is not None and math.isfinite(v):
            values.append(v)
    return std(values) if len(values) >= 2 else NAN


def bootstrap_values(samples, statistic, resamples, rng):
    n = len(samples)
    return [statistic([samples[rng.randrange(n)] for _ in range(n)]) for _ in range(resamples)]


def quantile(sorted_xs, q):
    """Linear-interpolation quantile of an already sorted list."""
    if not sorted_xs:
        return NAN
    pos = q * (len(sorted_xs) - 1)
    lo = math.floor(pos)
    hi = min(lo + 1, len(sorted_xs) - 1)
    return sorted_xs[lo] + (sorted_xs[hi] - sorted_xs[lo]) * (pos - lo)


def snakemake_args():
    """The snakemake object of a script: directive (these scripts are only run that way); stderr goes to the
    rule's log."""
    sm = sys.modules["__main__"].__dict__.get("snakemake")
    if sm is None:
        fail("run me from the workflow (a script: directive)")
    if sm.log:
        os.makedirs(os.path.dirname(sm.log[0]) or ".", exist_ok=True)
        sys.stderr = open(sm.log[0], "w", encoding="utf-8")
    return sm
