#include "generate/jt/jodrey_tory.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "analyze/cna.hpp"
#include "generate/jt/contraction_schedule.hpp"
#include "generate/jt/overlap_removal.hpp"
#include "geometry/box.hpp"
#include "geometry/cell_grid.hpp"
#include "geometry/verlet_list.hpp"
#include "util/error.hpp"
#include "util/json.hpp"
#include "util/rng.hpp"

namespace granpack {

namespace {

// The periodic images of a pair must stay out of reach: L > 2 (d_out + a minimal skin).
constexpr double kMinSideOverDiameter = 2.1;

// A number as a user typed it, for messages: 6 significant digits.
std::string brief(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

void check_parameters(const JtParameters& p) {
  if (p.n < 2) throw UsageError("--n must be at least 2");
  if (!(p.contraction > 0 && p.contraction < 1))
    throw UsageError("--contraction must lie in (0, 1), got " + brief(p.contraction));
  if (!(p.initial_fraction > 0 && p.initial_fraction <= 1))
    throw UsageError("--initial-fraction must lie in (0, 1], got " + brief(p.initial_fraction));
}

// Renumbers the points in cell order, so that the neighbours a sweep visits together sit together in memory
// (the sweep is several times faster than over randomly numbered points). origin follows the permutation.
void sort_spatially(Points& x, std::vector<std::uint32_t>& origin, double L, double cell_side) {
  const CellGrid grid(x, L, cell_side);
  const auto& order = grid.sorted_index();
  Points sorted(x.size());
  std::vector<std::uint32_t> sorted_origin(x.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    sorted[k] = x[order[k]];
    sorted_origin[k] = origin[order[k]];
  }
  x.swap(sorted);
  origin.swap(sorted_origin);
}

}  // namespace

JtResult generate_jt(const JtParameters& params, const std::function<void(const JtStatus&)>& observe) {
  check_parameters(params);
  const std::size_t n = params.n;
  const double phi0 = params.initial_fraction;
  // Lengths in initial outer diameters: d_out starts at 1 in a cube of side L.
  const double L = std::cbrt(double(n) * (M_PI / 6.0) / phi0);
  if (L < kMinSideOverDiameter) {
    const double n_min = std::ceil(std::pow(kMinSideOverDiameter, 3) * 6.0 * phi0 / M_PI);
    throw UsageError("--n " + std::to_string(n) + " is too small: the periodic cube must be wider than " +
                brief(kMinSideOverDiameter) + " sphere diameters, which takes at least " +
                std::to_string(long(n_min)) + " spheres at initial fraction " + brief(phi0));
  }
  const double skin = std::min(kJtSkin, 0.49 * L - 1.0);

  Rng rng(params.seed);
  Points x(n);
  for (auto& p : x)
    for (int k = 0; k < 3; ++k) p[k] = wrap_coordinate(rng.uniform() * L, L);

  std::vector<std::uint32_t> origin(n);  // origin[k]: which of the random centres x[k] is
  for (std::size_t i = 0; i < n; ++i) origin[i] = std::uint32_t(i);
  VerletList list(L, skin);
  OverlapRemoval removal;
  double phi_out = phi0, d_out = 1.0;
  double best_d_in = -1.0;
  long sweeps_since_best = 0;
  bool contracting = false;
  long sweeps = 0;
  bool sweep_limit = false;
  while (true) {
    if (params.max_sweeps > 0 && sweeps >= params.max_sweeps) {
      sweep_limit = true;
      break;
    }
    if (!list.covers(x, d_out)) {
      for (auto& p : x) p = wrap(p, L);
      sort_spatially(x, origin, L, d_out + skin);
      list.build(x, d_out);
    }
    const SweepResult s = removal.sweep(list, d_out, x);
    if (s.pushed == 0) break;  // nothing moved: every pair is at least d_out apart
    ++sweeps;
    const double d_in = s.min_distance;
    const double phi_in = phi0 * d_in * d_in * d_in;
    if (!contracting) {
      if (d_in > best_d_in) {
        best_d_in = d_in;
        sweeps_since_best = 0;
      } else if (++sweeps_since_best >= kJtPatience) {
        contracting = true;
      }
    }
    if (observe) observe({sweeps, phi_out, phi_in, s.pushed, contracting});
    if (contracting) {
      phi_out *= contraction_factor(phi_out, phi_in, params.contraction);
      d_out = std::cbrt(phi_out / phi0);
    }
  }

  // Rescale to d = 1 by the closest pair.
  for (auto& p : x) p = wrap(p, L);
  const double d_min = closest_pair(x, L).distance;
  const double scale = 1.0 / d_min;
  JtResult r;
  Packing& out = r.packing;
  out.box = L * scale;
  out.positions.resize(n);
  for (std::size_t k = 0; k < n; ++k) out.positions[origin[k]] = wrap(Vec3(x[k] * scale), *out.box);
  r.min_distance = closest_pair(out.positions, out.box).distance;
  if (!(r.min_distance >= 1.0 - 1e-12))
    throw Error("jt: internal error: the rescaled packing has a pair at distance " + format_double(r.min_distance));
  r.sweeps = sweeps;
  r.packing_fraction = out.packing_fraction();
  // The common-neighbour engine needs a box wider than twice its cutoff (fewer than ~20 spheres fail this).
  r.crystalline_fraction = *out.box > 2 * kCnaDefaultCutoff ? crystalline_fraction(out, kCnaDefaultCutoff)
                                                            : std::numeric_limits<double>::quiet_NaN();
  r.contracted = contracting;
  r.sweep_limit = sweep_limit;
  r.list_builds = list.builds();

  out.provenance = base_provenance("jt");
  out.provenance.set("n", static_cast<long long>(n));
  out.provenance.set("seed", static_cast<long long>(params.seed));
  out.provenance.set("contraction", params.contraction);
  out.provenance.set("initial_fraction", phi0);
  out.provenance.set("schedule",
                     "phi_out *= 1 - C 2^-j, j = max(0, floor(-log10(phi_out - phi_in))), once d_in has not "
                     "reached a new maximum for " + std::to_string(kJtPatience) + " sweeps");
  out.provenance.set("moves",
                     "every pair closer than d_out pushed apart along its axis, each sphere by (d_out (1 + 1e-12) - r) "
                     "/ 2; all pushes of a sweep from the same configuration, summed per sphere (Jacobi)");
  out.provenance.set("verlet_skin", skin);
  out.provenance.set("rng", "xoshiro256** seeded by splitmix64; uniform = (u64 >> 11) * 2^-53");
  if (params.max_sweeps > 0) out.provenance.set("max_sweeps", static_cast<long long>(params.max_sweeps));
  out.summary.set("packing_fraction", r.packing_fraction);
  out.summary.set("iterations", static_cast<long long>(sweeps));
  out.summary.set("min_distance", r.min_distance);
  out.summary.set("contraction", params.contraction);
  out.summary.set("seed", static_cast<long long>(params.seed));
  out.summary.set("n", static_cast<long long>(n));
  out.summary.set("crystalline_fraction", r.crystalline_fraction);
  out.summary.set("contracted", contracting ? 1 : 0);
  if (params.max_sweeps > 0) out.summary.set("stop_reason", sweep_limit ? "sweep_limit" : "no_overlap");
  return r;
}

}  // namespace granpack
