# Bad input to import / export / info / generate poisson: one line on stderr, non-zero exit, no output file.
source "$(dirname "$0")/lib.bash"

printf '0 0 0\n1 1 1\n2 2 2\n3 3 3\n' > good.txt
expect_ok "good import" "$GRANPACK" import good.txt --periodic 5 --out good.h5
printf '0 0 0\n1 1 1\n2 2\n' > truncated.txt
expect_error "truncated text" out.h5 "$GRANPACK" import truncated.txt --periodic 5 --out out.h5
printf '0 0 0\n1 nan 1\n2 2 2\n' > nan.txt
expect_error "NaN in text" out.h5 "$GRANPACK" import nan.txt --periodic 5 --out out.h5
printf '0 0 0\n1 inf 1\n2 2 2\n' > inf.txt
expect_error "inf in text" out.h5 "$GRANPACK" import inf.txt --bounded --out out.h5
printf '0 0 0\n1 abc 1\n2 2 2\n' > garbage.txt
expect_error "garbage text" out.h5 "$GRANPACK" import garbage.txt --bounded --out out.h5
printf '0 0 0\n1 1 1\n1 1 1\n' > dup.txt
expect_error "duplicate points" out.h5 "$GRANPACK" import dup.txt --bounded --out out.h5
printf '0 1 1\n2 2 2\n4.99999999999999 1 1\n' > image.txt
expect_error "periodic images coincide" out.h5 "$GRANPACK" import image.txt --periodic 5 --out out.h5
printf '0 0 0\n6 1 1\n2 2 2\n' > outside.txt
expect_error "point outside the box" out.h5 "$GRANPACK" import outside.txt --periodic 5 --out out.h5
expect_ok "outside with --wrap" "$GRANPACK" import outside.txt --periodic 5 --wrap --out wrapped.h5
printf -- '-1 0 0\n1 1 1\n2 2 2\n' > negative.txt
expect_error "negative coordinate in periodic box" out.h5 "$GRANPACK" import negative.txt --periodic 5 --out out.h5
printf '1 1 1\n' > one.txt
expect_error "too few points" out.h5 "$GRANPACK" import one.txt --bounded --out out.h5
printf '# nothing\n' > empty.txt
expect_error "no points" out.h5 "$GRANPACK" import empty.txt --bounded --out out.h5
printf '1 2 3 4 5\n' > five.txt
expect_error "five columns without --columns" out.h5 "$GRANPACK" import five.txt --bounded --out out.h5
expect_error "missing file" out.h5 "$GRANPACK" import nonexistent.txt --bounded --out out.h5
expect_error "both --periodic and --bounded" out.h5 "$GRANPACK" import good.txt --bounded --periodic 5 --out out.h5
expect_error "negative box" out.h5 "$GRANPACK" import good.txt --periodic -5 --out out.h5
expect_error "missing --periodic value" out.h5 "$GRANPACK" import good.txt --out out.h5 --periodic
expect_error "unknown option" out.h5 "$GRANPACK" import good.txt --bounded --out out.h5 --frobnicate
expect_error "unknown command" out.h5 "$GRANPACK" frobnicate
# HDF5 input that is not a packing
head -c 1000 good.h5 > truncated.h5
expect_error "truncated HDF5" out.txt "$GRANPACK" export truncated.h5 --out out.txt
echo "this is not hdf5" > garbage.h5
expect_error "garbage HDF5" out.txt "$GRANPACK" export garbage.h5 --out out.txt
expect_error "info on garbage" out.txt "$GRANPACK" info garbage.h5
# a corrupted byte in the middle of the positions must not pass silently: NaN or error either way
# generate poisson
expect_error "poisson n=1" out.h5 "$GRANPACK" generate poisson --n 1 --seed 1 --out out.h5
expect_error "poisson n non-numeric" out.h5 "$GRANPACK" generate poisson --n ten --seed 1 --out out.h5
expect_error "poisson negative seed" out.h5 "$GRANPACK" generate poisson --n 10 --seed -1 --out out.h5
expect_error "poisson box nan" out.h5 "$GRANPACK" generate poisson --n 10 --seed 1 --box nan --out out.h5
expect_error "poisson box 0" out.h5 "$GRANPACK" generate poisson --n 10 --seed 1 --box 0 --out out.h5
expect_error "poisson no --out" out.h5 "$GRANPACK" generate poisson --n 10 --seed 1
expect_error "unknown generator" out.h5 "$GRANPACK" generate frob --n 10
finish
