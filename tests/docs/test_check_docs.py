"""check_docs.py finds what it is meant to find: a small repository with one good and one bad instance of
each kind of reference (file link, heading link, granpack option, make target, snakemake target), and a
pending document. Usage: /usr/bin/python3 tests/docs/test_check_docs.py build/bin/granpack"""
import io
import os
import sys
import tempfile
from contextlib import redirect_stderr, redirect_stdout

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check_docs  # noqa: E402

DOC = """# Title

## A heading, with punctuation

[good](other.md) [good anchor](#a-heading-with-punctuation) [web](https://example.org/x.md)
[dead](missing.md) [dead anchor](other.md#nowhere) [pending](docs/pending.md)

    granpack cna F.h5 --cutoff 1.255 --json
    build/bin/granpack generate ls --n 10 --growth-rate 1 --no-such-ls-option
    make test PROFILE=smoke && make nosuchtarget
    snakemake figures --config profile=smoke
    snakemake --profile workflow/profiles/local nosuchrule --config a=1 b=2

Inline: `granpack voronoi F.h5 --margin 2`, `granpack cna F.h5 --bogus`, `granpack frobnicate`,
`make -C paper all`, `make -C paper missing`.
"""


def main(granpack):
    check_docs.PENDING = {"docs/pending.md"}  # a document another branch brings: tolerated while absent
    with tempfile.TemporaryDirectory() as root:
        for path, text in {"README.md": DOC, "other.md": "# Other\n", "Makefile": "test: build\n\t@true\nbuild:\n",
                           "paper/Makefile": "all:\n", "fake_snakemake": "#!/bin/sh\nprintf 'figures\\npaper\\n'\n"}.items():
            os.makedirs(os.path.join(root, os.path.dirname(path)), exist_ok=True)
            with open(os.path.join(root, path), "w", encoding="utf-8") as f:
                f.write(text)
        os.chmod(os.path.join(root, "fake_snakemake"), 0o755)
        err = io.StringIO()
        with redirect_stderr(err), redirect_stdout(io.StringIO()):
            status = check_docs.main(["--root", root, "--granpack", granpack,
                                      "--snakemake", os.path.join(root, "fake_snakemake"), "README.md"])
    found = err.getvalue()
    expected = ["dead link missing.md", "dead link other.md#nowhere", "has no option --no-such-ls-option",
                "make nosuchtarget", "snakemake nosuchrule", "granpack cna has no option --bogus",
                "granpack frobnicate: no such subcommand", "make missing: no such target in paper/Makefile"]
    failures = [f"not reported: {e}" for e in expected if e not in found]
    lines = [line for line in found.splitlines() if line.strip()]
    if len(lines) != len(expected):
        failures.append(f"{len(lines)} problems reported, {len(expected)} expected:\n{found}")
    if status != 1:
        failures.append(f"exit status {status}, expected 1")
    for f in failures:
        print(f"FAIL {f}")
    print("ok" if not failures else f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(os.path.abspath(sys.argv[1])))
