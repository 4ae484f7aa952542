// geometry/: the ghost layer holds exactly the images a brute-force enumeration puts in its region, and the
// image search finds exactly the images within its radius, wherever the query point lies.
#include <catch2/catch.hpp>
#include <set>
#include <tuple>

#include "geometry/periodic_ghosts.hpp"
#include "util/rng.hpp"

using namespace granpack;

using Key = std::tuple<std::uint32_t, int, int, int>;

static Key key(const PeriodicImage& m) { return {m.source, m.shift[0], m.shift[1], m.shift[2]}; }

TEST_CASE("test_geometry_periodic_ghosts layer equals brute force", "[geometry]") {
  Rng rng(5);
  const double L = 3.7;
  Points x(60);
  for (auto& p : x) p = Vec3(rng.uniform() * L, rng.uniform() * L, rng.uniform() * L);
  x[0] = Vec3(0, 0, 0);             // images at exactly L: in the region for every w > 0, not for w = 0
  x[1] = Vec3(L - 0.5, 0.25, 0.5);  // an image at exactly -w for w = 0.5: in the region (closed below)
  for (double w : {0.0, 0.5, 1.3, 4.0, 9.0}) {  // thin, typical, wider than the box, several boxes
    PeriodicGhosts g(x, L, w);
    std::set<Key> expected;
    for (std::uint32_t i = 0; i < x.size(); ++i)
      for (int a = -4; a <= 4; ++a)
        for (int b = -4; b <= 4; ++b)
          for (int c = -4; c <= 4; ++c) {
            if (a == 0 && b == 0 && c == 0) continue;
            const PeriodicImage m{i, {std::int8_t(a), std::int8_t(b), std::int8_t(c)}};
            if (g.in_region(g.position(m))) expected.insert(key(m));
          }
    std::set<Key> found;
    for (const auto& m : g.images()) {
      REQUIRE(g.in_region(g.position(m)));
      REQUIRE(!m.is_real());
      found.insert(key(m));
    }
    CHECK(found.size() == g.images().size());  // no image twice
    CHECK(found == expected);
    if (w == 0.5) CHECK(found.count({1u, -1, 0, 0}) == 1);  // x = -0.5 = -w is inside [-w, L + w)
  }
}

TEST_CASE("test_geometry_periodic_ghosts image search equals brute force", "[geometry]") {
  Rng rng(8);
  const double L = 6.0;
  Points x(300);
  for (auto& p : x) p = Vec3(rng.uniform() * L, rng.uniform() * L, rng.uniform() * L);
  PeriodicImageSearch search(x, L, 0.8);
  PeriodicGhosts g(x, L, 0.0);  // only for position()
  for (int q = 0; q < 200; ++q) {
    // Query points inside and well outside the cube, radii from below the finest cell to almost L/2.
    const Vec3 c(rng.uniform() * 3 * L - L, rng.uniform() * 3 * L - L, rng.uniform() * 3 * L - L);
    const double r = 0.2 + rng.uniform() * 2.7;
    std::set<Key> expected;
    for (std::uint32_t i = 0; i < x.size(); ++i)
      for (int a = -3; a <= 3; ++a)
        for (int b = -3; b <= 3; ++b)
          for (int cc = -3; cc <= 3; ++cc) {
            const PeriodicImage m{i, {std::int8_t(a), std::int8_t(b), std::int8_t(cc)}};
            if ((g.position(m) - c).norm() < r) expected.insert(key(m));
          }
    std::set<Key> found;
    const bool ok = search.for_each_image_near(c, r, [&](const PeriodicImage& m, const Vec3& p) {
      REQUIRE(p == g.position(m));  // the same bits as the layer's positions
      found.insert(key(m));
    });
    REQUIRE(ok);
    REQUIRE(found == expected);
  }
  CHECK_FALSE(search.for_each_image_near(Vec3(1, 1, 1), 0.5 * L, [](const PeriodicImage&, const Vec3&) {}));
}
