// geometry/: distance to the convex hull, checked on a cube of points where it is known in closed form.
#include <catch2/catch.hpp>

#include "geometry/convex_hull.hpp"
#include "util/error.hpp"
#include "util/rng.hpp"

using namespace granpack;

TEST_CASE("test_geometry_convex_hull distance inside a cube", "[geometry]") {
  // The 8 corners of [0,10]^3 fix the hull; random interior points then have distance min(x, 10-x, ...).
  Points x;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (int c = 0; c < 2; ++c) x.emplace_back(10.0 * a, 10.0 * b, 10.0 * c);
  Rng rng(1);
  for (int k = 0; k < 200; ++k) x.emplace_back(0.5 + 9 * rng.uniform(), 0.5 + 9 * rng.uniform(), 0.5 + 9 * rng.uniform());
  const auto d = distance_to_hull(x);
  for (std::size_t i = 0; i < x.size(); ++i) {
    double expect = 1e300;
    for (int k = 0; k < 3; ++k) expect = std::min({expect, x[i][k], 10.0 - x[i][k]});
    REQUIRE(d[i] == Approx(expect).margin(1e-12));  // plane offsets are exact here up to round-off
  }
  const auto m = interior_mask(x, 2.0);
  for (std::size_t i = 0; i < x.size(); ++i) REQUIRE(m[i] == (d[i] >= 2.0));
}

TEST_CASE("test_geometry_convex_hull rejects flat samples", "[geometry]") {
  Points x = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0), Vec3(2, 3, 0)};
  CHECK_THROWS_AS(distance_to_hull(x), Error);
}
