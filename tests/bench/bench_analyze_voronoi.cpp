// Voronoi engine benchmark helper (tests/bench/bench_voronoi.sh drives it).
//   bench_analyze_voronoi points CASE N SEED OUT.h5   write a periodic packing: CASE = poisson | fcc (FCC
//                                                      crystal, nearest distance 1, jittered by 0.05 d)
//   bench_analyze_voronoi engine IN.h5                the periodic engine (clipping) in-process, TSV: CPU
//                                                      seconds, cells per second, its counts (exact tests,
//                                                      exact vertices, vertices per cell), the volume sum's
//                                                      relative error
//   bench_analyze_voronoi delaunay IN.h5 [WIDTH...]   the Delaunay engine (the independent check) for each
//                                                      ghost width factor: CPU seconds and its counts
//                                                      (ghosts, fix-ups, exact circumcentres), and the largest
//                                                      difference from the clipping engine's volumes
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

static double volume_error(const VoronoiCells& v, double L) {
  double sum = 0;
  for (double x : v.volume) sum += x;
  return sum / (L * L * L) - 1;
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
  if (mode == "engine" && argc == 3) {
    const Packing p = read_packing(argv[2]);
    std::printf("engine\tn\tcpu_seconds\tcells_per_second\texact_tests\texact_vertices\tvertices_per_cell"
                "\tvolume_error\n");
    const double t0 = cpu_seconds();
    const VoronoiCells v = voronoi_periodic(p.positions, *p.box);
    const double t = cpu_seconds() - t0;
    std::printf("clip\t%zu\t%.4f\t%.4g\t%zu\t%zu\t%.3f\t%.3g\n", p.size(), t, p.size() / t, v.exact_tests,
                v.exact_circumcentres, double(v.cell_vertices) / p.size(), volume_error(v, *p.box));
    return 0;
  }
  if (mode == "delaunay" && argc >= 3) {
    const Packing p = read_packing(argv[2]);
    const VoronoiCells clip = voronoi_periodic(p.positions, *p.box);
    std::printf("width\tn\tcpu_seconds\tcells_per_second\tghosts\tfixups\twidenings\texact\ttetrahedra"
                "\tvolume_error\tmax_difference_from_clip\n");
    for (int a = 3; a < argc || a == 3; ++a) {
      const double width = a < argc ? std::atof(argv[a]) : kGhostWidthFactor;
      const double t0 = cpu_seconds();
      const VoronoiCells v = voronoi_periodic_delaunay(p.positions, *p.box, width);
      const double t = cpu_seconds() - t0;
      double diff = 0;
      for (std::size_t i = 0; i < p.size(); ++i) diff = std::max(diff, std::abs(v.volume[i] - clip.volume[i]));
      std::printf("%g\t%zu\t%.4f\t%.4g\t%zu\t%zu\t%d\t%zu\t%zu\t%.3g\t%.3g\n", width, p.size(), t, p.size() / t,
                  v.ghosts, v.fixup_images, v.widenings, v.exact_circumcentres, v.tetrahedra,
                  volume_error(v, *p.box), diff);
      if (a >= argc) break;
    }
    return 0;
  }
  std::fprintf(stderr, "usage: bench_analyze_voronoi points CASE N SEED OUT.h5 | engine IN.h5 | "
                       "delaunay IN.h5 [WIDTH...]\n");
  return 2;
} catch (const std::exception& e) {
  std::fprintf(stderr, "bench_analyze_voronoi: %s\n", e.what());
  return 1;
}
