# The names of things: one path scheme for every packing (its identity, so a packing is one file whichever
# figure asks for it), the seed derived from that name, and where each job's files, sidecars and timings go.
# identity.py reads a name back; nothing else takes one apart.
import hashlib


def fmt(x):
    """The canonical text of a parameter in paths and on granpack's command line (shortest %g form)."""
    text = format(float(x), "g")
    if float(text) != float(x):
        sys.exit(f"granpack workflow: parameter {x!r} needs more than 6 significant digits")
    return text


def seed(identity):
    """A 63-bit seed from the base seed and a packing's identity (its path below results/packings)."""
    digest = hashlib.sha256(f"{config['seed']}/{identity}".encode()).digest()
    return int.from_bytes(digest[:8], "big") >> 1


def sums(kind, stem):
    """The sidecar of the job of KIND (packings, voronoi, cna, tables, ...) that made STEM's files."""
    return f"results/sha256/{kind}/{stem}.sha256"


def timing(kind, stem, ext="tsv"):
    return f"results/timing/{kind}/{stem}.{ext}"


# --- the packings: one name per packing ---------------------------------------------------------------------
def ls_stem(n, g, rep):
    return f"ls/n{n}/g{fmt(g)}/r{rep}"


def lsa_stem(n, g, phi, rep):
    return f"lsa/n{n}/g{fmt(g)}/phi{fmt(phi)}/r{rep}"


def jt_stem(n, c, rep, phi0=None):
    """JT from the generator's initial fraction (0.74), or annealed from a higher one (phi0)."""
    return f"jt/n{n}/c{fmt(c)}/r{rep}" if phi0 is None else f"jt/n{n}/f{fmt(phi0)}/c{fmt(c)}/r{rep}"


def poisson_stem(n, rep):
    return f"poisson/n{n}/r{rep}"


def exp_stem(name):
    return f"exp/{name}"


def fcc_stems():
    return [f"fcc/c{ST['fcc']['cells']}/eps{fmt(e)}" for e in ST["fcc"]["jitters"]]


def stability_ls_stems():
    s = ST["ls_pressure"]
    return [f"ls/n{s['n']}/g{fmt(s['rate'])}/p{fmt(p)}" for p in s["pressures"]]


def stability_jt_stems():
    s = ST["jt_contraction"]
    return [f"jt/n{s['n']}/c{fmt(c)}" for c in s["contractions"]]


def reps(count):
    return range(1, count + 1)


def packing(stem):
    return f"results/packings/{stem}.h5"


def analysis(stem, what):
    return f"results/analysis/{stem}.{what}.json"


def stem_of(path, below, ext):
    """The identity in an output path: results/packings/ls/n2000/g0.05/r1.h5 -> ls/n2000/g0.05/r1."""
    return str(path)[len(below):-len(ext)]


def packing_seed(wildcards, output):
    """The seed of the packing a generate job makes: from its identity, read off the job's own output."""
    return seed(stem_of(output.h5, "results/packings/", ".h5"))


WILDCARDS = dict(n=r"[0-9]+", rep=r"[0-9]+", cells=r"[0-9]+", g=r"[0-9.e+-]+", phi=r"[0-9.e+-]+", c=r"[0-9.e+-]+",
                 eps=r"[0-9.e+-]+", p=r"[0-9.e+-]+",
                 name=r"[a-z0-9_]+", stem=r"(ls|lsa|jt|poisson|exp|fcc)/[A-Za-z0-9_./+-]+")


def grains(stem):
    """N of a packing from its name (experiments: a generous default for resources)."""
    return identity.grains(stem) or 200000


def import_options(e):
    """granpack import's geometry options for an experimental sample."""
    opts = ["--bounded"] if e["boundary"] == "bounded" else ["--periodic", fmt(e["box"])]
    opts += ["--diameter", fmt(e["diameter"])]
    if "columns" in e:
        opts += ["--columns", e["columns"]]
    return " ".join(opts)


def margin_option(stem):
    """Bounded samples (the experiments) get the interior margin; periodic packings have no boundary."""
    return f"--margin {fmt(config['voronoi']['margin'])}" if identity.parse(stem)["kind"] == "exp" else ""
