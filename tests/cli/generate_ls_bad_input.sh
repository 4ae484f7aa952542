# generate ls: bad parameters give one line on stderr, a non-zero exit and no output file.
source "$(dirname "$0")/lib.bash"
LS=("$GRANPACK" generate ls)
expect_ok "good run" "${LS[@]}" --n 50 --seed 1 --growth-rate 0.5 --out good.h5
expect_error "G = 0" out.h5 "${LS[@]}" --n 50 --seed 1 --growth-rate 0 --out out.h5
expect_error "G < 0" out.h5 "${LS[@]}" --n 50 --seed 1 --growth-rate -0.1 --out out.h5
expect_error "G non-numeric" out.h5 "${LS[@]}" --n 50 --seed 1 --growth-rate fast --out out.h5
expect_error "G nan" out.h5 "${LS[@]}" --n 50 --seed 1 --growth-rate nan --out out.h5
expect_error "PHI = 0" out.h5 "${LS[@]}" --n 50 --seed 1 --growth-rate 0.1 --target-fraction 0 --out out.h5
expect_error "PHI = 0.74" out.h5 "${LS[@]}" --n 50 --seed 1 --growth-rate 0.1 --target-fraction 0.74 --out out.h5
expect_error "PHI > 1" out.h5 "${LS[@]}" --n 50 --seed 1 --growth-rate 0.1 --target-fraction 1.5 --out out.h5
expect_error "PHI negative" out.h5 "${LS[@]}" --n 50 --seed 1 --growth-rate 0.1 --target-fraction -0.3 --out out.h5
expect_error "PHI non-numeric" out.h5 "${LS[@]}" --n 50 --seed 1 --growth-rate 0.1 --target-fraction half --out out.h5
expect_error "N = 1" out.h5 "${LS[@]}" --n 1 --seed 1 --growth-rate 0.1 --out out.h5
expect_error "N = 0" out.h5 "${LS[@]}" --n 0 --seed 1 --growth-rate 0.1 --out out.h5
expect_error "N non-numeric" out.h5 "${LS[@]}" --n many --seed 1 --growth-rate 0.1 --out out.h5
expect_error "N fractional" out.h5 "${LS[@]}" --n 10.5 --seed 1 --growth-rate 0.1 --out out.h5
expect_error "seed negative" out.h5 "${LS[@]}" --n 50 --seed -3 --growth-rate 0.1 --out out.h5
expect_error "max pressure < 1" out.h5 "${LS[@]}" --n 50 --seed 1 --growth-rate 0.1 --max-pressure 0.5 --out out.h5
expect_error "equilibrate without target" out.h5 "${LS[@]}" --n 50 --seed 1 --growth-rate 0.1 --equilibrate-time 1 --out out.h5
expect_error "equilibrate negative" out.h5 "${LS[@]}" --n 50 --seed 1 --growth-rate 0.1 --target-fraction 0.3 --equilibrate-time -1 --out out.h5
expect_error "no growth rate" out.h5 "${LS[@]}" --n 50 --seed 1 --out out.h5
expect_error "no --out" out.h5 "${LS[@]}" --n 50 --seed 1 --growth-rate 0.1
expect_error "unknown option" out.h5 "${LS[@]}" --n 50 --seed 1 --growth-rate 0.1 --temperature 2 --out out.h5
finish
