// analyze/: Voronoi cells of crystals, exact and jittered by 1e-12..1e-9 d, where fixed-tolerance methods
// fail (cospherical octahedra in FCC and HCP: six Voronoi cells meet at one vertex).
//
// What jitter does to the exact answer: moving the points by delta moves each face of cell i by
// (delta_i + delta_j).n/2 along its normal n and tilts it by O(|delta_j - delta_i|). For a Bravais lattice
// (FCC, BCC) every face is centred on the midpoint of its two points (inversion symmetry), so the tilt
// changes no volume to first order and
//     V_i = V0 + sum_j A_j n_j.(delta_i + delta_j)/2 + O(delta^2)
// with the lattice's face areas A_j; the O(delta^2) remainder (~1e-18 here) and round-off (~1e-14) are far
// below the 1e-12 we assert against this prediction. The new faces a jitter opens at the degenerate
// vertices have areas O(delta^2) and change volumes by O(delta^3). For HCP (not Bravais) we use the crude
// bound instead: |V_i - V0| <= (cell surface S) x (largest face displacement, |delta.n| + R_face |tilt|)
// <= 6 V0 (sqrt 3 + 0.71 * 2 sqrt 3) delta ~ 18 delta, with jitter delta per coordinate. Against the
// unperturbed V0 directly, the 1e-9 holds when jitter <= 1e-10 (first-order change <= ~7e-10).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "analyze/voronoi.hpp"
#include "geometry/box.hpp"
#include "geometry/convex_hull.hpp"
#include "util/rng.hpp"

using namespace granpack;

namespace {

struct Neighbour {
  std::array<int, 3> offset;  // in the lattice's integer coordinates
  double area;                // face area, d^2
};

// A periodic crystal with integer site coordinates u (position u * unit), nearest distance 1.
struct Crystal {
  double unit = 0, L = 0, V0 = 0;
  int period = 0;  // in integer coordinates
  std::vector<std::array<int, 3>> sites;
  std::vector<Neighbour> faces;
  Points ideal;
  std::map<std::array<int, 3>, std::size_t> index;

  void finish() {
    for (std::size_t i = 0; i < sites.size(); ++i) {
      index[sites[i]] = i;
      ideal.emplace_back(sites[i][0] * unit, sites[i][1] * unit, sites[i][2] * unit);
    }
  }
  std::size_t neighbour(std::size_t i, const Neighbour& f) const {
    std::array<int, 3> u;
    for (int k = 0; k < 3; ++k) u[k] = ((sites[i][k] + f.offset[k]) % period + period) % period;
    return index.at(u);
  }
};

// FCC, cube a = sqrt 2: sites of integer coordinates in units a/2 with even sum; 12 rhombic faces, each at
// distance 1/2, so V0 = 12 A (1/2) / 3 = 2A: A = V0 / 2 with V0 = a^3 / 4 = 1/sqrt 2.
Crystal fcc(int m) {
  Crystal c;
  c.unit = std::sqrt(2.0) / 2;
  c.period = 2 * m;
  c.L = m * std::sqrt(2.0);
  c.V0 = 1 / std::sqrt(2.0);
  for (int u = 0; u < 2 * m; ++u)
    for (int v = 0; v < 2 * m; ++v)
      for (int w = 0; w < 2 * m; ++w)
        if ((u + v + w) % 2 == 0) c.sites.push_back({u, v, w});
  for (int a = -1; a <= 1; ++a)
    for (int b = -1; b <= 1; ++b)
      for (int d = -1; d <= 1; ++d)
        if (std::abs(a) + std::abs(b) + std::abs(d) == 2) c.faces.push_back({{a, b, d}, c.V0 / 2});
  c.finish();
  return c;
}

// BCC with nearest distance 1: cube a = 2/sqrt 3, sites in units a/2 with all-even or all-odd coordinates.
// Truncated octahedron of edge e = a sqrt 2 / 4: 8 hexagons (3 sqrt 3 / 2) e^2 towards (+-1,+-1,+-1) and
// 6 squares e^2 towards the second neighbours at a; V0 = a^3 / 2.
Crystal bcc(int m) {
  Crystal c;
  const double a = 2 / std::sqrt(3.0), e = a * std::sqrt(2.0) / 4;
  c.unit = a / 2;
  c.period = 2 * m;
  c.L = m * a;
  c.V0 = a * a * a / 2;
  for (int u = 0; u < 2 * m; ++u)
    for (int v = 0; v < 2 * m; ++v)
      for (int w = 0; w < 2 * m; ++w)
        if (u % 2 == v % 2 && v % 2 == w % 2) c.sites.push_back({u, v, w});
  for (int a1 : {-1, 1})
    for (int a2 : {-1, 1})
      for (int a3 : {-1, 1}) c.faces.push_back({{a1, a2, a3}, 1.5 * std::sqrt(3.0) * e * e});
  for (int k = 0; k < 3; ++k)
    for (int s : {-2, 2}) {
      std::array<int, 3> o{0, 0, 0};
      o[k] = s;
      c.faces.push_back({o, e * e});
    }
  c.finish();
  return c;
}

Points jittered(const Crystal& c, double jitter, std::uint64_t seed) {
  Rng rng(seed);
  Points x = c.ideal;
  for (auto& p : x)
    for (int k = 0; k < 3; ++k) p[k] = wrap_coordinate(p[k] + jitter * (2 * rng.uniform() - 1), c.L);
  return x;
}

// The first-order volumes of the jittered crystal (see the header comment).
std::vector<double> linear_prediction(const Crystal& c, const Points& x) {
  std::vector<Vec3> delta(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) delta[i] = min_image(x[i] - c.ideal[i], c.L);
  std::vector<double> v(x.size(), c.V0);
  for (std::size_t i = 0; i < x.size(); ++i)
    for (const auto& f : c.faces) {
      const Vec3 n = Vec3(f.offset[0], f.offset[1], f.offset[2]).normalized();
      v[i] += f.area * n.dot(delta[i] + delta[c.neighbour(i, f)]) / 2;
    }
  return v;
}

double max_error(const std::vector<double>& a, const std::vector<double>& b) {
  double e = 0;
  for (std::size_t i = 0; i < a.size(); ++i) e = std::max(e, std::abs(a[i] - b[i]));
  return e;
}

double max_error(const std::vector<double>& a, double b) { return max_error(a, std::vector<double>(a.size(), b)); }

}  // namespace

TEST_CASE("test_analyze_voronoi_lattices FCC and BCC, exact and jittered", "[analyze]") {
  for (const Crystal& c : {fcc(10), bcc(10)})  // 4000 and 2000 cells
    for (double jitter : {0.0, 1e-12, 1e-11, 1e-10, 1e-9})
      for (bool clipping : {true, false}) {
        INFO((c.faces.size() == 12 ? "FCC" : "BCC") << " jitter " << jitter << (clipping ? ", clipping" : ", Delaunay"));
        const Points x = jitter == 0 ? c.ideal : jittered(c, jitter, 17);
        const VoronoiCells v = clipping ? voronoi_periodic(x, c.L) : voronoi_periodic_delaunay(x, c.L);
        REQUIRE(v.volume.size() == x.size());
        const auto predicted = linear_prediction(c, x);
        CHECK(max_error(v.volume, predicted) < 1e-12);
        if (jitter <= 1e-10) CHECK(max_error(v.volume, c.V0) < 1e-9);
        double sum = 0;
        for (double vol : v.volume) sum += vol;
        CHECK(std::abs(sum / (c.L * c.L * c.L) - 1) < 1e-12);
      }
}

TEST_CASE("test_analyze_voronoi_lattices HCP, a bounded crystal", "[analyze]") {
  // ABAB stacking of triangular layers, nearest distance 1, c/a = sqrt(8/3): cell = that of FCC, 1/sqrt 2.
  const double V0 = 1 / std::sqrt(2.0), h = std::sqrt(2.0 / 3.0);
  Points ideal;
  for (int k = 0; k < 12; ++k)
    for (int j = 0; j < 12; ++j)
      for (int i = 0; i < 12; ++i) {
        const double shift = (k % 2) ? 0.5 : 0.0, shift_y = (k % 2) ? std::sqrt(3.0) / 6 : 0.0;
        ideal.emplace_back(i + 0.5 * j + shift, j * std::sqrt(3.0) / 2 + shift_y, k * h);
      }
  const auto interior = interior_mask(ideal, 2.0);
  for (double jitter : {0.0, 1e-12, 1e-11, 1e-10, 1e-9}) {
    INFO("jitter " << jitter);
    Rng rng(23);
    Points x = ideal;
    for (auto& p : x)
      for (int k = 0; k < 3; ++k) p[k] += jitter * (2 * rng.uniform() - 1);
    const VoronoiCells v = voronoi_bounded(x, interior);
    std::size_t cells = 0;
    double worst = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      REQUIRE(bool(v.has_cell[i]) == bool(interior[i]));  // margin 2: no interior grain is on the hull
      if (!v.has_cell[i]) {
        CHECK(std::isnan(v.volume[i]));
        continue;
      }
      ++cells;
      worst = std::max(worst, std::abs(v.volume[i] - V0));
    }
    CHECK(cells > 200);
    CHECK(worst <= 18 * jitter + 1e-12);
    if (jitter <= 1e-10) CHECK(worst < 1e-9);
  }
}

// Debian's voro++ on the same jittered FCC, for the stability table: its wrong cells are counted and
// printed, never asserted (they depend on its version); ours must all be right. voro++ prints 6 significant
// digits (rounding <= 4e-7 here) and the jitter moves cells by <= 8e-9, so a cell off by more than 1e-5 is
// wrong, and so is a missing row.
TEST_CASE("test_analyze_voronoi_lattices Debian voro++ on jittered FCC (record)", "[analyze]") {
  const Crystal c = fcc(10);
  const bool have_voro = std::system("command -v voro++ > /dev/null 2>&1") == 0;
  for (double jitter : {1e-12, 1e-11, 1e-10, 1e-9}) {
    const Points x = jittered(c, jitter, 31);
    const auto predicted = linear_prediction(c, x);
    const VoronoiCells ours = voronoi_periodic(x, c.L);
    std::size_t ours_wrong = 0;
    for (std::size_t i = 0; i < x.size(); ++i) ours_wrong += std::abs(ours.volume[i] - predicted[i]) > 1e-12;
    CHECK(ours_wrong == 0);
    if (!have_voro) {
      WARN("voro++ not found: no comparison");
      continue;
    }
    const std::string in = "test_voronoi_fcc_" + std::to_string(int(-std::log10(jitter))) + ".txt";
    {
      std::ofstream f(in);
      char line[128];
      for (std::size_t i = 0; i < x.size(); ++i) {
        std::snprintf(line, sizeof line, "%zu %.17g %.17g %.17g\n", i, x[i][0], x[i][1], x[i][2]);
        f << line;
      }
    }
    char cmd[512];
    std::snprintf(cmd, sizeof cmd, "voro++ -p -o -c '%%i %%v' 0 %.17g 0 %.17g 0 %.17g %s", c.L, c.L, c.L, in.c_str());
    REQUIRE(std::system(cmd) == 0);
    std::vector<int> seen(x.size(), 0);
    std::size_t wrong = 0;
    std::ifstream out(in + ".vol");
    std::size_t id;
    double vol;
    while (out >> id >> vol) {
      REQUIRE(id < x.size());
      seen[id] = 1;
      wrong += std::abs(vol - predicted[id]) > 1e-5;
    }
    std::size_t missing = 0;
    for (int s : seen) missing += !s;
    std::printf("voro++ 0.4.6 -p on FCC (4000 cells) jittered by %g d: %zu wrong, %zu missing; granpack: %zu wrong\n",
                jitter, wrong, missing, ours_wrong);
    std::remove(in.c_str());
    std::remove((in + ".vol").c_str());
  }
}
