#include "analyze/kgamma.hpp"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_sf_psi.h>

#include <algorithm>
#include <memory>

#include "util/error.hpp"

namespace granpack {

namespace {

// Neumaier's compensated sum: the log-likelihood statistic ln(mean x) - mean(ln x) is a small difference of
// O(1) numbers (about 1/(2k)), so the sums must not lose digits over a million terms.
class Sum {
 public:
  void add(double x) {
    const double t = s_ + x;
    c_ += std::abs(s_) >= std::abs(x) ? (s_ - t) + x : (x - t) + s_;
    s_ = t;
  }
  double value() const { return s_ + c_; }

 private:
  double s_ = 0, c_ = 0;
};

// GSL's default handler aborts the process; every GSL call here checks its own return value instead.
const bool kGslQuiet = (gsl_set_error_handler_off(), true);

double shape_equation(double k, void* s) { return std::log(k) - gsl_sf_psi(k) - *static_cast<double*>(s); }

}  // namespace

double kgamma_pdf(double v, double k, double chi, double vmin) {
  return v <= vmin ? 0.0 : gsl_ran_gamma_pdf(v - vmin, k, chi);
}

double kgamma_cdf(double v, double k, double chi, double vmin) {
  return v <= vmin ? 0.0 : gsl_cdf_gamma_P(v - vmin, k, chi);
}

double gamma_mle_shape(double s) {
  if (!(s > 0) || !std::isfinite(s)) throw Error("gamma_mle_shape: the statistic must be positive and finite");
  // Large k (nearly equal cells: lattices, jittered lattices): ln k - psi(k) is a difference of two numbers
  // near ln k that agree to ~1/(2k), so below s ~ 1e-6 it cannot be evaluated, let alone bracketed. There
  // the series ln k - psi(k) = 1/(2k) + 1/(12k^2) - 1/(120k^4) + ... truncated after two terms is exact to
  // ~1/(60k^3) relative (< 1e-17 at k > 5e5): solve 12 s k^2 - 6 k - 1 = 0.
  if (s < kGammaSeriesBelow) return (6.0 + std::sqrt(36.0 + 48.0 * s)) / (24.0 * s);
  (void)kGslQuiet;
  gsl_function f{&shape_equation, &s};
  std::unique_ptr<gsl_root_fsolver, void (*)(gsl_root_fsolver*)> solver(gsl_root_fsolver_alloc(gsl_root_fsolver_brent),
                                                                         gsl_root_fsolver_free);
  double lo = 0.5 / s, hi = 1.0 / s;
  // The bounds are strict inequalities, but at the ends round-off could flip a sign: widen slightly.
  lo *= 1 - 1e-12;
  hi *= 1 + 1e-12;
  if (gsl_root_fsolver_set(solver.get(), &f, lo, hi) != GSL_SUCCESS) throw Error("gamma_mle_shape: no bracket");
  double k = 0.75 / s;
  for (int iter = 0; iter < 200; ++iter) {
    if (gsl_root_fsolver_iterate(solver.get()) != GSL_SUCCESS) break;
    k = gsl_root_fsolver_root(solver.get());
    lo = gsl_root_fsolver_x_lower(solver.get());
    hi = gsl_root_fsolver_x_upper(solver.get());
    if (gsl_root_test_interval(lo, hi, 0.0, 1e-14) == GSL_SUCCESS) break;
  }
  return k;
}

KGammaFit fit_kgamma(const std::vector<double>& v, double vmin) {
  KGammaFit r;
  r.n = v.size();
  if (v.empty()) return r;
  Sum sum;
  for (double x : v) sum.add(x);
  r.mean = sum.value() / double(r.n);
  for (double x : v) r.below_vmin += x <= vmin;
  if (r.n < 2) return r;
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  if (*lo == *hi) {
    r.mean = *lo;  // not one ulp off: identical values have exactly zero spread, k is infinite
    r.sigma = 0;
  } else {
    Sum sq;
    for (double x : v) sq.add((x - r.mean) * (x - r.mean));
    r.sigma = std::sqrt(sq.value() / double(r.n - 1));
  }
  const double free = r.mean - vmin;
  r.k_moment = free * free / (r.sigma * r.sigma);
  r.chi_moment = free / r.k_moment;
  if (r.below_vmin == 0 && r.sigma > 0) {
    Sum logs;
    for (double x : v) logs.add(std::log(x - vmin));
    const double s = std::log(free) - logs.value() / double(r.n);
    // s > 0 for unequal values (Jensen), but it is computed to ~1e-16 absolute: below kGammaUnresolvedBelow
    // (k beyond ~5e11) round-off is more than 1e-4 of it, and k_mle is left null, as for equal cells.
    if (s >= kGammaUnresolvedBelow) {
      r.k_mle = gamma_mle_shape(s);
      r.chi_mle = free / r.k_mle;
      // k psi'(k) - 1 = 1/(2k) + 1/(6k^2) - ... cancels like the shape equation at large k: the same series.
      const double k = r.k_mle;
      const double curvature = k > 1e5 ? 0.5 / k + 1.0 / (6.0 * k * k) : k * gsl_sf_psi_1(k) - 1.0;
      r.k_mle_stderr = std::sqrt(k / (double(r.n) * curvature));
    }
  }
  if (std::isfinite(r.k_mle)) {
    r.ks_distance = ks_distance_kgamma(v, r.k_mle, r.chi_mle, vmin);
    r.ks_fit = "mle";
  } else if (std::isfinite(r.k_moment) && r.k_moment > 0 && r.chi_moment > 0) {
    r.ks_distance = ks_distance_kgamma(v, r.k_moment, r.chi_moment, vmin);
    r.ks_fit = "moment";
  }
  return r;
}

double sample_gamma(Rng& rng, double shape) {
  if (!(shape > 0)) throw Error("sample_gamma: shape must be positive");
  if (shape < 1) return sample_gamma(rng, shape + 1) * std::pow(rng.uniform_open0(), 1.0 / shape);
  const double d = shape - 1.0 / 3.0, c = 1.0 / std::sqrt(9.0 * d);
  for (;;) {
    const double x = rng.normal();
    double t = 1.0 + c * x;
    if (t <= 0) continue;
    const double v = t * t * t;
    const double u = rng.uniform_open0();
    if (std::log(u) < 0.5 * x * x + d - d * v + d * std::log(v)) return d * v;
  }
}

}  // namespace granpack
