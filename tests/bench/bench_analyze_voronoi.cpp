// Voronoi engine benchmark helper (tests/bench/bench_voronoi.sh drives it).
//   bench_analyze_voronoi points CASE N SEED OUT.h5   write a periodic packing: CASE = poisson | fcc (FCC
//                                                      crystal, nearest distance 1, jittered by 0.05 d)
//   bench_analyze_voronoi engine IN.h5 [WIDTH...]     tessellate in-process for each ghost width factor,
//                                                      TSV: width cpu_seconds cells_per_second and the
//                                                      engine's counts (ghosts, fix-ups, exact circumcentres)
//   bench_analyze_voronoi triangulation IN.h5         CGAL's plain Delaunay triangulation of the points alone
//                                                      (default bases, Epick, range insertion; no ghosts, no
//                                                      volumes): CPU seconds. The engine builds this and more,
//                                                      so its time bounds what any engine on CGAL can reach.
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "analyze/voronoi.hpp"
#include "geometry/box.hpp"
#include "generate/poisson.hpp"
#include "io/packing.hpp"
#include "util/error.hpp"
#include "util/rng.hpp"

using namespace granpack;

static double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

static Packing fcc(std::size_t n_target, std::uint64_t seed, double jitter) {
  const int m = std::max(1, int(std::lround(std::cbrt(n_target / 4.0))));
  const double a = std::sqrt(2.0), L = m * a;
  const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  Rng rng(seed);
  Packing p;
  p.box = L;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < m; ++k)
        for (const auto& b : basis) {
          Vec3 x((i + b[0]) * a, (j + b[1]) * a, (k + b[2]) * a);
          for (int c = 0; c < 3; ++c) x[c] = wrap_coordinate(x[c] + jitter * (2 * rng.uniform() - 1), L);
          p.positions.push_back(x);
        }
  p.provenance = base_provenance("bench_fcc");
  p.provenance.set("jitter", jitter);
  p.provenance.set("seed", static_cast<long long>(seed));
  return p;
}

int main(int argc, char** argv) try {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "points" && argc == 6) {
    const std::string which = argv[2];
    const std::size_t n = std::strtoull(argv[3], nullptr, 10);
    const std::uint64_t seed = std::strtoull(argv[4], nullptr, 10);
    Packing p;
    if (which == "poisson") p = generate_poisson(n, seed, std::nullopt);
    else if (which == "fcc") p = fcc(n, seed, 0.05);
    else throw Error("unknown case " + which);
    write_packing(argv[5], p);
    std::printf("%zu\n", p.size());
    return 0;
  }
  if (mode == "engine" && argc >= 3) {
    const Packing p = read_packing(argv[2]);
    std::printf("width\tn\tcpu_seconds\tcells_per_second\tghosts\tfixups\twidenings\texact\ttetrahedra"
                "\tvolume_error\n");
    for (int a = 3; a < argc || a == 3; ++a) {
      const double width = a < argc ? std::atof(argv[a]) : kGhostWidthFactor;
      const double t0 = cpu_seconds();
      const VoronoiCells v = voronoi_periodic(p.positions, *p.box, width);
      const double t = cpu_seconds() - t0;
      double sum = 0;
      for (double x : v.volume) sum += x;
      const double L3 = *p.box * *p.box * *p.box;
      std::printf("%g\t%zu\t%.4f\t%.4g\t%zu\t%zu\t%d\t%zu\t%zu\t%.3g\n", width, p.size(), t, p.size() / t, v.ghosts,
                  v.fixup_images, v.widenings, v.exact_circumcentres, v.tetrahedra, sum / L3 - 1);
      if (a >= argc) break;
    }
    return 0;
  }
  if (mode == "triangulation" && argc == 3) {
    using K = CGAL::Exact_predicates_inexact_constructions_kernel;
    const Packing p = read_packing(argv[2]);
    std::vector<K::Point_3> points;
    points.reserve(p.size());
    for (const Vec3& x : p.positions) points.emplace_back(x[0], x[1], x[2]);
    const double t0 = cpu_seconds();
    const CGAL::Delaunay_triangulation_3<K> dt(points.begin(), points.end());
    const double t = cpu_seconds() - t0;
    std::printf("n\tcpu_seconds\ttetrahedra\n%zu\t%.4f\t%zu\n", p.size(), t, dt.number_of_finite_cells());
    return 0;
  }
  std::fprintf(stderr, "usage: bench_analyze_voronoi points CASE N SEED OUT.h5 | engine IN.h5 [WIDTH...] | "
                       "triangulation IN.h5\n");
  return 2;
} catch (const std::exception& e) {
  std::fprintf(stderr, "bench_analyze_voronoi: %s\n", e.what());
  return 1;
}
