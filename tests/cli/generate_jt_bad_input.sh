# Bad input to granpack generate jt: one line on stderr, non-zero exit, no output file.
source "$(dirname "$0")/lib.bash"

expect_ok "good run" "$GRANPACK" generate jt --n 200 --seed 1 --contraction 1e-2 --out ok.h5
# contraction rate: 0 < C < 1
expect_error "contraction 0" out.h5 "$GRANPACK" generate jt --n 200 --seed 1 --contraction 0 --out out.h5
expect_error "negative contraction" out.h5 "$GRANPACK" generate jt --n 200 --seed 1 --contraction -1e-3 --out out.h5
expect_error "contraction 1" out.h5 "$GRANPACK" generate jt --n 200 --seed 1 --contraction 1 --out out.h5
expect_error "non-numeric contraction" out.h5 "$GRANPACK" generate jt --n 200 --seed 1 --contraction fast --out out.h5
expect_error "NaN contraction" out.h5 "$GRANPACK" generate jt --n 200 --seed 1 --contraction nan --out out.h5
expect_error "contraction with junk" out.h5 "$GRANPACK" generate jt --n 200 --seed 1 --contraction 1e-3x --out out.h5
# number of spheres
expect_error "n = 1" out.h5 "$GRANPACK" generate jt --n 1 --seed 1 --out out.h5
expect_error "n = 0" out.h5 "$GRANPACK" generate jt --n 0 --seed 1 --out out.h5
expect_error "negative n" out.h5 "$GRANPACK" generate jt --n -5 --seed 1 --out out.h5
expect_error "non-numeric n" out.h5 "$GRANPACK" generate jt --n many --seed 1 --out out.h5
expect_error "fractional n" out.h5 "$GRANPACK" generate jt --n 100.5 --seed 1 --out out.h5
expect_error "box too small for the images" out.h5 "$GRANPACK" generate jt --n 12 --seed 1 --out out.h5
# initial fraction: 0 < PHI0 <= 1
expect_error "initial fraction 0" out.h5 "$GRANPACK" generate jt --n 200 --seed 1 --initial-fraction 0 --out out.h5
expect_error "initial fraction above 1" out.h5 "$GRANPACK" generate jt --n 200 --seed 1 --initial-fraction 1.5 --out out.h5
expect_error "non-numeric initial fraction" out.h5 "$GRANPACK" generate jt --n 200 --seed 1 --initial-fraction x --out out.h5
# the rest of the command line
expect_error "negative seed" out.h5 "$GRANPACK" generate jt --n 200 --seed -1 --out out.h5
expect_error "no seed" out.h5 "$GRANPACK" generate jt --n 200 --out out.h5
expect_error "no --n" out.h5 "$GRANPACK" generate jt --seed 1 --out out.h5
expect_error "no --out" out.h5 "$GRANPACK" generate jt --n 200 --seed 1
expect_error "missing value" out.h5 "$GRANPACK" generate jt --n 200 --seed 1 --out out.h5 --contraction
expect_error "unknown option" out.h5 "$GRANPACK" generate jt --n 200 --seed 1 --out out.h5 --frobnicate 3
expect_error "output directory missing" nodir/out.h5 "$GRANPACK" generate jt --n 200 --seed 1 --out nodir/out.h5
finish
