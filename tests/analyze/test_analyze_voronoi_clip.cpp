// analyze/: the clipping engine (voronoi_cell.hpp, voronoi_periodic_clip.cpp) against exact cells and
// against the Delaunay engine, an independent construction (a triangulation of the points and their
// ghosts): single cells with planes through vertices and faces (ties the perturbation breaks), the simple
// cubic lattice (eight cells at every vertex), random, dense, clustered and tiny periodic inputs, a cell
// with hundreds of faces, two and four lanes giving the same bits, and duplicates refused.
#include <catch2/catch.hpp>

#include <cmath>

#include "analyze/voronoi.hpp"
#include "analyze/voronoi_cell.hpp"
#include "generate/poisson.hpp"
#include "geometry/box.hpp"
#include "util/error.hpp"
#include "util/rng.hpp"

using namespace granpack;
using voronoi_detail::ClippedCell;

namespace {

// Largest |a - b| relative to the cell's own volume.
double max_relative_difference(const VoronoiCells& a, const VoronoiCells& b, double) {
  REQUIRE(a.volume.size() == b.volume.size());
  double d = 0;
  for (std::size_t i = 0; i < a.volume.size(); ++i) d = std::max(d, std::abs(a.volume[i] / b.volume[i] - 1));
  INFO("largest relative difference " << d);
  return d;
}

double relative_sum_error(const VoronoiCells& v, double L) {
  double sum = 0;
  for (double x : v.volume) sum += x;
  return std::abs(sum / (L * L * L) - 1);
}

// Random sequential addition of unit spheres: a dense-ish packing (phi ~ 0.3) without a generator.
Points rsa(std::size_t n, double L, std::uint64_t seed) {
  Rng rng(seed);
  Points x;
  while (x.size() < n) {
    const Vec3 p(rng.uniform() * L, rng.uniform() * L, rng.uniform() * L);
    bool free = true;
    for (const Vec3& q : x) free = free && min_image(q - p, L).squaredNorm() >= 1;
    if (free) x.push_back(p);
  }
  return x;
}

}  // namespace

TEST_CASE("test_analyze_voronoi_clip single cells", "[analyze]") {
  ClippedCell c;
  SECTION("the initial cube, and a bisector halving it") {
    c.reset(1.0);
    CHECK(c.volume() == Approx(8.0).epsilon(1e-15));
    CHECK(c.unbounded());
    CHECK(c.clip(Vec3(1, 0, 0)));  // x <= 1/2
    CHECK(c.volume() == Approx(6.0).epsilon(1e-15));
    CHECK(!c.clip(Vec3(3, 0, 0)));  // x <= 3/2: misses
    CHECK(c.volume() == Approx(6.0).epsilon(1e-15));
    CHECK(c.vertices() == 8);
  }
  SECTION("a bisector on a face, one through an edge and one through a vertex: exact ties, no change") {
    c.reset(1.0);
    // x <= 1 is the face x = 1 itself: the earlier plane (larger weight) keeps it; four vertices tie
    const bool on_face = c.clip(Vec3(2, 0, 0));
    const bool corner = c.clip(Vec3(1, 1, 0));  // x + y <= 1: a prism of volume 1 off the edge x = y = 1
    const bool on_vertex = c.clip(Vec3(-2, -2, -2));  // x + y + z >= -3 touches the corner (-1, -1, -1) only
    CHECK(c.exact_tests() == 5);
    CHECK(!on_face);
    CHECK(corner);
    CHECK(!on_vertex);
    CHECK(c.volume() == Approx(7.0).epsilon(1e-15));
  }
  SECTION("the unit cube from the 26 neighbours of the simple cubic lattice, in every order") {
    Points nb;
    for (int a = -1; a <= 1; ++a)
      for (int b = -1; b <= 1; ++b)
        for (int d = -1; d <= 1; ++d)
          if (a || b || d) nb.emplace_back(a, b, d);
    Rng rng(9);
    for (int trial = 0; trial < 50; ++trial) {
      for (std::size_t k = nb.size(); k > 1; --k) std::swap(nb[k - 1], nb[rng.below(k)]);
      c.reset(4.0);
      for (const Vec3& r : nb) c.clip(r);
      REQUIRE(!c.unbounded());
      REQUIRE(c.volume() == Approx(1.0).epsilon(1e-14));
    }
  }
}

TEST_CASE("test_analyze_voronoi_clip two and four lanes give the same bits", "[analyze]") {
  Rng rng(21);
  ClippedCell two, four;
  two.use_four_lanes(false);
  if (!four.use_four_lanes(true)) {
    WARN("no AVX: the four-lane test does not run here");
    return;
  }
  for (int trial = 0; trial < 2000; ++trial) {
    two.reset(8.0), four.reset(8.0);
    const int n = 5 + int(rng.below(60));
    const bool lattice = trial % 3 == 0;  // integer neighbours: ties everywhere
    for (int k = 0; k < n; ++k) {
      Vec3 r;
      do {
        for (int a = 0; a < 3; ++a) r[a] = lattice ? double(int(rng.below(5)) - 2) : 4 * rng.uniform() - 2;
      } while (r.squaredNorm() == 0);
      REQUIRE(two.clip(r) == four.clip(r));
    }
    REQUIRE(two.vertices() == four.vertices());
    REQUIRE(two.volume() == four.volume());
    REQUIRE(two.radius() == four.radius());
  }
}

TEST_CASE("test_analyze_voronoi_clip the simple cubic lattice: unit cubes", "[analyze]") {
  for (int m : {1, 2, 3, 5}) {
    Points x;
    for (int a = 0; a < m; ++a)
      for (int b = 0; b < m; ++b)
        for (int d = 0; d < m; ++d) x.emplace_back(a, b, d);
    const VoronoiCells v = voronoi_periodic(x, double(m));
    INFO("m = " << m);
    for (double vol : v.volume) REQUIRE(vol == Approx(1.0).epsilon(1e-13));
    CHECK(v.min_distance == Approx(1.0).epsilon(1e-15));
  }
}

// Tolerances: either engine's cell is a sum of ~100 pyramids from vertices accurate to ~1e-15 of the cell
// size (exact rationals where floating point is not), so two engines agree to ~1e-14 of a cell; 1e-13 leaves
// a factor 10. Cells spanning much of the box (clusters, tiny inputs, the 600-face cell's neighbours) sum
// pyramids of very different sizes: 1e-12.
TEST_CASE("test_analyze_voronoi_clip agrees with the Delaunay engine", "[analyze]") {
  SECTION("Poisson points") {
    const Packing p = generate_poisson(3000, 77, std::nullopt);
    const double L = *p.box;
    const VoronoiCells a = voronoi_periodic(p.positions, L), b = voronoi_periodic_delaunay(p.positions, L);
    CHECK(max_relative_difference(a, b, L) < 1e-13);
    CHECK(relative_sum_error(a, L) < 1e-12);
    CHECK(a.min_distance == Approx(b.min_distance).epsilon(1e-15));
    // 96 pi^2 / 35 (Meijering 1953); the count per cell scatters by ~6.7, so the mean of 3000 by ~0.45 %:
    // 2 % is a 4-sigma test
    CHECK(double(a.cell_vertices) / 3000 == Approx(27.07).epsilon(0.02));
  }
  SECTION("a dense random packing (random sequential addition, phi 0.3)") {
    const double L = 12.0;
    const Points x = rsa(std::size_t(0.3 * L * L * L / (M_PI / 6)), L, 5);
    const VoronoiCells a = voronoi_periodic(x, L), b = voronoi_periodic_delaunay(x, L);
    CHECK(max_relative_difference(a, b, L) < 1e-13);
    CHECK(a.min_distance >= 1.0);
  }
  SECTION("clusters in a nearly empty box: huge cells, many shells, images across the box") {
    Rng rng(6);
    const double L = 40.0;
    Points x;
    for (int k = 0; k < 400; ++k) {
      const double s = k % 2 ? 1.0 : 3.0;  // two tight clumps near opposite corners
      const Vec3 base = k % 2 ? Vec3(1, 1, 1) : Vec3(37, 38, 36);
      x.push_back(wrap(base + s * Vec3(rng.uniform(), rng.uniform(), rng.uniform()), L));
    }
    const VoronoiCells a = voronoi_periodic(x, L), b = voronoi_periodic_delaunay(x, L);
    CHECK(max_relative_difference(a, b, L) < 1e-12);
    CHECK(relative_sum_error(a, L) < 1e-12);
  }
  SECTION("tiny inputs: a grain is its own neighbour across the box") {
    Rng rng(8);
    for (std::size_t n : {1, 2, 3, 5, 9, 17, 40}) {
      const double L = 3.0;
      Points x(n);
      for (auto& q : x) q = Vec3(rng.uniform() * L, rng.uniform() * L, rng.uniform() * L);
      const VoronoiCells a = voronoi_periodic(x, L), b = voronoi_periodic_delaunay(x, L);
      INFO("n = " << n);
      CHECK(max_relative_difference(a, b, L) < 1e-12);
      CHECK(relative_sum_error(a, L) < 1e-13);
    }
  }
}

TEST_CASE("test_analyze_voronoi_clip a cell with hundreds of faces", "[analyze]") {
  // 600 grains on a sphere of radius 3 around one: the centre's cell has ~600 faces (past the first plane
  // table and vertex capacities), the shell grains' cells reach far out.
  Rng rng(12);
  const double L = 30.0;
  Points x{Vec3(15, 15, 15)};
  for (int k = 0; k < 600; ++k) {
    const double z = 2 * rng.uniform() - 1, phi = 2 * M_PI * rng.uniform(), s = std::sqrt(1 - z * z);
    x.push_back(Vec3(15, 15, 15) + 3.0 * Vec3(s * std::cos(phi), s * std::sin(phi), z));
  }
  const VoronoiCells a = voronoi_periodic(x, L), b = voronoi_periodic_delaunay(x, L);
  CHECK(max_relative_difference(a, b, L) < 1e-12);
  // The centre's cell circumscribes the sphere of radius 3/2 (every face is tangent to it); 600 random
  // tangent planes leave corners of about 1 % of its volume.
  const double ball = 4.0 / 3.0 * M_PI * 1.5 * 1.5 * 1.5;
  CHECK(a.volume[0] > ball);
  CHECK(a.volume[0] < 1.03 * ball);
}

TEST_CASE("test_analyze_voronoi_clip refuses duplicates and bad boxes", "[analyze]") {
  CHECK_THROWS_WITH(voronoi_periodic({Vec3(1, 1, 1), Vec3(2, 2, 2), Vec3(1, 1, 1)}, 4.0),
                    Catch::Contains("same position"));
  CHECK_THROWS_AS(voronoi_periodic({}, 4.0), Error);
  CHECK_THROWS_AS(voronoi_periodic({Vec3(1, 1, 1)}, std::nan("")), Error);
}
