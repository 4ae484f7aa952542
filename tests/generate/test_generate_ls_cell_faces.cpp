// generate/ls/cell_faces.hpp: the branch-free face arithmetic against the two-way expressions it replaced,
// bit for bit (the LS runs must not change), on random centres and on the edge cases: a centre on a face, a
// rounding error past it, velocity components of +-0 and of either sign, ties between axes.
#include <catch2/catch.hpp>
#include <cstring>

#include "generate/ls/cell_faces.hpp"
#include "util/rng.hpp"

using namespace granpack;
using namespace granpack::ls;

namespace {

double two_way_distance(double x, double v, int c, double w) { return v > 0 ? double(c + 1) * w - x : x - double(c) * w; }

double two_way_delay(const double x[3], const double v[3], const std::int16_t c[3], double w, std::uint8_t& face) {
  double best = kNever;
  for (int k = 0; k < 3; ++k) {
    double tk;
    if (v[k] > 0) tk = (double(c[k] + 1) * w - x[k]) / v[k];
    else if (v[k] < 0) tk = (double(c[k]) * w - x[k]) / v[k];
    else continue;
    if (tk < best) {
      best = tk;
      face = std::uint8_t(2 * k + (v[k] > 0 ? 1 : 0));
    }
  }
  return best;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// A coordinate of cell c: inside, on either face, or a rounding error past one.
double coordinate(Rng& rng, int c, double w) {
  const double lo = double(c) * w, hi = double(c + 1) * w;
  switch (int(rng.uniform() * 5)) {
    case 0: return lo;
    case 1: return hi;
    case 2: return lo - 1e-17;
    case 3: return hi + 1e-17;
    default: return lo + rng.uniform() * w;
  }
}

// A velocity component: +-0, or a random value of either sign, or one that ties with another axis.
double velocity(Rng& rng) {
  switch (int(rng.uniform() * 6)) {
    case 0: return 0.0;
    case 1: return -0.0;
    case 2: return 0.5;
    case 3: return -0.5;
    default: return rng.normal();
  }
}

}  // namespace

TEST_CASE("test_generate_ls_cell_faces the branch-free face arithmetic gives the two-way expressions' bits",
          "[generate][ls]") {
  Rng rng(29);
  const int n = 19;  // the 10^4 jam's cells per side
  const double w = 1.0 / n;
  int ties = 0, no_motion = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    double x[3], v[3];
    std::int16_t c[3];
    for (int k = 0; k < 3; ++k) {
      c[k] = std::int16_t(rng.uniform() * n);
      x[k] = coordinate(rng, c[k], w);
      v[k] = velocity(rng);
      // Same value, or its negative zero: the comparison after it cannot tell them apart.
      const double d = distance_to_face_ahead(x[k], v[k], c[k], w), e = two_way_distance(x[k], v[k], c[k], w);
      REQUIRE((same_bits(d, e) || (d == 0 && e == 0)));
    }
    std::uint8_t face = 77, expected_face = 77;  // kept as is when no axis moves
    const double t = delay_to_face(x, v, c, w, face);
    const double expected = two_way_delay(x, v, c, w, expected_face);
    REQUIRE(same_bits(t, expected));
    REQUIRE(face == expected_face);
    no_motion += expected == kNever;
    ties += std::abs(v[0]) == 0.5 && std::abs(v[1]) == 0.5;
  }
  // The edge cases were met, not only random centres.
  CHECK(no_motion > 100);
  CHECK(ties > 1000);
}
