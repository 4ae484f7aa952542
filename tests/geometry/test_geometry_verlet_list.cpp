// geometry/: the Verlet list holds exactly the pairs a brute-force minimum-image search finds within
// cutoff + skin, and keeps every pair within the cutoff while no point has moved more than half the skin,
// including points that moved out of [0, L).
#include <catch2/catch.hpp>
#include <map>

#include "geometry/box.hpp"
#include "geometry/verlet_list.hpp"
#include "util/error.hpp"
#include "util/rng.hpp"

using namespace granpack;

namespace {

using PairMap = std::map<std::pair<std::uint32_t, std::uint32_t>, Vec3>;

PairMap brute(const Points& x, double L, double rc) {
  PairMap out;
  for (std::uint32_t i = 0; i < x.size(); ++i)
    for (std::uint32_t j = i + 1; j < x.size(); ++j) {
      const Vec3 d = min_image(x[j] - x[i], L);
      if (d.norm() < rc) out[{i, j}] = d;
    }
  return out;
}

PairMap listed(const VerletList& list, const Points& x) {
  PairMap out;
  for (std::uint32_t i = 0; i < list.size(); ++i)
    for (std::uint32_t k = list.row_begin(i); k < list.row_begin(i + 1); ++k) {
      const std::uint32_t e = list.entry(k);
      const std::uint32_t j = VerletList::partner(e);
      REQUIRE(j > i);
      const bool fresh = out.emplace(std::make_pair(i, j), Vec3(x[j] - x[i] + list.image_shift(e))).second;
      REQUIRE(fresh);  // each pair once
    }
  return out;
}

Points random_points(std::size_t n, double L, Rng& rng) {
  Points x(n);
  for (auto& p : x) p = Vec3(rng.uniform() * L, rng.uniform() * L, rng.uniform() * L);
  return x;
}

}  // namespace

TEST_CASE("test_geometry_verlet_list holds the pairs within cutoff + skin", "[geometry]") {
  Rng rng(11);
  // L = 3.3 has a thin (single-cell) grid axis at list cutoff 1.6; the others have 3+ cells per side.
  for (double L : {3.3, 5.0, 9.7}) {
    const Points x = random_points(std::size_t(2 * L * L * L), L, rng);
    VerletList list(L, 0.4);
    list.build(x, 1.2);
    CHECK(list.list_cutoff() == 1.2 + 0.4);
    const PairMap want = brute(x, L, 1.6), got = listed(list, x);
    REQUIRE(got.size() == want.size());
    for (const auto& [ij, d] : want) {
      REQUIRE(got.count(ij) == 1);
      // The separation through the stored image equals the minimum image up to rounding of x +- L.
      CHECK((got.at(ij) - d).norm() < 1e-13 * L);
    }
    CHECK(list.pair_count() == want.size());
  }
}

TEST_CASE("test_geometry_verlet_list covers every pair within the cutoff after moves below half the skin",
          "[geometry]") {
  Rng rng(12);
  const double L = 8.0, cutoff = 1.0, skin = 0.3;
  Points x = random_points(1000, L, rng);
  VerletList list(L, skin);
  list.build(x, cutoff);
  // Moves of length just under skin / 2 in random directions; points near the faces leave [0, L).
  for (auto& p : x) {
    Vec3 u(rng.normal(), rng.normal(), rng.normal());
    p += (0.999 * skin / 2) * u.normalized();
  }
  REQUIRE(list.covers(x, cutoff));
  const PairMap got = listed(list, x);
  Points wrapped = x;
  for (auto& p : wrapped) p = wrap(p, L);
  const PairMap want = brute(wrapped, L, cutoff);
  REQUIRE(!want.empty());
  for (const auto& [ij, d] : want) {
    REQUIRE(got.count(ij) == 1);
    CHECK((got.at(ij) - d).norm() < 1e-13 * L);
  }
  // A shrinking cutoff widens the margin; a larger one, or one more step past half the skin, does not.
  CHECK(list.covers(x, 0.9));
  CHECK_FALSE(list.covers(x, cutoff + skin + 1e-9));
  Points far = x;
  far[17] += Vec3(skin, 0, 0);
  CHECK_FALSE(list.covers(far, cutoff));
}

TEST_CASE("test_geometry_verlet_list rejects a cutoff + skin of half the box or more", "[geometry]") {
  Rng rng(13);
  const Points x = random_points(50, 4.0, rng);
  VerletList list(4.0, 0.5);
  CHECK_THROWS_AS(list.build(x, 1.5), Error);
  CHECK_NOTHROW(list.build(x, 1.49));
  CHECK_THROWS_AS(VerletList(4.0, 0.0), Error);
}
