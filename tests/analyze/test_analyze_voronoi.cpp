// analyze/: the periodic and bounded Voronoi engines on random points: volumes tile the box, the Delaunay
// engine's ghost layer width changes nothing, tiny N (one point: the whole cube) works, the bounded engine agrees with the
// periodic one on a periodic tiling, Poisson-Voronoi has Gilbert's k, and Finney's packing has its k and
// packing fraction.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "analyze/voronoi.hpp"
#include "analyze/voronoi_summary.hpp"
#include "generate/poisson.hpp"
#include "geometry/cell_grid.hpp"
#include "geometry/convex_hull.hpp"
#include "io/text_packing.hpp"
#include "util/rng.hpp"

using namespace granpack;

namespace {

double relative_sum_error(const VoronoiCells& v, double L) {
  double sum = 0;
  for (double x : v.volume) sum += x;
  return std::abs(sum / (L * L * L) - 1);
}

// Mean and standard error of k_moment over `samples` Poisson packings of n points.
std::pair<double, double> poisson_k(std::size_t n, int samples, std::uint64_t seed0) {
  std::vector<double> k;
  for (int s = 0; s < samples; ++s) {
    const Packing p = generate_poisson(n, seed0 + s, std::nullopt);
    k.push_back(summarize_voronoi(voronoi_periodic(p.positions, *p.box)).fit.k_moment);
  }
  double mean = 0, var = 0;
  for (double x : k) mean += x / samples;
  for (double x : k) var += (x - mean) * (x - mean) / (samples - 1);
  return {mean, std::sqrt(var / samples)};
}

// Gilbert (1962): var(V)/Vbar^2 = 0.1790 for Poisson-Voronoi cells in 3D, k = 5.586.
constexpr double kGilbert = 5.586;

}  // namespace

TEST_CASE("test_analyze_voronoi Poisson volumes tile the periodic box", "[analyze]") {
  for (std::size_t n : {20000, 3000}) {
    const Packing p = generate_poisson(n, 41 + n, std::nullopt);
    const VoronoiCells v = voronoi_periodic(p.positions, *p.box);
    // each cell is accurate to ~1e-15 relative; the sum of n of them to ~n^(1/2) 1e-16
    CHECK(relative_sum_error(v, *p.box) < 1e-10);
    for (std::size_t i = 0; i < n; ++i) REQUIRE(v.volume[i] > 0);
    const VoronoiSummary s = summarize_voronoi(v);
    const double L3 = *p.box * *p.box * *p.box;
    CHECK(std::abs(s.volume_sum / L3 - 1) < 1e-10);
    CHECK(s.packing_fraction == Approx(p.packing_fraction()).epsilon(1e-10));
    CHECK(s.cells == n);
    CHECK(v.min_distance == Approx(p.summary.has("min_distance") ? p.summary.get_double("min_distance")
                                                                 : closest_pair(p.positions, p.box).distance)
                                .epsilon(1e-14));
  }
}

TEST_CASE("test_analyze_voronoi Delaunay engine: the ghost width changes nothing", "[analyze]") {
  // A thin layer forces certification searches, fix-up insertions and widenings; a thick one none. Both
  // must give the same cells to round-off (different triangulation orders: a few ulps of each cell).
  const Packing p = generate_poisson(4000, 5, 12.0);
  const VoronoiCells thin = voronoi_periodic_delaunay(p.positions, *p.box, 0.2);
  const VoronoiCells thick = voronoi_periodic_delaunay(p.positions, *p.box, 4.0);
  CHECK(thin.fixup_images > 0);
  CHECK(thick.fixup_images == 0);
  for (std::size_t i = 0; i < p.size(); ++i) REQUIRE(std::abs(thin.volume[i] - thick.volume[i]) < 1e-12);
}

TEST_CASE("test_analyze_voronoi tiny periodic inputs", "[analyze]") {
  const double L = 2.5;
  SECTION("one point: its cell is the cube") {
    const VoronoiCells v = voronoi_periodic({Vec3(0.3, 1.1, 2.0)}, L);
    CHECK(v.volume[0] == Approx(L * L * L).epsilon(1e-13));
    CHECK(v.min_distance == Approx(L));
  }
  SECTION("two points in BCC position: half the cube each") {
    const VoronoiCells v = voronoi_periodic({Vec3(0, 0, 0), Vec3(L / 2, L / 2, L / 2)}, L);
    CHECK(v.volume[0] == Approx(L * L * L / 2).epsilon(1e-13));
    CHECK(v.volume[1] == Approx(L * L * L / 2).epsilon(1e-13));
  }
  SECTION("a few random points") {
    Rng rng(3);
    Points x(7);
    for (auto& q : x) q = Vec3(rng.uniform() * L, rng.uniform() * L, rng.uniform() * L);
    CHECK(relative_sum_error(voronoi_periodic(x, L), L) < 1e-13);
  }
}

TEST_CASE("test_analyze_voronoi bounded engine on a tiling equals the periodic engine", "[analyze]") {
  // 3x3x3 copies of a periodic sample as one bounded sample: the central copy's cells are periodic cells.
  // The bounded path has no ghosts, no certificate and no clipping: an independent check of both periodic
  // engines.
  const double L = 4.0;
  const Packing p = generate_poisson(150, 8, L);
  Points tiled;
  std::vector<bool> wanted;
  for (int a = -1; a <= 1; ++a)
    for (int b = -1; b <= 1; ++b)
      for (int c = -1; c <= 1; ++c)
        for (const auto& x : p.positions) {
          tiled.push_back(x + L * Vec3(a, b, c));
          wanted.push_back(a == 0 && b == 0 && c == 0);
        }
  const VoronoiCells bounded = voronoi_bounded(tiled, wanted);
  const VoronoiCells periodic = voronoi_periodic(p.positions, L);
  const VoronoiCells periodic_delaunay = voronoi_periodic_delaunay(p.positions, L);
  std::size_t k = 0;
  for (std::size_t i = 0; i < tiled.size(); ++i) {
    if (!wanted[i]) {
      REQUIRE(std::isnan(bounded.volume[i]));
      continue;
    }
    REQUIRE(bounded.has_cell[i]);
    REQUIRE(std::abs(bounded.volume[i] - periodic.volume[k]) < 1e-12);
    REQUIRE(std::abs(bounded.volume[i] - periodic_delaunay.volume[k++]) < 1e-12);
  }
}

TEST_CASE("test_analyze_voronoi bounded: hull grains never get a cell", "[analyze]") {
  Rng rng(4);
  Points x(500);
  for (auto& q : x) q = Vec3(rng.uniform() * 6, rng.uniform() * 6, rng.uniform() * 6);
  const VoronoiCells v = voronoi_bounded(x, std::vector<bool>(x.size(), true));
  const auto d = distance_to_hull(x);
  std::size_t hull = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (d[i] == 0) {
      ++hull;
      CHECK(!v.has_cell[i]);
    } else {
      CHECK(v.has_cell[i]);
      CHECK(v.volume[i] > 0);
    }
  }
  CHECK(hull >= 4);
}

TEST_CASE("test_analyze_voronoi Poisson k, fast version", "[analyze]") {
  // 20 samples of 1e4 cells: the tolerance is the samples' own standard error times the two-sided 0.1%
  // quantile of Student's t with 19 degrees of freedom (3.88). Finite-N bias of k_moment is O(3/N) ~ 3e-4
  // relative, far below the standard error (~0.6%).
  const auto [mean, se] = poisson_k(10000, 20, 1000);
  INFO("mean k " << mean << " +- " << se);
  CHECK(se < 0.02 * kGilbert);  // the scatter itself is what it should be (~2.8% per sample)
  CHECK(std::abs(mean - kGilbert) < 3.88 * se);
}

TEST_CASE("test_analyze_voronoi Poisson k, Gilbert 1962", "[analyze][slow]") {
  // 10 samples of 1e5 cells: each scatters by ~0.9%, the mean by ~0.3%, so 1% is a 3-sigma test.
  const auto [mean, se] = poisson_k(100000, 10, 2000);
  std::printf("Poisson-Voronoi k_moment over 10 x 1e5 cells: %.4f +- %.4f (Gilbert 5.586)\n", mean, se);
  CHECK(std::abs(mean / kGilbert - 1) < 0.01);
}

TEST_CASE("test_analyze_voronoi Finney's experimental packing", "[analyze]") {
  // Finney (1970), 4021 ball bearings, coordinates in units of the radius: --bounded --diameter 2.
  const std::string path = std::string(GRANPACK_SOURCE_DIR) + "/data/experiments/finney1970/centres.txt";
  TextImportOptions t;
  t.diameter = 2;
  const Packing p = import_text(path, t);
  REQUIRE(p.size() == 4021);
  const VoronoiCells v = voronoi_bounded(p.positions, interior_mask(p.positions, 2.0));
  const VoronoiSummary s = summarize_voronoi(v);
  INFO("cells " << s.cells << " phi " << s.packing_fraction << " k " << s.fit.k_moment);
  CHECK(s.cells > 1000);
  // The ranges: random close packing, and the k of dense experimental packings (Aste et al.).
  CHECK(s.packing_fraction >= 0.62);
  CHECK(s.packing_fraction <= 0.655);
  CHECK(s.fit.k_moment >= 11);
  CHECK(s.fit.k_moment <= 17);
  // Apparent overlaps of 1.7% (closest pair 0.9828 d, the data set's README) are reported, not fatal.
  CHECK(s.min_distance == Approx(0.9828).margin(1e-4));
}
