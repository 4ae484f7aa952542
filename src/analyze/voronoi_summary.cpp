#include "analyze/voronoi_summary.hpp"

#include <cmath>

namespace granpack {

VoronoiSummary summarize_voronoi(const VoronoiCells& c) {
  VoronoiSummary s;
  s.grains = c.volume.size();
  std::vector<double> v;
  v.reserve(s.grains);
  for (std::size_t i = 0; i < s.grains; ++i)
    if (c.has_cell[i]) v.push_back(c.volume[i]);
  s.cells = v.size();
  s.fit = fit_kgamma(v, s.vmin);
  s.volume_sum = std::isfinite(s.fit.mean) ? s.fit.mean * double(s.cells) : 0.0;
  s.packing_fraction = s.cells ? double(s.cells) * (M_PI / 6.0) / s.volume_sum : NAN;
  s.entropy_moment = s.fit.k_moment * (1.0 + std::log(s.fit.chi_moment));
  s.entropy_mle = s.fit.k_mle * (1.0 + std::log(s.fit.chi_mle));
  s.min_distance = c.min_distance;
  return s;
}

Attributes summary_attributes(const VoronoiSummary& s) {
  // Undefined is NaN in the file as it is null in JSON: equal cells give k = inf (and chi = 0), not a fit.
  const bool k_defined = std::isfinite(s.fit.k_moment);
  const auto defined = [](double x) { return std::isfinite(x) ? x : NAN; };
  Attributes a;
  a.set("cells", static_cast<long long>(s.cells));
  a.set("mean_volume", s.fit.mean);
  a.set("sigma_v", s.fit.sigma);
  a.set("k_moment", defined(s.fit.k_moment));
  a.set("k_mle", defined(s.fit.k_mle));
  a.set("chi_moment", k_defined ? defined(s.fit.chi_moment) : NAN);
  a.set("chi_mle", defined(s.fit.chi_mle));
  a.set("ks_distance", s.fit.ks_distance);
  a.set("packing_fraction", s.packing_fraction);
  a.set("volume_sum", s.volume_sum);
  a.set("cells_below_vmin", static_cast<long long>(s.fit.below_vmin));
  a.set("ks_fit", s.fit.ks_fit);
  a.set("k_mle_stderr", s.fit.k_mle_stderr);
  a.set("entropy_moment", defined(s.entropy_moment));
  a.set("entropy_mle", defined(s.entropy_mle));
  a.set("vmin", s.vmin);
  a.set("grains", static_cast<long long>(s.grains));
  a.set("flagged", static_cast<long long>(s.grains - s.cells));
  a.set("min_distance", s.min_distance);
  return a;
}

}  // namespace granpack
