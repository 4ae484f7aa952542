// generate/jt: the contraction schedule is Jodrey-Tory's halving per decade of the gap, exactly.
#include <catch2/catch.hpp>

#include "generate/jt/contraction_schedule.hpp"

using namespace granpack;

TEST_CASE("test_generate_jt_schedule halves the rate per decade of the gap", "[generate]") {
  // j = floor(-log10(phi_out - phi_in)), at least 0.
  CHECK(contraction_exponent(0.74, 0.0) == 0);    // gap 0.74
  CHECK(contraction_exponent(0.74, 0.6) == 0);    // gap 0.14
  CHECK(contraction_exponent(0.65, 0.6) == 1);    // gap 0.05
  CHECK(contraction_exponent(0.646, 0.644) == 2); // gap 0.002
  CHECK(contraction_exponent(0.6445, 0.644) == 3);  // gap 5e-4
  CHECK(contraction_exponent(1.0, 1.0 - 0x1p-52) == 15);  // the smallest gap below 1: 2.2e-16
  // The factor applied to phi_out: exact powers of two times C.
  CHECK(contraction_factor(0.74, 0.3, 1e-3) == 1.0 - 1e-3);
  CHECK(contraction_factor(0.65, 0.6, 1e-3) == 1.0 - 0.5e-3);
  CHECK(contraction_factor(0.6445, 0.644, 1e-3) == 1.0 - 0.125e-3);
}

TEST_CASE("test_generate_jt_schedule never stops contracting while the gap is open", "[generate]") {
  // Two different doubles in [0.5, 1) differ by at least 2^-53 = 1.1e-16: j <= 15, so each sweep removes at
  // least C 2^-16 of phi_out (the bound the generator's termination relies on).
  for (double phi_in : {0.5, 0.64, 0.7399999999999999}) {
    const double f = contraction_factor(0.74, phi_in, 1e-5);
    CHECK(f < 1.0);
    CHECK(f <= 1.0 - 1e-5 / 65536.0);
  }
}
