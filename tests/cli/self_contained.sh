#!/bin/bash
# The repository stands alone: no tracked file names a path outside it (the sibling ../shared of the
# project's machines, an absolute /work path), and the vendored experiment still matches its checksum.
source "$(dirname "$0")/lib.bash"
cd "$SRC"
if [ -d .git ]; then
  # Everything tracked except this test (which names the patterns) and the reference manifest (hashes only).
  hits=$(git grep -nE '\.\./shared|/work/(main|shared)' -- . ':!tests/cli/self_contained.sh' 2>/dev/null)
  [ -z "$hits" ] || fail "paths outside the repository: $(echo "$hits" | head -5 | tr '\n' ' ')"
  echo "ok: no tracked file names ../shared"
fi
(cd data/experiments/finney1970 && sha256sum --quiet -c SHA256SUMS) || fail "finney1970/centres.txt changed"
grep -q '^  *path: data/experiments/finney1970/centres.txt$' workflow/config/config.yaml \
  || fail "config.yaml does not read the vendored Finney copy"
finish
