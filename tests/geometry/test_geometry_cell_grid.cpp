// geometry/: the cell grid finds exactly the pairs a brute-force minimum-image search finds.
#include <catch2/catch.hpp>
#include <set>

#include "geometry/box.hpp"
#include "geometry/cell_grid.hpp"
#include "util/rng.hpp"

using namespace granpack;

static std::set<std::pair<std::size_t, std::size_t>> brute(const Points& x, std::optional<double> box, double rc) {
  std::set<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      Vec3 d = x[j] - x[i];
      if (box) d = min_image(d, *box);
      if (d.norm() < rc) out.insert({i, j});
    }
  return out;
}

TEST_CASE("test_geometry_cell_grid pairs equal brute force", "[geometry]") {
  Rng rng(3);
  for (double L : {2.6, 3.5, 7.0, 11.3}) {
    for (bool periodic : {true, false}) {
      Points x(400);
      for (auto& p : x) p = Vec3(rng.uniform() * L, rng.uniform() * L, rng.uniform() * L);
      const double rc = 1.255;
      std::optional<double> box;
      if (periodic) box = L;
      CellGrid g(x, box, rc);
      std::set<std::pair<std::size_t, std::size_t>> found;
      std::size_t calls = 0;
      g.for_each_pair(rc, [&](std::size_t i, std::size_t j, const Vec3& d) {
        ++calls;
        REQUIRE(i < j);
        Vec3 e = x[j] - x[i];
        if (box) e = min_image(e, *box);
        REQUIRE((d - e).norm() < 1e-12);
        found.insert({i, j});
      });
      CHECK(calls == found.size());  // each pair once
      CHECK(found == brute(x, box, rc));
    }
  }
}

TEST_CASE("test_geometry_closest_pair equals brute force, periodic images included", "[geometry]") {
  Rng rng(5);
  const double L = 10;
  Points x(300);
  for (auto& p : x) p = Vec3(rng.uniform() * L, rng.uniform() * L, rng.uniform() * L);
  x[7] = Vec3(1e-3, 5, 5);
  x[8] = Vec3(L - 2e-3, 5, 5);  // 3e-3 apart through the boundary
  const ClosestPair c = closest_pair(x, L);
  CHECK(c.distance == Approx(3e-3).epsilon(1e-9));
  CHECK(((c.i == 7 && c.j == 8) || (c.i == 8 && c.j == 7)));
  const ClosestPair b = closest_pair(x, std::nullopt);  // bounded: they are far apart
  double best = 1e300;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j) best = std::min(best, (x[j] - x[i]).norm());
  CHECK(b.distance == best);
}

TEST_CASE("test_geometry_cell_grid forward pairs come in rank order, once each, as brute force finds them",
          "[geometry]") {
  Rng rng(11);
  // Periodic boxes with 1 cell per axis (images rounded), exactly 3 cells, and many; bounded slabs with a
  // thin axis; a cutoff smaller than the cell side.
  struct Case {
    double L;
    bool periodic;
    Vec3 extent;
    double cell, cutoff;
  };
  const Case cases[] = {{2.6, true, {}, 1.255, 1.255},  {3.9, true, {}, 1.255, 1.255},
                        {9.0, true, {}, 1.255, 1.255},  {9.0, true, {}, 2.0, 1.1},
                        {0, false, {9, 9, 0.8}, 1.255, 1.255}, {0, false, {12, 5, 7}, 1.255, 1.255}};
  for (const auto& c : cases) {
    const Vec3 e = c.periodic ? Vec3::Constant(c.L) : c.extent;
    Points x(500);
    for (auto& p : x) p = Vec3(rng.uniform() * e[0], rng.uniform() * e[1], rng.uniform() * e[2]);
    std::optional<double> box;
    if (c.periodic) box = c.L;
    const CellGrid g(x, box, c.cell);
    const auto& idx = g.sorted_index();
    const Points& xs = g.sorted_positions();
    REQUIRE(idx.size() == x.size());
    for (std::size_t r = 0; r < x.size(); ++r) REQUIRE(xs[r] == x[idx[r]]);
    std::set<std::pair<std::size_t, std::size_t>> found;
    std::int64_t last_r = -1, last_s = -1;
    bool ordered = true;
    g.for_each_forward_pair(c.cutoff, [&](std::uint32_t r, std::uint32_t s, const Vec3& d) {
      const bool later = std::int64_t(r) > last_r || (std::int64_t(r) == last_r && std::int64_t(s) > last_s);
      ordered = ordered && r < s && later;
      last_r = r, last_s = s;
      Vec3 ref = xs[s] - xs[r];
      if (box) ref = min_image(ref, *box);
      REQUIRE((d - ref).norm() < 1e-12);
      const std::size_t i = idx[r], j = idx[s];
      found.insert({std::min(i, j), std::max(i, j)});
    });
    CHECK(ordered);
    CHECK(found == brute(x, box, c.cutoff));
    // The closest pair within the cell side, from the same search.
    const CellGrid::RankPair cp = g.closest_pair_within(c.cell);
    double best = 1e300;
    for (std::size_t i = 0; i < x.size(); ++i)
      for (std::size_t j = i + 1; j < x.size(); ++j) {
        Vec3 d = x[j] - x[i];
        if (box) d = min_image(d, *box);
        best = std::min(best, d.squaredNorm());
      }
    CHECK(cp.distance2 == best);
  }
}

TEST_CASE("test_geometry_cell_grid lattice distances equal to the cell side are not lost", "[geometry]") {
  // A simple cubic lattice of spacing 1 with cutoff just above 1 in a box of side 8: cells of side ~1 hold
  // points on their faces. Every grain has exactly 6 neighbours within 1.0000001.
  Points x;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      for (int k = 0; k < 8; ++k) x.emplace_back(i, j, k);
  const CellGrid g(x, 8.0, 1.0000001);
  std::vector<int> degree(x.size(), 0);
  g.for_each_pair(1.0000001, [&](std::size_t i, std::size_t j, const Vec3&) { ++degree[i], ++degree[j]; });
  CHECK(std::count(degree.begin(), degree.end(), 6) == std::ptrdiff_t(x.size()));
}
