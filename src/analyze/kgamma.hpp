// The k-gamma distribution of Aste & Di Matteo: a volume V (one Voronoi cell, or a whole sample's total)
// minus its minimum Vmin is gamma distributed with shape k and scale chi = (Vbar - Vmin) / k,
//   f(V) = (V - Vmin)^(k-1) exp(-(V - Vmin)/chi) / (Gamma(k) chi^k),   V > Vmin.
// k counts "elementary cells", chi is the compactivity-like free volume per cell. Here: the density and
// distribution function, both estimators of k (moments; maximum likelihood with Vmin fixed), the
// Kolmogorov-Smirnov distance to the fit, and a gamma sampler for tests and null distributions. Used for
// the local (per-cell) statistics of `granpack voronoi` and for the global fluctuations of the workflow.
#pragma once
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "util/rng.hpp"

namespace granpack {

// The smallest Voronoi cell of equal spheres of diameter 1: the regular dodecahedron circumscribing the
// sphere, 10 sqrt(130 - 58 sqrt 5) r^3 with r = 1/2, = 0.693786 d^3.
inline const double kVoronoiVmin = 10.0 * std::sqrt(130.0 - 58.0 * std::sqrt(5.0)) / 8.0;

// Density and distribution function of V; 0 below vmin. k > 0, chi > 0.
double kgamma_pdf(double v, double k, double chi, double vmin);
double kgamma_cdf(double v, double k, double chi, double vmin);

struct KGammaFit {
  std::size_t n = 0;
  double mean = NAN;        // sample mean of V
  double sigma = NAN;       // sample standard deviation of V (divisor n - 1)
  double k_moment = NAN;    // (mean - vmin)^2 / sigma^2
  double chi_moment = NAN;  // (mean - vmin) / k_moment
  // Maximum likelihood with vmin fixed: x = V - vmin, solve ln k - psi(k) = ln(mean x) - mean(ln x);
  // chi_mle = mean x / k_mle. NaN when some V <= vmin (the likelihood is zero), all V are equal, or they are
  // so nearly equal (k beyond ~5e11) that the statistic is mostly round-off.
  double k_mle = NAN;
  double chi_mle = NAN;
  double k_mle_stderr = NAN;  // asymptotic: sqrt(k / (n (k psi'(k) - 1))), independent gamma samples
  std::size_t below_vmin = 0;  // values V <= vmin
  // Kolmogorov-Smirnov distance sup |F_n - F| to the k-gamma with the ML fit if defined, else the moment
  // fit ("mle" | "moment"; "none" and NaN when neither defines a distribution).
  double ks_distance = NAN;
  std::string ks_fit = "none";
};

// All of the above for the values v (any order). Needs n >= 2 for anything but the mean.
KGammaFit fit_kgamma(const std::vector<double>& v, double vmin);

// The shape k > 0 with ln k - psi(k) = s, for s > 0 (GSL digamma, Brent's method on the bracket
// [1/(2s), 1/s], which holds because 1/(2k) < ln k - psi(k) < 1/k for every k > 0).
double gamma_mle_shape(double s);
// gamma_mle_shape uses the large-k series below this statistic (k above ~5e5), the root finder above it.
constexpr double kGammaSeriesBelow = 1e-6;
// fit_kgamma leaves k_mle null below this statistic (k above ~5e11: s is then mostly round-off).
constexpr double kGammaUnresolvedBelow = 1e-12;

// sup |F_n - F| of the sample v against the k-gamma with (k, chi, vmin).
double ks_distance_kgamma(std::vector<double> v, double k, double chi, double vmin);
namespace detail {
// The same, counting the distribution function's evaluations (for the tests: most values need none).
double ks_distance_kgamma(std::vector<double> v, double k, double chi, double vmin, std::size_t& evaluations);
}  // namespace detail

// One draw from Gamma(shape, 1): Marsaglia & Tsang (2000), written out over the project's portable Rng so
// that a seed gives the same numbers everywhere; shape < 1 by the boost U^(1/shape) of shape + 1.
double sample_gamma(Rng& rng, double shape);

}  // namespace granpack
