// analyze/cna: exact common-neighbour counts on lattices and clusters whose q follow from geometry, the fast
// count against a brute-force O(N^2) count (periodic, including boxes between two and three cutoffs, and
// bounded with interior margins), the multi-cutoff pass against single runs, crystallinity, Finney's
// experimental packing, and bad parameters.
#include <catch2/catch.hpp>
#include <cmath>

#include "analyze/cna.hpp"
#include "geometry/box.hpp"
#include "geometry/convex_hull.hpp"
#include "io/text_packing.hpp"
#include "util/error.hpp"
#include "util/rng.hpp"

using namespace granpack;

namespace {

const std::vector<double> kSweep = {1.05, 1.1, 1.15, 1.2, 1.25, 1.3, 1.35, 1.4};  // the paper's range

// FCC, k^3 cubic cells of side sqrt 2 (nearest distance 1), periodic cube of side k sqrt 2.
Packing fcc(int k, double jitter = 0, std::uint64_t seed = 1) {
  const double a = std::sqrt(2.0);
  const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  Rng rng(seed);
  Packing p;
  p.box = k * a;
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j)
      for (int l = 0; l < k; ++l)
        for (const auto& b : basis) {
          Vec3 x = Vec3(i + b[0], j + b[1], l + b[2]) * a;
          if (jitter > 0) x += jitter * Vec3(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5);
          p.positions.push_back(wrap(x, *p.box));
        }
  return p;
}

// BCC with nearest distance 1: cubic cells of side 2/sqrt 3, two grains each, periodic.
Packing bcc(int k) {
  const double a = 2 / std::sqrt(3.0);
  Packing p;
  p.box = k * a;
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j)
      for (int l = 0; l < k; ++l) {
        p.positions.push_back(Vec3(i, j, l) * a);
        p.positions.push_back(Vec3(i + 0.5, j + 0.5, l + 0.5) * a);
      }
  return p;
}

// HCP (ABAB stacking of triangular layers, nearest distance 1): nx grains per row, ny rows, nz layers (ny, nz
// even). bounded: as generated. Periodic: each axis rescaled to the cube side nx; 26 x 30 x 32 needs
// strains of -0.07% (y) and +0.49% (z), so nearest distances stay within 1 +- 0.005 and the second shell
// (sqrt 2) above 1.4073: the neighbour topology of HCP at every cutoff from 1.05 to 1.4.
Packing hcp(int nx, int ny, int nz, bool periodic) {
  const double dy = std::sqrt(3.0) / 2, dz = std::sqrt(2.0 / 3.0);
  Packing p;
  for (int l = 0; l < nz; ++l)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        double x = i + 0.5 * (j % 2), y = j * dy;
        if (l % 2) x += 0.5, y += std::sqrt(3.0) / 6;
        p.positions.emplace_back(x, y, l * dz);
      }
  if (periodic) {
    const double L = nx;
    p.box = L;
    const Vec3 scale(1.0, L / (ny * dy), L / (nz * dz));
    for (auto& x : p.positions) x = wrap(Vec3(x.cwiseProduct(scale)), L);
  }
  return p;
}

// Uniform points: periodic cube of side L, or a bounded cube of side L.
Packing uniform(std::size_t n, double L, bool periodic, std::uint64_t seed) {
  Rng rng(seed);
  Packing p;
  if (periodic) p.box = L;
  for (std::size_t i = 0; i < n; ++i) p.positions.emplace_back(rng.uniform() * L, rng.uniform() * L, rng.uniform() * L);
  return p;
}

// The definition, by brute force: for each pair i < j of counted grains closer than c, q = the grains k whose
// image nearest to i is within c of both i and (the image of) j. Returns q counts and the mean degree.
struct Brute {
  std::vector<std::int64_t> q_counts;
  double mean_neighbours;
};
Brute brute_force(const Packing& p, double c, const std::vector<bool>& counted) {
  const std::size_t n = p.size();
  auto disp = [&](std::size_t i, std::size_t j) {
    Vec3 d = p.positions[j] - p.positions[i];
    return p.box ? min_image(d, *p.box) : d;
  };
  Brute b{{}, 0};
  std::size_t degree_sum = 0, grains = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!counted[i]) continue;
    ++grains;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i || disp(i, j).norm() >= c) continue;
      ++degree_sum;
      if (j < i || !counted[j]) continue;
      const Vec3 dij = disp(i, j);
      std::size_t q = 0;
      for (std::size_t k = 0; k < n; ++k) {
        if (k == i || k == j) continue;
        const Vec3 dik = disp(i, k);
        q += dik.norm() < c && (dik - dij).norm() < c;
      }
      if (q >= b.q_counts.size()) b.q_counts.resize(q + 1, 0);
      ++b.q_counts[q];
    }
  }
  b.mean_neighbours = double(degree_sum) / double(grains);
  return b;
}

std::int64_t total(const std::vector<std::int64_t>& v) {
  std::int64_t s = 0;
  for (auto x : v) s += x;
  return s;
}

}  // namespace

// Counts are integers: lattice results are asserted exactly (zero tolerance), fractions as exact ratios.

TEST_CASE("test_analyze_cna FCC and HCP: every pair has q = 4 at every cutoff from 1.05 to 1.4", "[analyze]") {
  // First shell at 1 (12 neighbours), second at sqrt 2 = 1.414 > 1.4: each nearest pair shares 4 neighbours.
  struct Case {
    const char* name;
    Packing p;
  };
  std::vector<Case> cases = {{"fcc k=4", fcc(4)},
                             {"fcc k=3 jittered 1e-9", fcc(3, 1e-9, 7)},
                             {"hcp periodic 26x30x32", hcp(26, 30, 32, true)}};
  for (auto& c : cases) {
    INFO(c.name);
    const CnaResult r = common_neighbours(c.p, kSweep);
    REQUIRE(r.cutoffs.size() == kSweep.size());
    for (std::size_t l = 0; l < kSweep.size(); ++l) {
      const CnaCutoff& k = r.cutoffs[l];
      CHECK(k.cutoff == kSweep[l]);
      CHECK(k.pairs == std::int64_t(6 * c.p.size()));  // 12 neighbours per grain, each pair counted once
      CHECK(k.q_counts.size() == 5);
      CHECK(k.q_counts[4] == k.pairs);
      CHECK(k.p(4) == 1.0);
      CHECK(k.mean_neighbours == 12.0);
      CHECK(std::isnan(k.delta()));  // p(2) = 0: Delta is undefined
    }
    CHECK(r.min_distance == Approx(1.0).margin(0.006));  // the strained HCP's nearest distance is 0.9993
  }
  // A box of two FCC cells (2.83 < 3 cutoffs): triangles must close through the same periodic images.
  const CnaResult small = common_neighbours(fcc(2), {1.255});
  CHECK(small.cutoffs[0].q_counts == std::vector<std::int64_t>{0, 0, 0, 0, 6 * 32});
}

TEST_CASE("test_analyze_cna HCP block, bounded: interior pairs have q = 4", "[analyze]") {
  const Packing p = hcp(14, 16, 14, false);
  const std::vector<bool> interior = interior_mask(p.positions, 2.0);
  const CnaResult r = common_neighbours(p, kSweep, 2.0);
  CHECK(r.counted_grains == std::size_t(std::count(interior.begin(), interior.end(), true)));
  REQUIRE(r.counted_grains > 100);
  for (const auto& k : r.cutoffs) {
    // Interior grains are 2 d inside the hull, so all their 12 neighbours are present.
    CHECK(k.pairs > 0);
    CHECK(k.q_counts[4] == k.pairs);
    CHECK(k.mean_neighbours == 12.0);
  }
}

TEST_CASE("test_analyze_cna BCC: the 1661 and 1441 pairs", "[analyze]") {
  // Nearest distance 1 (8 neighbours along <111>), second shell at a = 2/sqrt 3 = 1.1547 (6 along <100>),
  // third at a sqrt 2 = 1.633. Below a: the 8 nearest of a grain and of its <111> neighbour share none
  // (their offsets (+-a/2)^3 differ by (a/2)(1,1,1) only with a component 0 or a), so q = 0. Above a (14
  // neighbours): a <111> pair (0 and h(1,1,1), h = a/2) shares 2h(1,0,0), 2h(0,1,0), 2h(0,0,1), h(1,1,-1),
  // h(1,-1,1), h(-1,1,1): q = 6; a <100> pair (0 and 2h(1,0,0)) shares h(1,+-1,+-1): q = 4. Per grain 4
  // nearest and 3 second pairs: p(6) = 4/7, p(4) = 3/7, 7 pairs per grain, mean_neighbours 14.
  for (int k : {6, 3}) {  // k = 3: box 3.46 < 3 x 1.255, the image-checked path
    INFO("k = " << k);
    const Packing p = bcc(k);
    const std::size_t n = p.size();
    const std::vector<double> cutoffs =
        k == 6 ? kSweep : std::vector<double>{1.05, 1.1, 1.15, 1.2, 1.255, 1.3, 1.4, 1.6};
    const CnaResult r = common_neighbours(p, cutoffs);
    for (const auto& c : r.cutoffs) {
      INFO("cutoff " << c.cutoff);
      if (c.cutoff < 2 / std::sqrt(3.0)) {
        CHECK(c.pairs == std::int64_t(4 * n));
        CHECK(c.q_counts == std::vector<std::int64_t>{std::int64_t(4 * n)});
        CHECK(c.mean_neighbours == 8.0);
      } else {
        CHECK(c.pairs == std::int64_t(7 * n));
        CHECK(c.q_counts == std::vector<std::int64_t>{0, 0, 0, 0, std::int64_t(3 * n), 0, std::int64_t(4 * n)});
        CHECK(c.p(6) == double(4 * n) / double(7 * n));
        CHECK(c.p(4) == double(3 * n) / double(7 * n));
        CHECK(c.mean_neighbours == 14.0);
      }
    }
  }
}

TEST_CASE("test_analyze_cna 13-sphere icosahedron: centre-shell pairs have q = 5", "[analyze]") {
  // Centre plus 12 vertices at distance 1; neighbouring vertices are 1/sin(2 pi/5) = 1.0515 apart, the next
  // vertex-vertex distance is 1.7013. For a cutoff in (1.0515, 1.7013): centre-vertex pairs share the 5
  // vertices around that vertex (q = 5, 12 pairs); vertex-vertex edges share the centre and the 2 vertices
  // of the two faces on the edge (q = 3, 30 pairs). Below 1.0515 only the 12 centre pairs remain, q = 0.
  const double phi = (1 + std::sqrt(5.0)) / 2;
  Packing p;
  p.positions.emplace_back(0, 0, 0);
  for (double s : {-1.0, 1.0})
    for (double t : {-1.0, 1.0}) {
      p.positions.emplace_back(0, s, t * phi);
      p.positions.emplace_back(s, t * phi, 0);
      p.positions.emplace_back(t * phi, 0, s);
    }
  for (std::size_t i = 1; i < p.size(); ++i) p.positions[i].normalize();
  const double edge = 1 / std::sin(2 * M_PI / 5);
  REQUIRE((p.positions[1] - p.positions[2]).norm() > 0.99);  // sanity of the construction
  const CnaResult r = common_neighbours(p, {1.03, 1.06, 1.6}, 0.0);  // margin 0: every grain counts
  CHECK(r.counted_grains == 13);
  CHECK(r.min_distance == Approx(1.0).epsilon(1e-12));
  CHECK(r.cutoffs[0].q_counts == std::vector<std::int64_t>{12});
  for (int l : {1, 2}) {
    const CnaCutoff& c = r.cutoffs[l];
    CHECK(c.q_counts == std::vector<std::int64_t>{0, 0, 0, 30, 0, 12});
    CHECK(c.mean_neighbours == double(12 + 12 * 6) / 13.0);
  }
  CHECK(edge == Approx(1.0515).epsilon(1e-4));
  // Only the centre lies 0.5 inside the hull (inradius 0.7947): no pair has both grains counted.
  const CnaResult centre = common_neighbours(p, {1.06}, 0.5);
  CHECK(centre.counted_grains == 1);
  CHECK(centre.cutoffs[0].pairs == 0);
  CHECK(centre.cutoffs[0].mean_neighbours == 12.0);
  CHECK(std::isnan(centre.cutoffs[0].delta()));
}

TEST_CASE("test_analyze_cna fast count equals brute force, periodic and bounded", "[analyze]") {
  std::uint64_t seed = 100;
  // Periodic: sides from just over two cutoffs (images checked) to several; densities up to 3 per d^3 (q
  // up to ~20).
  for (double L : {2.7, 3.1, 3.9, 5.0, 8.0})
    for (double density : {1.15, 3.0}) {
      const Packing p = uniform(std::size_t(density * L * L * L), L, true, ++seed);
      std::vector<double> cutoffs = {0.8, 1.05, 1.255, 1.34};
      const CnaResult r = common_neighbours(p, cutoffs);
      const std::vector<bool> all(p.size(), true);
      for (const auto& c : r.cutoffs) {
        INFO("periodic L " << L << " density " << density << " cutoff " << c.cutoff);
        const Brute b = brute_force(p, c.cutoff, all);
        CHECK(c.q_counts == b.q_counts);
        CHECK(c.pairs == total(b.q_counts));
        CHECK(c.mean_neighbours == Approx(b.mean_neighbours).epsilon(1e-14));
      }
    }
  // Bounded: a cube of side 8, interior margins 0 (every grain), 1 and 2.
  for (double margin : {0.0, 1.0, 2.0}) {
    const Packing p = uniform(600, 8.0, false, ++seed);
    const std::vector<bool> counted = interior_mask(p.positions, margin);
    const CnaResult r = common_neighbours(p, {1.1, 1.255, 1.4, 2.0}, margin);
    CHECK(r.counted_grains == std::size_t(std::count(counted.begin(), counted.end(), true)));
    for (const auto& c : r.cutoffs) {
      INFO("bounded margin " << margin << " cutoff " << c.cutoff);
      const Brute b = brute_force(p, c.cutoff, counted);
      CHECK(c.q_counts == b.q_counts);
      CHECK(c.mean_neighbours == Approx(b.mean_neighbours).epsilon(1e-14));
    }
  }
}

TEST_CASE("test_analyze_cna minimum distance over all pairs", "[analyze]") {
  Packing p = uniform(400, 7.0, true, 9);
  p.positions[3] = Vec3(0.01, 3, 3);
  p.positions[4] = Vec3(6.98, 3, 3);  // 0.03 apart through the boundary
  CHECK(common_neighbours(p, {1.255}).min_distance == Approx(0.03).epsilon(1e-9));
  // No pair within the cutoff: the closest pair is still reported.
  Packing sparse;
  sparse.box = 10.0;
  sparse.positions = {Vec3(1, 1, 1), Vec3(4, 1, 1), Vec3(1, 5, 1)};
  const CnaResult r = common_neighbours(sparse, {1.255});
  CHECK(r.cutoffs[0].pairs == 0);
  CHECK(r.min_distance == Approx(3.0).epsilon(1e-12));
}

TEST_CASE("test_analyze_cna one pass over several cutoffs equals separate runs", "[analyze]") {
  const Packing p = uniform(4000, std::cbrt(4000 / 1.15), true, 21);
  const std::vector<double> shuffled = {1.3, 1.05, 1.4, 1.2, 1.1, 1.35, 1.15, 1.25};
  const CnaResult multi = common_neighbours(p, shuffled);
  REQUIRE(multi.cutoffs.size() == shuffled.size());
  for (std::size_t l = 0; l < shuffled.size(); ++l) {
    INFO("cutoff " << shuffled[l]);
    const CnaResult single = common_neighbours(p, {shuffled[l]});
    const CnaCutoff &a = multi.cutoffs[l], &b = single.cutoffs[0];
    CHECK(a.cutoff == shuffled[l]);  // the order asked for
    CHECK(a.q_counts == b.q_counts);
    CHECK(a.pairs == b.pairs);
    CHECK(a.mean_neighbours == b.mean_neighbours);
    CHECK(multi.min_distance == single.min_distance);
  }
}

TEST_CASE("test_analyze_cna crystalline fraction", "[analyze]") {
  CHECK(crystalline_fraction(fcc(4)) == 1.0);
  CHECK(crystalline_fraction(fcc(4, 0.02, 3)) == 1.0);  // jitter of 0.02 moves no distance across 1.255
  CHECK(crystalline_fraction(hcp(26, 30, 32, true)) == 1.0);
  // Uniform points at a packing's density (1.15 per d^3, 9.5 neighbours on average): a grain with exactly 12
  // neighbours and q = 4 on all 12 pairs would need a crystal-like neighbourhood; none among 4000.
  CHECK(crystalline_fraction(uniform(4000, std::cbrt(4000 / 1.15), true, 5)) == 0.0);
  // One vacancy in FCC: its 12 neighbours keep 11 neighbours each and stop counting. Every other grain keeps
  // its 12 neighbours, and a pair loses a common neighbour only if the vacancy neighboured both, which makes
  // them neighbours of the vacancy. So N - 1 grains remain, N - 13 of them crystalline.
  Packing v = fcc(5);
  const std::size_t n = v.size();
  v.positions.erase(v.positions.begin() + 37);
  CHECK(crystalline_fraction(v) == double(n - 13) / double(n - 1));
  // Bounded: grains near the surface lack neighbours.
  const Packing block = hcp(10, 12, 10, false);
  const double f = crystalline_fraction(block);
  CHECK(f > 0.2);
  CHECK(f < 1.0);
}

TEST_CASE("test_analyze_cna Finney's experimental packing", "[analyze]") {
  TextImportOptions t;
  t.diameter = 2.0;  // the file gives radius 1
  const Packing p = import_text(GRANPACK_SOURCE_DIR "/data/experiments/finney1970/centres.txt", t);
  REQUIRE(p.size() == 4021);
  const CnaResult r = common_neighbours(p, kSweep, 2.0);
  const CnaCutoff& c = r.cutoffs[4];  // 1.25, next to the paper's 1.255
  const CnaResult paper = common_neighbours(p, {1.255}, 2.0);
  const CnaCutoff& k = paper.cutoffs[0];
  // Reference: a third-party jammed packing at phi 0.646, cutoff 1.255: p(2) 0.05, p(3) 0.28, p(4) 0.51,
  // p(5) 0.15. Finney's sample is a little looser (phi ~0.637) and has ~9000 interior pairs (binomial
  // sigma < 0.006), so each fraction is allowed +-0.08 around the reference and q = 3, 4 must dominate.
  INFO("p2 " << k.p(2) << " p3 " << k.p(3) << " p4 " << k.p(4) << " p5 " << k.p(5) << " delta " << k.delta());
  CHECK(k.p(2) > 0.0);
  CHECK(k.p(2) < 0.13);
  CHECK(k.p(3) > 0.20);
  CHECK(k.p(3) < 0.36);
  CHECK(k.p(4) > 0.43);
  CHECK(k.p(4) < 0.59);
  CHECK(k.p(5) > 0.07);
  CHECK(k.p(5) < 0.23);
  CHECK(k.p(3) + k.p(4) > 0.7);
  CHECK(k.p(4) > k.p(3));
  CHECK(k.p(3) > std::max(k.p(2), k.p(5)));
  // Delta = p3 p5 / (p2 p4) = 1.65 for the reference; a ratio of small fractions, so a factor 3 either way.
  CHECK(k.delta() > 0.55);
  CHECK(k.delta() < 5.0);
  // Mean neighbours: ~6 contacts plus the shell 1 < r < 1.255 (4.1 d^3 at ~1.2 grains per d^3).
  CHECK(k.mean_neighbours > 9.0);
  CHECK(k.mean_neighbours < 13.0);
  // Apparent overlaps of 1.7% (the issue): reported, not fatal.
  CHECK(r.min_distance > 0.98);
  CHECK(r.min_distance < 0.99);
  // The margin rule keeps well under half of the 4021 grains of this ~16 d wide sample.
  CHECK(r.counted_grains > 1000);
  CHECK(r.counted_grains < 2500);
  // Over the sweep the weight moves to larger q: p(4) + p(5) + p(6) grows with the cutoff.
  for (std::size_t l = 1; l < r.cutoffs.size(); ++l) {
    const auto& a = r.cutoffs[l - 1];
    const auto& b = r.cutoffs[l];
    CHECK(b.p(4) + b.p(5) + b.p(6) + b.p(7) > a.p(4) + a.p(5) + a.p(6) + a.p(7));
  }
  CHECK(c.pairs <= k.pairs);
}

TEST_CASE("test_analyze_cna bad parameters are one-line errors", "[analyze]") {
  const Packing p = fcc(3);  // box 4.24
  CHECK_THROWS_AS(common_neighbours(p, {}), Error);
  CHECK_THROWS_AS(common_neighbours(p, {0.0}), Error);
  CHECK_THROWS_AS(common_neighbours(p, {-1.0}), Error);
  CHECK_THROWS_AS(common_neighbours(p, {std::nan("")}), Error);
  CHECK_THROWS_AS(common_neighbours(p, {INFINITY}), Error);
  CHECK_THROWS_AS(common_neighbours(p, {1.1, 1.2, 1.1}), Error);
  CHECK_THROWS_WITH(common_neighbours(p, {2.2}), Catch::Contains("twice the largest cutoff"));
  CHECK_NOTHROW(common_neighbours(p, {2.1}));  // 4.24 > 2 x 2.1
  const Packing b = hcp(6, 6, 6, false);
  CHECK_THROWS_AS(common_neighbours(b, {1.255}, -1.0), Error);
  CHECK_THROWS_AS(common_neighbours(b, {1.255}, std::nan("")), Error);
  CHECK_THROWS_WITH(common_neighbours(b, {1.255}, 50.0), Catch::Contains("inside the sample's convex hull"));
  CHECK_THROWS_AS(crystalline_fraction(p, 0.0), Error);
  CHECK_THROWS_AS(crystalline_fraction(p, 2.2), Error);
}
