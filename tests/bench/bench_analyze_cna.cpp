// Benchmark of the common-neighbour engine, one measurement per process (so that the peak memory is that
// of the measurement). Prints one TSV row: case n cutoffs seconds pairs pairs_per_second peak_mib, where
// seconds is CPU time (user + sys) of the measured call and pairs is summed over the cutoffs.
//
//   bench_analyze_cna points poisson|fcc N OUT.h5       write test points as a packing
//   bench_analyze_cna run CASE F.h5 CUTOFFS METHOD      METHOD: engine | search | baseline; F.h5 is read
//                                                       before the clock starts
//
// poisson: uniform points at 1.15 grains per d^3 (packing fraction 0.602). fcc: FCC at packing fraction
// 0.6 (nearest distance 1.073), each coordinate jittered uniformly by +-0.1, 12 neighbours within 1.255.
// engine: common_neighbours() on the points in memory (grid, search, triangles, histograms). search: the
// cell grid and the forward pair search alone. baseline: the obvious method, per cutoff: neighbour lists
// (one std::vector per grain, sorted) from the same cell grid, then a merge intersection per pair.
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "analyze/cna.hpp"
#include "geometry/cell_grid.hpp"
#include "util/rng.hpp"

using namespace granpack;

namespace {

double cpu_seconds() {
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double peak_mib() {
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;
}

Packing points(const std::string& kind, std::size_t n) {
  Packing p;
  p.provenance = base_provenance("bench_analyze_cna " + kind);
  Rng rng(12345);
  if (kind == "poisson") {
    const double L = std::cbrt(double(n) / 1.15);
    p.box = L;
    p.positions.resize(n);
    for (auto& x : p.positions) x = Vec3(rng.uniform() * L, rng.uniform() * L, rng.uniform() * L);
  } else if (kind == "fcc") {
    const int k = std::max(1, int(std::lround(std::cbrt(double(n) / 4))));
    const double a = std::cbrt(4 * (M_PI / 6) / 0.6);  // 4 grains per cubic cell at packing fraction 0.6
    const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
    p.box = k * a;
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < k; ++j)
        for (int l = 0; l < k; ++l)
          for (const auto& b : basis) {
            const Vec3 x = Vec3(i + b[0], j + b[1], l + b[2]) * a +
                           0.2 * Vec3(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5);
            p.positions.push_back(wrap(x, *p.box));
          }
  } else {
    std::fprintf(stderr, "unknown kind '%s' (poisson or fcc)\n", kind.c_str());
    std::exit(2);
  }
  return p;
}

std::vector<double> parse_cutoffs(const std::string& text) {
  std::vector<double> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const auto comma = text.find(',', start);
    out.push_back(std::atof(text.substr(start, comma - start).c_str()));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

// The obvious method at one cutoff: q histogram of all pairs.
std::vector<std::int64_t> baseline(const Packing& p, double cutoff) {
  const std::size_t n = p.size();
  const CellGrid grid(p.positions, p.box, cutoff, 2 * n);
  std::vector<std::vector<std::uint32_t>> nb(n);
  grid.for_each_pair(cutoff, [&](std::size_t i, std::size_t j, const Vec3&) {
    nb[i].push_back(std::uint32_t(j));
    nb[j].push_back(std::uint32_t(i));
  });
  for (auto& l : nb) std::sort(l.begin(), l.end());
  std::vector<std::int64_t> hist;
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t j : nb[i]) {
      if (j < i) continue;
      std::size_t q = 0;
      auto a = nb[i].begin(), b = nb[j].begin();
      while (a != nb[i].end() && b != nb[j].end()) {
        if (*a < *b) ++a;
        else if (*b < *a) ++b;
        else ++q, ++a, ++b;
      }
      if (q >= hist.size()) hist.resize(q + 1, 0);
      ++hist[q];
    }
  return hist;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "points" && argc == 5) {
    write_packing(argv[4], points(argv[2], std::size_t(std::atoll(argv[3]))));
    return 0;
  }
  if (mode != "run" || argc != 6) {
    std::fprintf(stderr,
                 "usage: bench_analyze_cna points KIND N OUT.h5 | run CASE F.h5 CUTOFFS engine|search|baseline\n");
    return 2;
  }
  const std::string label = argv[2], method = argv[5];
  const Packing p = read_packing(argv[3]);
  const std::vector<double> cutoffs = parse_cutoffs(argv[4]);
  const double cmax = *std::max_element(cutoffs.begin(), cutoffs.end());
  std::int64_t pairs = 0;
  const double t0 = cpu_seconds();
  if (method == "engine") {
    const CnaResult r = common_neighbours(p, cutoffs);
    for (const auto& c : r.cutoffs) pairs += c.pairs;
  } else if (method == "search") {
    const CellGrid grid(p.positions, p.box, cmax, 2 * p.size());
    grid.for_each_forward_pair(cmax, [&](std::uint32_t, std::uint32_t, const Vec3&) { ++pairs; });
  } else if (method == "baseline") {
    std::vector<std::vector<std::int64_t>> hists;
    for (double c : cutoffs) hists.push_back(baseline(p, c));
    const double t1 = cpu_seconds();
    // The engine must agree (outside the timing).
    const CnaResult r = common_neighbours(p, cutoffs);
    for (std::size_t l = 0; l < cutoffs.size(); ++l) {
      if (hists[l] != r.cutoffs[l].q_counts) {
        std::fprintf(stderr, "baseline and engine disagree at cutoff %g\n", cutoffs[l]);
        return 1;
      }
      pairs += r.cutoffs[l].pairs;
    }
    std::printf("%s_%s\t%zu\t%zu\t%.4f\t%lld\t%.4g\t%.1f\n", method.c_str(), label.c_str(), p.size(), cutoffs.size(),
                t1 - t0, static_cast<long long>(pairs), double(pairs) / (t1 - t0), peak_mib());
    return 0;
  } else {
    std::fprintf(stderr, "unknown method '%s'\n", method.c_str());
    return 2;
  }
  const double s = cpu_seconds() - t0;
  std::printf("%s_%s\t%zu\t%zu\t%.4f\t%lld\t%.4g\t%.1f\n", method.c_str(), label.c_str(), p.size(), cutoffs.size(), s,
              static_cast<long long>(pairs), double(pairs) / s, peak_mib());
  return 0;
}
