#!/bin/bash
# CI's workflow check (called by .ci/run after the build): run the smoke profile end to end (every figure,
# the output check of rows per table), rehash every intermediate (make verify), and compare the manifest
# with the committed reference (workflow/reference/MANIFEST.smoke.sha256): a change of any stored result
# fails unless the reference is updated with it. Then no figure's key or labels may cover its data
# (tests/figures/check_overlap.py on the plot rule's two renderings of each figure). Exit status: non-zero on the first failure.
set -euo pipefail
cd "$(dirname "$0")/../.."
start=$(date +%s)
snakemake --profile workflow/profiles/local figures --config profile=smoke
echo "ci_smoke: smoke profile done in $(( $(date +%s) - start )) s wall"
workflow/scripts/verify.sh --reference workflow/reference/MANIFEST.smoke.sha256
/usr/bin/python3 tests/figures/check_overlap.py --figures figures --dataonly results/checks/figures
