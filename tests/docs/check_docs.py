"""Every Markdown document of the repository against the repository itself: each link to a file (and to a
heading in a Markdown file) must resolve; each `granpack SUB --opt` quoted in code must be an option of that
subcommand's --help; each `make X` a target of the Makefile it names; each `snakemake ... TARGET` a rule of
`snakemake --list`. One line per problem on stderr, exit 1 if any.

Usage: /usr/bin/python3 tests/docs/check_docs.py --root REPO --granpack build/bin/granpack"""
import argparse
import os
import re
import subprocess
import sys

# Documents other branches are writing, linked before they land. A link to one of these may dangle until
# it is merged; THE LEAD REMOVES EACH ENTRY WHEN ITS FILE IS MERGED (then the link is checked like any other).
PENDING = set()

SKIP_DIRS = {".git", "build", "results", ".snakemake", "node_modules"}
LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")
INLINE_CODE = re.compile(r"`([^`]+)`")
SNAKEMAKE_VALUE_OPTIONS = {"--profile", "--cores", "-c", "--jobs", "-j", "--directory", "-d", "--snakefile",
                           "-s", "--configfile", "--configfiles"}


def documents(root):
    out = []
    for base, dirs, files in os.walk(root):
        dirs[:] = sorted(d for d in dirs if d not in SKIP_DIRS and not d.startswith("."))
        out += [os.path.relpath(os.path.join(base, f), root) for f in sorted(files) if f.endswith(".md")]
    return out


def slug(heading):
    """The anchor GitHub gives a heading: lower case, punctuation dropped, spaces to hyphens."""
    text = re.sub(r"[^\w\- ]", "", heading.strip().lower())
    return text.replace(" ", "-")


def anchors(path):
    with open(path, encoding="utf-8") as f:
        return {slug(m.group(1)) for m in (re.match(r"#+\s+(.*)", line) for line in f) if m}


def code_lines(text):
    """(line number, text) of every piece of code: fenced blocks, indented blocks and inline `spans`."""
    out, fenced, prev_blank, in_block = [], False, True, False
    for no, line in enumerate(text.splitlines(), 1):
        if line.lstrip().startswith("```"):
            fenced = not fenced
            continue
        if fenced:
            out.append((no, line))
            continue
        indented = line.startswith("    ") and line.strip() and not line.lstrip().startswith(("-", "*", "|"))
        in_block = bool(indented and (prev_blank or in_block))
        if in_block:
            out.append((no, line))
        else:
            out += [(no, m.group(1)) for m in INLINE_CODE.finditer(line)]
        prev_blank = not line.strip()
    return out


def commands(code, program):
    """The argument lists of every call of PROGRAM in a piece of code (a path prefix such as build/bin/ is
    allowed), each cut at a shell separator or a comment."""
    out = []
    for m in re.finditer(r"(?:^|[\s(/])" + re.escape(program) + r"(?=\s|$)", code):
        rest = re.split(r"\s#|&&|\|\||[|;)]", code[m.end():])[0]
        out.append(rest.split())
    return out


class Checker:
    def __init__(self, root, granpack, snakemake):
        self.root, self.granpack, self.snakemake = root, granpack, snakemake
        self.problems = []
        self._help, self._make, self._rules = {}, {}, None

    def problem(self, doc, no, message):
        self.problems.append(f"{doc}:{no}: {message}")

    # --- what exists ------------------------------------------------------------------------------------
    def options(self, sub):
        """The options granpack SUB --help lists, or None when SUB is not a subcommand."""
        if sub not in self._help:
            run = subprocess.run([self.granpack, *sub.split(), "--help"], capture_output=True, text=True)
            self._help[sub] = set(re.findall(r"^\s+(--[a-z][a-z0-9-]*)", run.stdout, re.M)) \
                if run.returncode == 0 else None
        return self._help[sub]

    def make_targets(self, directory):
        if directory not in self._make:
            path = os.path.join(self.root, directory, "Makefile")
            targets = set()
            if os.path.isfile(path):
                with open(path, encoding="utf-8") as f:
                    for line in f:
                        m = re.match(r"^([A-Za-z0-9_.%/-][A-Za-z0-9_.%/ -]*):(?!=)", line)
                        if m:
                            targets |= set(m.group(1).split())
            self._make[directory] = targets or None
        return self._make[directory]

    def rules(self):
        if self._rules is None:
            run = subprocess.run([self.snakemake, "--list", "--config", "profile=smoke"], cwd=self.root,
                                 capture_output=True, text=True)
            if run.returncode != 0:
                sys.exit(f"check_docs: snakemake --list failed: {run.stderr.strip().splitlines()[-1:]}")
            self._rules = {line.strip() for line in run.stdout.splitlines() if re.match(r"^[A-Za-z_]\w*$", line)}
        return self._rules

    # --- the checks ---------------------------------------------------------------------------------------
    def links(self, doc, text):
        here = os.path.dirname(doc)
        for no, line in enumerate(text.splitlines(), 1):
            for m in LINK.finditer(line):
                target = m.group(1)
                if re.match(r"^[a-z][a-z0-9+.-]*:", target):
                    continue  # http:, https:, mailto:
                path, _, anchor = target.partition("#")
                rel = os.path.normpath(os.path.join(here, path)) if path else doc
                full = os.path.join(self.root, rel)
                if not os.path.exists(full):
                    if rel not in PENDING:
                        self.problem(doc, no, f"dead link {target} (no {rel})")
                    continue
                if anchor and rel.endswith(".md") and anchor not in anchors(full):
                    self.problem(doc, no, f"dead link {target} (no heading #{anchor} in {rel})")

    def granpack_options(self, doc, no, code):
        for args in commands(code, "granpack"):
            if not args or args[0].startswith("-") or not re.match(r"^[a-z]+$", args[0]):
                continue
            sub = args[0]
            if sub == "generate" and len(args) > 1 and re.match(r"^[a-z]+$", args[1]):
                sub = f"generate {args[1]}"
            known = self.options(sub)
            if known is None:
                self.problem(doc, no, f"granpack {sub}: no such subcommand")
                continue
            for a in args:
                opt = a.split("=")[0].rstrip(".,:")
                if opt.startswith("--") and opt not in known and opt != "--help":
                    self.problem(doc, no, f"granpack {sub} has no option {opt}")

    def make_calls(self, doc, no, code):
        for args in commands(code, "make"):
            directory, i = ".", 0
            while i < len(args):
                a = args[i]
                if a == "-C" and i + 1 < len(args):
                    directory, i = args[i + 1], i + 2
                    continue
                if a.startswith("-") or "=" in a or a.startswith("[") or not re.match(r"^[\w.-]+$", a):
                    i += 1
                    continue
                known = self.make_targets(directory)
                if known is None:
                    self.problem(doc, no, f"make -C {directory}: no Makefile")
                elif a not in known:
                    self.problem(doc, no, f"make {a}: no such target in {os.path.join(directory, 'Makefile')}")
                i += 1

    def snakemake_calls(self, doc, no, code):
        for args in commands(code, "snakemake"):
            i, in_config = 0, False
            while i < len(args):
                a = args[i]
                if a.startswith("-"):
                    in_config = a in ("--config", "-C")
                    i += 2 if a in SNAKEMAKE_VALUE_OPTIONS else 1
                    continue
                if "=" in a and in_config:
                    i += 1
                    continue
                in_config = False
                if re.match(r"^[A-Za-z_]\w*$", a) and a not in self.rules():
                    self.problem(doc, no, f"snakemake {a}: not a rule of snakemake --list")
                i += 1

    def document(self, doc):
        with open(os.path.join(self.root, doc), encoding="utf-8") as f:
            text = f.read()
        self.links(doc, text)
        for no, code in code_lines(text):
            self.granpack_options(doc, no, code)
            self.make_calls(doc, no, code)
            self.snakemake_calls(doc, no, code)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--root", default=".", help="repository root")
    ap.add_argument("--granpack", required=True, help="the granpack executable")
    ap.add_argument("--snakemake", default="/usr/bin/snakemake")
    ap.add_argument("docs", nargs="*", help="documents (repository-relative; default: every *.md)")
    args = ap.parse_args(argv)
    root = os.path.abspath(args.root)
    checker = Checker(root, os.path.abspath(args.granpack), args.snakemake)
    docs = args.docs or documents(root)
    for doc in docs:
        checker.document(doc)
    for p in checker.problems:
        print(f"check_docs: {p}", file=sys.stderr)
    pending = sorted(p for p in PENDING if os.path.exists(os.path.join(root, p)))
    if pending:
        print("check_docs: merged, remove from PENDING: " + " ".join(pending), file=sys.stderr)
    print(f"check_docs: {len(docs)} documents, {len(checker.problems)} problems")
    return 1 if checker.problems else 0


if __name__ == "__main__":
    sys.exit(main())
