# granpack voronoi on bad input: one line on stderr, non-zero exit, no output file.
source "$(dirname "$0")/lib.bash"

"$GRANPACK" generate poisson --n 500 --seed 3 --out good.h5 || fail "setup: poisson"
expect_ok "good run" "$GRANPACK" voronoi good.h5 --out good_v.h5
echo "this is not hdf5" > garbage.h5
expect_error "garbage HDF5" v.h5 "$GRANPACK" voronoi garbage.h5 --out v.h5
head -c 2000 good.h5 > truncated.h5
expect_error "truncated HDF5" v.h5 "$GRANPACK" voronoi truncated.h5 --out v.h5
expect_error "a Voronoi file is not a packing" v.h5 "$GRANPACK" voronoi good_v.h5 --out v.h5
expect_error "missing input" v.h5 "$GRANPACK" voronoi nonexistent.h5 --out v.h5
printf '0 0 0\n1 0 0\n0 1 0\n' > three.txt
"$GRANPACK" import three.txt --bounded --out three.h5 || fail "setup: three points"
expect_error "too few points (bounded, 3)" v.h5 "$GRANPACK" voronoi three.h5 --out v.h5
printf '0 0 0\n1 0 0\n0 1 0\n1 1 0\n2 1 0\n' > flat.txt
"$GRANPACK" import flat.txt --bounded --out flat.h5 || fail "setup: flat sample"
expect_error "flat bounded sample" v.h5 "$GRANPACK" voronoi flat.h5 --out v.h5
# 27 grains on a 3x3x3 grid of spacing 1.1: the deepest lies 1.1 d inside the hull, less than the margin 2
for x in 0 1.1 2.2; do for y in 0 1.1 2.2; do for z in 0 1.1 2.2; do echo "$x $y $z"; done; done; done > small.txt
"$GRANPACK" import small.txt --bounded --out small.h5 || fail "setup: small cluster"
expect_error "bounded sample with no interior grain" v.h5 "$GRANPACK" voronoi small.h5 --out v.h5
expect_ok "the same cluster with a small margin" "$GRANPACK" voronoi small.h5 --out small_v.h5 --margin 1
expect_error "unknown option" v.h5 "$GRANPACK" voronoi good.h5 --out v.h5 --frobnicate
expect_error "missing --out" v.h5 "$GRANPACK" voronoi good.h5
expect_error "missing --out value" v.h5 "$GRANPACK" voronoi good.h5 --out
expect_error "no input" v.h5 "$GRANPACK" voronoi --out v.h5
expect_error "two inputs" v.h5 "$GRANPACK" voronoi good.h5 good.h5 --out v.h5
expect_error "negative margin" v.h5 "$GRANPACK" voronoi small.h5 --out v.h5 --margin -1
# --margin 0 as in cna: every grain but the hull vertices (whose cells are unbounded) gets a cell
expect_ok "zero margin" "$GRANPACK" voronoi small.h5 --out v0.h5 --margin 0
expect_error "NaN margin" v.h5 "$GRANPACK" voronoi small.h5 --out v.h5 --margin nan
expect_error "non-numeric margin" v.h5 "$GRANPACK" voronoi small.h5 --out v.h5 --margin two
cp good.h5 same.h5
expect_error "output over the input" nothing.h5 "$GRANPACK" voronoi same.h5 --out same.h5
cmp -s good.h5 same.h5 || fail "output over the input: the input was changed"
expect_error "output directory missing" nodir/v.h5 "$GRANPACK" voronoi good.h5 --out nodir/v.h5
finish
