// analyze/: the k-gamma pieces against exact results (the shape equation, the density/distribution pair)
// and against synthetic gamma samples, with tolerances from each estimator's own statistical error.
#include <catch2/catch.hpp>
#include <gsl/gsl_sf_psi.h>

#include <cmath>

#include "analyze/kgamma.hpp"
#include "util/rng.hpp"

using namespace granpack;

// 1.63 / sqrt(n): the 1% critical value of the Kolmogorov distribution for a fully specified F. With the
// parameters fitted to the same sample the KS statistic is stochastically smaller (Lilliefors), so the bound
// is conservative there.
static double ks_critical(std::size_t n) { return 1.63 / std::sqrt(double(n)); }

static std::vector<double> kgamma_sample(Rng& rng, std::size_t n, double k, double chi, double vmin) {
  std::vector<double> v(n);
  for (auto& x : v) x = vmin + chi * sample_gamma(rng, k);
  return v;
}

TEST_CASE("test_analyze_kgamma Vmin is the dodecahedron around a unit sphere", "[analyze]") {
  // Regular dodecahedron with inradius 1/2: edge a = 1 / sqrt((25 + 11 sqrt 5) / 10), V = (15 + 7 sqrt 5) a^3 / 4.
  const double s5 = std::sqrt(5.0), a = 1.0 / std::sqrt((25 + 11 * s5) / 10);
  CHECK(kVoronoiVmin == Approx((15 + 7 * s5) / 4 * a * a * a).epsilon(1e-14));
  CHECK(std::abs(kVoronoiVmin - 0.693786) < 5e-7);  // the 6-digit value
}

TEST_CASE("test_analyze_kgamma shape equation is solved to round-off", "[analyze]") {
  for (double k : {0.05, 0.7, 1.0, 3.3, 5.586, 14.0, 120.0, 2500.0}) {
    const double s = std::log(k) - gsl_sf_psi(k);
    // ln k - psi(k) ~ 1/(2k) loses ~log10(k ln k / 1) digits to cancellation: 1e-11 holds to k ~ 1e3.
    CHECK(gamma_mle_shape(s) == Approx(k).epsilon(k > 1000 ? 1e-9 : 1e-11));
  }
}

TEST_CASE("test_analyze_kgamma pdf is the derivative of the cdf and integrates to one", "[analyze]") {
  const double k = 6.5, chi = 0.02, vmin = kVoronoiVmin;
  for (double v : {0.72, 0.75, 0.80, 0.85, 0.95}) {  // around the mode vmin + (k - 1) chi = 0.80
    const double h = 1e-6;
    const double deriv = (kgamma_cdf(v + h, k, chi, vmin) - kgamma_cdf(v - h, k, chi, vmin)) / (2 * h);
    // central difference: truncation h^2 |f'''| / 6 <~ 1e-8 f here (|f'''| / f <~ (k / min(x, chi))^3),
    // round-off eps F / (h f) <~ 1e-10
    CHECK(deriv == Approx(kgamma_pdf(v, k, chi, vmin)).epsilon(1e-6));
  }
  CHECK(kgamma_cdf(vmin, k, chi, vmin) == 0.0);
  CHECK(kgamma_pdf(vmin - 0.1, k, chi, vmin) == 0.0);
  CHECK(kgamma_cdf(vmin + 100 * k * chi, k, chi, vmin) == Approx(1.0).epsilon(1e-15));
}

TEST_CASE("test_analyze_kgamma sampler has the gamma distribution", "[analyze]") {
  Rng rng(2024);
  for (double k : {0.4, 1.0, 5.586, 20.0}) {
    const std::size_t n = 20000;
    const auto v = kgamma_sample(rng, n, k, 1.0, 0.0);
    // KS against the exact Gamma(k, 1): below the 1% critical value.
    CHECK(ks_distance_kgamma(v, k, 1.0, 0.0) < ks_critical(n));
    double mean = 0;
    for (double x : v) mean += x / n;
    CHECK(std::abs(mean - k) < 4 * std::sqrt(k / n));  // Var = k: 4 standard errors
  }
}

TEST_CASE("test_analyze_kgamma estimators recover k within their statistical errors", "[analyze]") {
  Rng rng(77);
  const double vmin = kVoronoiVmin;
  for (double k : {1.0, 2.0, 5.586, 12.0, 30.0}) {
    const std::size_t n = 20000;
    const double chi = 0.05;
    std::vector<double> v;
    if (k == std::floor(k) && k <= 12) {
      // Integer k: independently of the sampler, a sum of k exponentials.
      v.resize(n);
      for (auto& x : v) {
        double s = 0;
        for (int j = 0; j < int(k); ++j) s -= std::log(rng.uniform_open0());
        x = vmin + chi * s;
      }
    } else {
      v = kgamma_sample(rng, n, k, chi, vmin);
    }
    const KGammaFit f = fit_kgamma(v, vmin);
    REQUIRE(f.below_vmin == 0);
    REQUIRE(std::isfinite(f.k_mle));
    // Fisher information of the gamma shape (scale unknown): Var(k_mle) = k / (n (k psi'(k) - 1)).
    const double se_mle = std::sqrt(k / (n * (k * gsl_sf_psi_1(k) - 1)));
    CHECK(std::abs(f.k_mle - k) < 4 * se_mle);
    CHECK(f.k_mle_stderr == Approx(se_mle).epsilon(0.05));  // evaluated at k_mle instead of k
    // Moment estimator, delta method on (mean, variance) of a gamma: Var(k_moment) = 2 k (k + 1) / n.
    CHECK(std::abs(f.k_moment - k) < 4 * std::sqrt(2 * k * (k + 1) / n));
    CHECK(f.chi_mle == Approx((f.mean - vmin) / f.k_mle));
    CHECK(f.ks_fit == "mle");
    CHECK(f.ks_distance < ks_critical(n));  // matching family: small
  }
}

TEST_CASE("test_analyze_kgamma KS distance is large for a mismatched distribution", "[analyze]") {
  Rng rng(9);
  const std::size_t n = 20000;
  const auto v = kgamma_sample(rng, n, 2.0, 1.0, 0.0);  // k = 2 data against k = 8 with the same mean
  double exact = 0;  // sup |F_2 - F_8| on a fine grid: its error is far below the sampling term
  for (double x = 0; x < 20; x += 1e-4)
    exact = std::max(exact, std::abs(kgamma_cdf(x, 2, 1, 0) - kgamma_cdf(x, 8, 0.25, 0)));
  const double d = ks_distance_kgamma(v, 8.0, 0.25, 0.0);
  // |D_sample - D_exact| <= sup |F_n - F_2| < 1.63 / sqrt(n) with 99% probability.
  CHECK(std::abs(d - exact) < ks_critical(n));
  CHECK(d > 10 * ks_critical(n));
}

TEST_CASE("test_analyze_kgamma degenerate samples", "[analyze]") {
  const double vmin = kVoronoiVmin;
  SECTION("a cell below Vmin: no likelihood, moments and KS from the moment fit") {
    const std::vector<double> v = {0.65, 0.72, 0.75, 0.80, 0.78, 0.74};
    const KGammaFit f = fit_kgamma(v, vmin);
    CHECK(f.below_vmin == 1);
    CHECK(std::isnan(f.k_mle));
    CHECK(std::isnan(f.chi_mle));
    CHECK(std::isfinite(f.k_moment));
    CHECK(f.ks_fit == "moment");
    CHECK(std::isfinite(f.ks_distance));
  }
  SECTION("sample standard deviation with divisor n - 1") {
    const std::vector<double> v = {vmin + 1, vmin + 2, vmin + 3, vmin + 4};
    const KGammaFit f = fit_kgamma(v, vmin);
    CHECK(f.sigma == Approx(std::sqrt(5.0 / 3.0)).epsilon(1e-14));
    CHECK(f.k_moment == Approx(2.5 * 2.5 / (5.0 / 3.0)).epsilon(1e-14));
    CHECK(f.chi_moment == Approx(2.5 / f.k_moment).epsilon(1e-14));
  }
  SECTION("all cells equal (a perfect crystal): k is infinite, reported as undefined") {
    const std::vector<double> v(10, 0.7071067811865476);
    const KGammaFit f = fit_kgamma(v, vmin);
    CHECK(f.sigma == 0);
    CHECK(std::isinf(f.k_moment));
    CHECK(std::isnan(f.k_mle));
    CHECK(f.ks_fit == "none");
  }
}

TEST_CASE("test_analyze_kgamma nearly equal cells: large k from the series, null beyond round-off", "[analyze]") {
  // The two sides of the switch to the large-k series agree: the root finder is still good to ~1e-9 just
  // above s = 1e-6 (k ~ 5e5, see above), the series is exact there to ~1e-17.
  const double a = gamma_mle_shape(kGammaSeriesBelow * 1.0001), b = gamma_mle_shape(kGammaSeriesBelow * 0.9999);
  CHECK(a * 1.0001 == Approx(b * 0.9999).epsilon(1e-7));  // k s is continuous: ~1/2 + s/12 on both sides
  CHECK(gamma_mle_shape(1e-10) == Approx(0.5e10).epsilon(1e-9));
  // A jittered lattice: volumes with a relative spread of 1e-5 (k ~ 3.5e6 from the moments). This used to
  // fail with "no bracket" (granpack voronoi on FCC jittered by 1e-8 .. 1e-6 d). ML and moment k are two
  // estimators of one k: they agree to a few times sqrt(2/n) = 2% at n = 5000.
  Rng rng(11);
  const double vmin = kVoronoiVmin, cell = 1.0 / std::sqrt(2.0);
  std::vector<double> v(5000);
  for (double& x : v) x = cell * (1.0 + 1e-5 * rng.normal());
  const KGammaFit f = fit_kgamma(v, vmin);
  REQUIRE(std::isfinite(f.k_mle));
  CHECK(f.k_mle == Approx(f.k_moment).epsilon(0.08));
  CHECK(f.k_mle_stderr == Approx(f.k_mle * std::sqrt(2.0 / 5000)).epsilon(0.01));
  CHECK(f.ks_fit == "mle");
  // Spread 1e-9 (k ~ 3.5e14): the statistic ~ 1e-15 is below what double precision resolves: null, no error.
  for (double& x : v) x = cell * (1.0 + 1e-9 * rng.normal());
  const KGammaFit g = fit_kgamma(v, vmin);
  CHECK(std::isnan(g.k_mle));
  CHECK(std::isfinite(g.k_moment));
  CHECK(g.ks_fit == "moment");
}
