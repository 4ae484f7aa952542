// generate/jt: a sweep pushes an isolated overlapping pair to exactly the diameter along its axis,
// symmetrically (the pair's midpoint, and so the centre of mass, stays), through the periodic boundary too;
// it measures the configuration it started from, and moves nothing when nothing overlaps.
#include <catch2/catch.hpp>
#include <cmath>

#include "generate/jt/overlap_removal.hpp"
#include "geometry/box.hpp"
#include "util/rng.hpp"

using namespace granpack;

TEST_CASE("test_generate_jt_sweep pushes a pair to the diameter about its midpoint", "[generate]") {
  const double L = 10.0;
  const Vec3 axis = Vec3(0.3, -0.5, 0.8).normalized();
  Points x = {Vec3(5, 5, 5), Vec3(Vec3(5, 5, 5) + 0.6 * axis)};
  const Vec3 mid = 0.5 * (x[0] + x[1]);
  VerletList list(L, 0.3);
  list.build(x, 1.0);
  const SweepResult s = OverlapRemoval().sweep(list, 1.0, x);
  CHECK(s.pushed == 1);
  CHECK(s.min_distance == Approx(0.6).epsilon(1e-15));
  // The pushes aim just past the diameter (kPushMargin), to a few ulps of 5.
  CHECK((x[1] - x[0]).norm() == Approx(1.0 + kPushMargin).epsilon(1e-14));
  CHECK((x[1] - x[0]).norm() > 1.0);
  CHECK(((x[1] - x[0]).normalized() - axis).norm() < 1e-14);
  CHECK((0.5 * (x[0] + x[1]) - mid).norm() < 1e-14);
}

TEST_CASE("test_generate_jt_sweep pushes across the periodic boundary", "[generate]") {
  const double L = 10.0;
  Points x = {Vec3(0.1, 5, 5), Vec3(9.7, 5, 5)};  // 0.4 apart through the face x = 0
  VerletList list(L, 0.3);
  list.build(x, 1.0);
  const SweepResult s = OverlapRemoval().sweep(list, 1.0, x);
  CHECK(s.pushed == 1);
  CHECK(s.min_distance == Approx(0.4).epsilon(1e-13));
  CHECK(x[0][0] == Approx(0.4).epsilon(1e-11));  // each moved by (1 - 0.4) / 2 = 0.3, away from the other
  CHECK(x[1][0] == Approx(9.4).epsilon(1e-12));
  CHECK(min_image(x[1] - x[0], L).norm() == Approx(1.0 + kPushMargin).epsilon(1e-13));
}

TEST_CASE("test_generate_jt_sweep conserves the centre of mass and leaves a separated set alone", "[generate]") {
  Rng rng(21);
  const double L = 6.0;
  Points x(300);  // nominal fraction 300 pi / 6 / 216 = 0.73: many overlaps
  for (auto& p : x) p = Vec3(rng.uniform() * L, rng.uniform() * L, rng.uniform() * L);
  VerletList list(L, 0.4);
  list.build(x, 1.0);
  Vec3 before = Vec3::Zero();
  for (const auto& p : x) before += p;
  const SweepResult s = OverlapRemoval().sweep(list, 1.0, x);
  CHECK(s.pushed > 300);
  Vec3 after = Vec3::Zero();
  for (const auto& p : x) after += p;
  // Each push adds +h and -h: the sum changes only by rounding, ~1e-16 L per push.
  CHECK((after - before).norm() < 1e-12 * L * double(s.pushed));

  // Spheres of diameter 0.3 on a grid of spacing 1: no pair is pushed, no point moves.
  Points grid;
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b)
      for (int c = 0; c < 6; ++c) grid.push_back(Vec3(a + 0.5, b + 0.5, c + 0.25 * (a % 2)));
  const Points copy = grid;
  VerletList g(L, 0.8);
  g.build(grid, 0.3);
  const SweepResult t = OverlapRemoval().sweep(g, 0.3, grid);
  CHECK(t.pushed == 0);
  CHECK(grid == copy);
  CHECK(t.min_distance == 1.0);  // nearest neighbours are exactly one grid step apart
}

TEST_CASE("test_generate_jt_sweep near list gives the bits of full sweeps", "[generate]") {
  // A jammed-density start (nominal fraction 0.74) contracted sweep by sweep as JT does: one OverlapRemoval
  // (which measures only its near list between full sweeps) against a fresh one per sweep (always the whole
  // Verlet list, the unfiltered sweep). Same pushes, same order: the positions must agree to the bit.
  Rng rng(33);
  const std::size_t n = 500;
  const double L = std::cbrt(double(n) * (M_PI / 6.0) / 0.74);
  Points a(n);
  for (auto& p : a) p = Vec3(rng.uniform() * L, rng.uniform() * L, rng.uniform() * L);
  Points b = a;
  VerletList list(L, 0.5);
  list.build(a, 1.0);
  OverlapRemoval kept;
  double d = 1.0;
  std::size_t rebuilds = 0;
  for (int sweep = 0; sweep < 1500; ++sweep) {
    if (!list.covers(a, d)) {
      for (auto& p : a) p = wrap(p, L);
      b = a;  // equal to the bit (checked below), so one list serves both
      list.build(a, d);
      ++rebuilds;
    }
    const SweepResult s = kept.sweep(list, d, a);
    const SweepResult t = OverlapRemoval().sweep(list, d, b);
    REQUIRE(s.pushed == t.pushed);
    if (s.pushed > 0) REQUIRE(s.min_distance == t.min_distance);
    REQUIRE(a == b);
    if (sweep >= 300) d *= 1 - 1e-4;  // relax first: the large first moves outrun any near list
  }
  CHECK(kept.near_sweeps() > 100);  // the near list was used (else the test shows nothing)
  CHECK(rebuilds >= 1);             // and survived a rebuild of the Verlet list
}
