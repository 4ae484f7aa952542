// generate/ls neighbour lists: the list store stays symmetric through links, unlinks, growth past one cache
// line and renumbering; the bounding-sphere tests against their closed forms.
#include <catch2/catch.hpp>
#include <algorithm>
#include <set>
#include <vector>

#include "generate/ls/neighbour_lists.hpp"

using namespace granpack::ls;

namespace {

std::set<std::uint32_t> members(const NeighbourLists& l, std::uint32_t i) {
  return {l.members(i), l.members(i) + l.count(i)};
}

}  // namespace

TEST_CASE("test_generate_ls_neighbour_lists links stay symmetric", "[generate][ls]") {
  const std::uint32_t n = 50;
  NeighbourLists l;
  l.assign(n);
  // Particle 0 gets 40 neighbours: more than the 15 of one cache line, so every list's room doubles twice.
  for (std::uint32_t j = 1; j <= 40; ++j) l.link(0, j);
  l.link(3, 4);
  REQUIRE(l.count(0) == 40);
  CHECK(members(l, 3) == std::set<std::uint32_t>{0, 4});
  CHECK(members(l, 4) == std::set<std::uint32_t>{0, 3});
  CHECK(l.count(45) == 0);
  l.unlink_all(0);
  CHECK(l.count(0) == 0);
  for (std::uint32_t j = 1; j <= 40; ++j) CHECK(members(l, j).count(0) == 0);
  CHECK(members(l, 3) == std::set<std::uint32_t>{4});
  // Renumbering: new index k was old order[k] (a reversal), neighbours renamed alike.
  l.link(7, 9);
  std::vector<std::uint32_t> order(n);
  for (std::uint32_t k = 0; k < n; ++k) order[k] = n - 1 - k;
  l.renumber(order);
  CHECK(members(l, n - 1 - 3) == std::set<std::uint32_t>{n - 1 - 4});
  CHECK(members(l, n - 1 - 7) == std::set<std::uint32_t>{n - 1 - 9});
  CHECK(members(l, n - 1 - 9) == std::set<std::uint32_t>{n - 1 - 7});
  CHECK(l.count(n - 1 - 0) == 0);
}

TEST_CASE("test_generate_ls_neighbour_lists bounding spheres", "[generate][ls]") {
  // Across the boundary: centres 0.02 apart through x = 0; they overlap iff the radii sum to more.
  const BoundingSphere a{{0.01, 0.5, 0.5}, 0.011}, b{{0.99, 0.5, 0.5}, 0.011}, c{{0.99, 0.5, 0.5}, 0.008};
  CHECK(spheres_overlap(a, b));
  CHECK_FALSE(spheres_overlap(a, c));
  // A core at the centre moving at speed 2 along x, radius r growing at g: out when 2 tau = rho - r - g tau.
  const double x[3] = {0.3, 0.4, 0.5}, v[3] = {2.0, 0.0, 0.0};
  const BoundingSphere s{{0.3, 0.4, 0.5}, 0.05};
  for (double g : {0.0, 0.5}) {
    const double r = 0.02, tau = (0.05 - r) / (2.0 + g);
    CHECK(exit_delay(x, v, r, g, s) == Approx(tau).epsilon(1e-8));
    CHECK(exit_delay(x, v, r, g, s) < tau);  // a hair early, never late
    CHECK_FALSE(exit_within(x, v, r, g, s, 0.5 * tau));
    CHECK(exit_within(x, v, r, g, s, 1.01 * tau));
  }
  // At rest and growing: out when the growth alone uses the skin up.
  const double rest[3] = {0, 0, 0};
  CHECK(exit_delay(x, rest, 0.02, 0.1, s) == Approx(0.3).epsilon(1e-8));
  // Already at the boundary: rebuild now.
  const double edge[3] = {0.33, 0.4, 0.5};
  CHECK(exit_delay(edge, v, 0.02, 0.0, s) == 0.0);
}

TEST_CASE("test_generate_ls_neighbour_lists entries past a count stay indices below n", "[generate][ls]") {
  // The engine prefetches the first eight entries of a list whatever its count (engine_impl.hpp,
  // prefetch_bodies): through links, unlinks, growth and renumbering, those words must name particles.
  const std::uint32_t n = 30;
  NeighbourLists l;
  l.assign(n);
  const auto check = [&] {
    for (std::uint32_t i = 0; i < n; ++i)
      for (std::uint32_t s = 0; s < 8; ++s) REQUIRE(l.members(i)[s] < n);
  };
  check();
  for (std::uint32_t j = 1; j < n; ++j) l.link(0, j);  // 29 neighbours: every list's room grows
  check();
  l.unlink_all(0);
  l.link(5, 6);
  l.link(5, 7);
  l.unlink_all(6);
  check();
  std::vector<std::uint32_t> order(n);
  for (std::uint32_t k = 0; k < n; ++k) order[k] = (k * 7) % n;  // 7 is prime to 30: a permutation
  l.renumber(order);
  check();
}
