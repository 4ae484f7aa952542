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
