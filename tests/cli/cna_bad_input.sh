# Bad input to granpack cna: one line on stderr, non-zero exit, no output file.
source "$(dirname "$0")/lib.bash"

"$GRANPACK" generate poisson --n 2000 --seed 1 --box 12 --out good.h5 || fail "setup: poisson"
expect_ok "good run" "$GRANPACK" cna good.h5 --out ok.h5
# HDF5 that is not a packing
head -c 1000 good.h5 > truncated.h5
expect_error "truncated HDF5" out.h5 "$GRANPACK" cna truncated.h5 --out out.h5
echo "this is not hdf5" > garbage.h5
expect_error "garbage HDF5" out.h5 "$GRANPACK" cna garbage.h5 --out out.h5
expect_error "missing file" out.h5 "$GRANPACK" cna nonexistent.h5 --out out.h5
expect_error "no input" out.h5 "$GRANPACK" cna --out out.h5
expect_error "two inputs" out.h5 "$GRANPACK" cna good.h5 good.h5 --out out.h5
# a periodic box must exceed twice the (largest) cutoff
"$GRANPACK" generate poisson --n 20 --seed 1 --box 2.4 --out small.h5 || fail "setup: small box"
expect_error "box smaller than twice the cutoff" out.h5 "$GRANPACK" cna small.h5 --cutoff 1.255 --out out.h5
expect_error "box smaller than twice the largest cutoff" out.h5 "$GRANPACK" cna good.h5 --cutoff 1.1,6.5 --out out.h5
expect_ok "box just larger than twice the cutoff" "$GRANPACK" cna small.h5 --cutoff 1.19 --out small_ok.h5
# cutoffs
expect_error "cutoff 0" out.h5 "$GRANPACK" cna good.h5 --cutoff 0 --out out.h5
expect_error "negative cutoff" out.h5 "$GRANPACK" cna good.h5 --cutoff -1.2 --out out.h5
expect_error "non-numeric cutoff" out.h5 "$GRANPACK" cna good.h5 --cutoff abc --out out.h5
expect_error "NaN cutoff" out.h5 "$GRANPACK" cna good.h5 --cutoff nan --out out.h5
expect_error "infinite cutoff" out.h5 "$GRANPACK" cna good.h5 --cutoff inf --out out.h5
expect_error "junk in a cutoff list" out.h5 "$GRANPACK" cna good.h5 --cutoff 1.1,x,1.3 --out out.h5
expect_error "empty item in a cutoff list" out.h5 "$GRANPACK" cna good.h5 --cutoff 1.1,,1.3 --out out.h5
expect_error "trailing comma" out.h5 "$GRANPACK" cna good.h5 --cutoff 1.1, --out out.h5
expect_error "repeated cutoff" out.h5 "$GRANPACK" cna good.h5 --cutoff 1.1,1.2,1.1 --out out.h5
expect_error "missing cutoff value" out.h5 "$GRANPACK" cna good.h5 --out out.h5 --cutoff
# margins (bounded samples)
printf '0 0 0\n3 0 0\n0 3 0\n0 0 3\n3 3 3\n1.5 1.5 1.5\n' > six.txt
"$GRANPACK" import six.txt --bounded --out bounded.h5 || fail "setup: bounded"
expect_error "negative margin" out.h5 "$GRANPACK" cna bounded.h5 --margin -1 --out out.h5
expect_error "NaN margin" out.h5 "$GRANPACK" cna bounded.h5 --margin nan --out out.h5
expect_error "non-numeric margin" out.h5 "$GRANPACK" cna bounded.h5 --margin two --out out.h5
expect_error "no grain inside the margin" out.h5 "$GRANPACK" cna bounded.h5 --margin 2 --out out.h5
printf '0 0 0\n1 0 0\n0 1 0\n' > three.txt
"$GRANPACK" import three.txt --bounded --out flat.h5 || fail "setup: three points"
expect_error "bounded sample spanning no volume" out.h5 "$GRANPACK" cna flat.h5 --out out.h5
# the command line
expect_error "unknown option" out.h5 "$GRANPACK" cna good.h5 --out out.h5 --frobnicate
expect_error "unknown flag value" out.h5 "$GRANPACK" cna good.h5 --json=1 --out out.h5
mkdir -p ro && chmod 500 ro
if [ "$(id -u)" -ne 0 ]; then expect_error "unwritable output directory" ro/out.h5 "$GRANPACK" cna good.h5 --out ro/out.h5; fi
expect_error "output in a missing directory" nodir/out.h5 "$GRANPACK" cna good.h5 --out nodir/out.h5
# --json on an error prints nothing on stdout
"$GRANPACK" cna small.h5 --json > json.txt 2> /dev/null && fail "small box with --json succeeded"
[ ! -s json.txt ] || fail "an error still printed JSON: $(head -c 200 json.txt)"
finish
