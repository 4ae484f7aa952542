// generate/jt: the packings themselves. No overlaps at any contraction (brute force over all pairs); the
// final density falls with the contraction rate; the run ends even when C is far too large; an initial
// fraction below what the contraction reaches is kept, uncontracted; same seed, same packing.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "analyze/cna.hpp"
#include "generate/jt/jodrey_tory.hpp"
#include "geometry/box.hpp"
#include "util/error.hpp"

using namespace granpack;

namespace {

double brute_min_distance(const Packing& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      best = std::min(best, min_image(p.positions[j] - p.positions[i], *p.box).norm());
  return best;
}

JtResult run(std::size_t n, std::uint64_t seed, double contraction, double phi0 = kJtDefaultInitialFraction) {
  JtParameters p;
  p.n = n;
  p.seed = seed;
  p.contraction = contraction;
  p.initial_fraction = phi0;
  return generate_jt(p);
}

void check_valid(const JtResult& r, std::size_t n) {
  const Packing& p = r.packing;
  REQUIRE(p.size() == n);
  REQUIRE(p.periodic());
  for (const auto& x : p.positions)
    for (int k = 0; k < 3; ++k) REQUIRE((x[k] >= 0 && x[k] < *p.box));
  // Rescaled by the closest pair: 1 up to the rounding of the scaling and wrapping (~1e-15).
  const double dmin = brute_min_distance(p);
  CHECK(dmin >= 1.0 - 1e-12);
  CHECK(dmin <= 1.0 + 1e-12);
  CHECK(r.min_distance == dmin);
  CHECK(r.packing_fraction == Approx(double(n) * M_PI / 6.0 / std::pow(*p.box, 3)).epsilon(1e-15));
  CHECK(p.summary.get_double("packing_fraction") == r.packing_fraction);
  CHECK(p.summary.get_double("iterations") == double(r.sweeps));
  CHECK(p.summary.get_double("min_distance") == r.min_distance);
  // The crystalline fraction is the common-neighbour engine's, of the stored packing (NaN in a box too
  // narrow for its cutoff).
  if (*p.box > 2 * kCnaDefaultCutoff) {
    CHECK(r.crystalline_fraction == crystalline_fraction(p));
    CHECK(p.summary.get_double("crystalline_fraction") == r.crystalline_fraction);
  } else {
    CHECK(std::isnan(r.crystalline_fraction));
    CHECK(std::isnan(p.summary.get_double("crystalline_fraction")));
  }
}

}  // namespace

TEST_CASE("test_generate_jt_packing has no overlaps at any contraction", "[generate]") {
  for (double c : {0.9, 0.3, 1e-1, 1e-2, 1e-3, 1e-4}) {
    INFO("contraction " << c);
    const JtResult r = run(800, 3, c);
    check_valid(r, 800);
    CHECK(r.contracted);
    CHECK(r.packing.summary.get_double("contraction") == c);
    CHECK(r.packing.summary.get_double("contracted") == 1);
  }
}

TEST_CASE("test_generate_jt_packing final density falls with the contraction rate", "[generate]") {
  // Means over 4 seeds at N = 1000. Measured (6 seeds each, PHI0 = 0.74): C = 1e-1: 0.490 +- 0.007 (sd),
  // 1e-2: 0.579 +- 0.006, 1e-3: 0.6232 +- 0.0013, 1e-4: 0.6395 +- 0.0008, 3e-5: 0.6434 +- 0.0008. Neighbouring
  // means differ by at least 0.0039, 6.8 standard errors of the difference of two 4-seed means
  // (0.0008 * sqrt(2 / 4) = 0.0006): a reversal would be a real failure, not noise.
  const std::vector<double> rates = {1e-1, 1e-2, 1e-3, 1e-4, 3e-5};
  std::vector<double> mean;
  for (double c : rates) {
    double sum = 0;
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      const JtResult r = run(1000, seed, c);
      CHECK(r.min_distance >= 1.0 - 1e-12);
      sum += r.packing_fraction;
    }
    mean.push_back(sum / 4);
  }
  for (std::size_t k = 0; k + 1 < rates.size(); ++k) {
    INFO("C " << rates[k] << " -> " << mean[k] << ", C " << rates[k + 1] << " -> " << mean[k + 1]);
    CHECK(mean[k + 1] > mean[k]);
  }
  // Random loose packings hold almost no close-packed grains (measured 0.001 at N = 2000, C = 1e-2; 0.01 at
  // C = 1e-5, phi 0.646).
  CHECK(run(1000, 1, 1e-2).crystalline_fraction < 0.01);
  // And the ends of the range where they were measured: random loose at 1e-2, near RCP at 3e-5 (bounds of
  // 2.5 and 3 single-seed sd around the 6-seed means; the 4-seed means scatter by half a single-seed sd).
  CHECK(mean[1] == Approx(0.579).margin(0.015));
  CHECK(mean[4] == Approx(0.6434).margin(0.002));
}

TEST_CASE("test_generate_jt_packing ends in a few sweeps when the contraction is far too fast", "[generate]") {
  // From the random start the pushes first relax the overlaps at PHI0 until the inner diameter stalls
  // (measured: 30-73 sweeps at N = 1000, 8 seeds). Then C = 0.99 divides phi_out by 100 in one sweep and
  // C = 0.5 halves it per sweep while the gap is wide: from 0.74 it falls below the stalled inner fraction
  // (~0.2) at once or within three sweeps, and the run ends there, without looping, far looser than the
  // 0.62 of C = 1e-3 (measured: 0.20 and 0.36).
  for (double c : {0.99, 0.5}) {
    INFO("contraction " << c);
    long first_contracting = -1;
    JtParameters p;
    p.n = 1000;
    p.seed = 5;
    p.contraction = c;
    const JtResult r = generate_jt(p, [&](const JtStatus& s) {
      if (s.contracting && first_contracting < 0) first_contracting = s.sweep;
    });
    check_valid(r, 1000);
    REQUIRE(first_contracting > 0);
    CHECK(first_contracting <= 200);
    CHECK(r.sweeps - first_contracting <= (c > 0.9 ? 1 : 3));
    CHECK(r.packing_fraction < 0.45);
    CHECK(r.contracted);
  }
}

TEST_CASE("test_generate_jt_packing keeps an initial fraction below what the contraction reaches", "[generate]") {
  // At PHI0 = 0.35 the pushes alone remove every overlap (random close packing is near 0.64): the run
  // never contracts, so the outer diameter stays at its start and the final fraction is at least PHI0
  // (rescaled by a closest pair >= d_out = 1).
  for (double c : {1e-2, 1e-4}) {
    const JtResult r = run(1000, 7, c, 0.35);
    check_valid(r, 1000);
    CHECK_FALSE(r.contracted);
    CHECK(r.packing.summary.get_double("contracted") == 0);
    CHECK(r.packing_fraction >= 0.35 * (1 - 1e-14));  // to the rounding of the box side's cube root
    CHECK(r.packing_fraction < 0.36);  // and barely more: the last sweep lands pairs at d_out
  }
  // Started above what C = 1e-3 reaches (0.618), the same run contracts.
  CHECK(run(1000, 7, 1e-3, 0.70).contracted);
}

TEST_CASE("test_generate_jt_packing is deterministic", "[generate]") {
  const JtResult a = run(600, 11, 1e-3), b = run(600, 11, 1e-3), c = run(600, 12, 1e-3);
  CHECK(a.packing.positions == b.packing.positions);
  CHECK(*a.packing.box == *b.packing.box);
  CHECK(a.sweeps == b.sweeps);
  CHECK(a.packing.positions != c.packing.positions);
}

TEST_CASE("test_generate_jt_packing rejects bad parameters", "[generate]") {
  CHECK_THROWS_AS(run(1, 1, 1e-3), UsageError);
  CHECK_THROWS_AS(run(1000, 1, 0.0), UsageError);
  CHECK_THROWS_AS(run(1000, 1, -1e-3), UsageError);
  CHECK_THROWS_AS(run(1000, 1, 1.0), UsageError);
  CHECK_THROWS_AS(run(1000, 1, std::nan("")), UsageError);
  CHECK_THROWS_AS(run(1000, 1, 1e-3, 0.0), UsageError);
  CHECK_THROWS_AS(run(1000, 1, 1e-3, 1.2), UsageError);
  // 12 spheres at 0.74 fill a cube of side 2.03 < 2.1 diameters: their images would be in reach.
  CHECK_THROWS_AS(run(12, 1, 1e-3), UsageError);
  const JtResult r = run(16, 1, 1e-3);  // side 2.2: the smallest runs work
  check_valid(r, 16);
  // ... but their box (side ~2.2 d) is too narrow for the common-neighbour cutoff: no crystalline fraction.
  CHECK(std::isnan(r.crystalline_fraction));
}

TEST_CASE("test_generate_jt_packing reaches phi 0.646 at N = 2000 with the slowest tested rate", "[generate][slow]") {
  // Measured at N = 2000, C = 5e-6, seeds 1-4: 0.64612, 0.64676, 0.64686, 0.64738 (mean 0.64678, sd 0.0005):
  // their mean clears 0.646 by 3 standard errors (0.00026); a single seed is held to mean - 2.5 sd = 0.6455.
  double sum = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const JtResult r = run(2000, seed, 5e-6);
    check_valid(r, 2000);
    CHECK(r.packing_fraction >= 0.6455);
    sum += r.packing_fraction;
  }
  CHECK(sum / 4 >= 0.646);
}
