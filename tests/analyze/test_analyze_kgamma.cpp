// analyze/: the k-gamma pieces against exact results (the shape equation, the density/distribution pair)
// and against synthetic gamma samples, with tolerances from each estimator's own statistical error.
#include <catch2/catch.hpp>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_sf_psi.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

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

// The KS distance as it was computed before branch and bound: F at every sorted value.
static double ks_every_value(std::vector<double> v, double k, double chi, double vmin) {
  if (v.empty() || !(k > 0) || !(chi > 0) || !std::isfinite(k) || !std::isfinite(chi))
    return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const double n = double(v.size());
  double d = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double F = kgamma_cdf(v[i], k, chi, vmin);
    d = std::max({d, double(i + 1) / n - F, F - double(i) / n});
  }
  return d;
}

static std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

// Bit for bit the reference (NaN included), and the evaluation count of the branch and bound.
static std::size_t check_same_as_every_value(const std::vector<double>& v, double k, double chi, double vmin) {
  std::size_t evaluations = 0;
  const double d = detail::ks_distance_kgamma(v, k, chi, vmin, evaluations), ref = ks_every_value(v, k, chi, vmin);
  INFO("n = " << v.size() << ", k = " << k << ", chi = " << chi << ", vmin = " << vmin << ", D = " << d);
  CHECK(bits(d) == bits(ref));
  return evaluations;
}

TEST_CASE("test_analyze_kgamma KS branch and bound is bit for bit F at every value", "[analyze]") {
  Rng rng(314);
  const double vmin = kVoronoiVmin;
  SECTION("gamma samples, fitted, true and far-off parameters") {
    // Log-uniform sizes 1 .. 1e4, k across the pruned range to its limit, parameters from the fits (pruning
    // bites least: D ~ 1/sqrt(n)), the true ones, and far off (D large), some values below vmin.
    for (int t = 0; t < 300; ++t) {
      const std::size_t n = 1 + std::size_t(std::exp(rng.uniform() * std::log(1e4)));
      const double k = std::exp(std::log(0.2) + rng.uniform() * std::log(1e3 / 0.2)), chi = 0.01 + rng.uniform();
      auto v = kgamma_sample(rng, n, k, chi, vmin);
      if (t % 4 == 3)
        for (double& x : v) x -= 0.05 * chi * k;  // some below vmin: F = 0 there
      const KGammaFit f = fit_kgamma(v, vmin);
      if (std::isfinite(f.k_mle)) check_same_as_every_value(v, f.k_mle, f.chi_mle, vmin);
      if (std::isfinite(f.k_moment) && f.k_moment > 0) check_same_as_every_value(v, f.k_moment, f.chi_moment, vmin);
      check_same_as_every_value(v, k, chi, vmin);
      check_same_as_every_value(v, k * (0.5 + rng.uniform()), chi * (0.5 + rng.uniform()), vmin);
    }
  }
  SECTION("n = 1e5: exact, and most values need no F") {
    auto v = kgamma_sample(rng, 100000, 5.586, 0.05, vmin);
    const KGammaFit f = fit_kgamma(v, vmin);
    CHECK(check_same_as_every_value(v, f.k_mle, f.chi_mle, vmin) < v.size() / 20);
    CHECK(check_same_as_every_value(v, 2 * f.k_mle, f.chi_mle / 2, vmin) < v.size() / 20);
    CHECK(bits(ks_distance_kgamma(v, f.k_mle, f.chi_mle, vmin)) == bits(ks_every_value(v, f.k_mle, f.chi_mle, vmin)));
    check_same_as_every_value(v, 12.0, 0.05 * 5.586 / 12, vmin);
  }
  SECTION("ties: values on a coarse grid, few distinct values, all equal") {
    for (std::size_t n : {2, 3, 10, 1000, 30000}) {
      auto v = kgamma_sample(rng, n, 5.586, 0.05, vmin);
      for (double& x : v) x = vmin + std::round((x - vmin) * 20) / 20;
      const KGammaFit f = fit_kgamma(v, vmin);
      check_same_as_every_value(v, f.k_moment, f.chi_moment, vmin);
      for (double& x : v) x = vmin + 0.1 * double(rng.below(3));
      check_same_as_every_value(v, 5.586, 0.05, vmin);
      check_same_as_every_value(v, 5.586, 0.05, vmin + 0.05);
      std::fill(v.begin(), v.end(), 0.8);
      check_same_as_every_value(v, 5.586, 0.05, vmin);
    }
  }
  SECTION("a step: the distance is at an inner value, equal to its run's bound") {
    // m values below vmin (F = 0), the rest far above (F = 1): D = max(m/n, 1 - m/n) at i = m - 1 or m,
    // exactly the bound of a run around it, which a bound one value too tight or a slack of the wrong sign
    // misses.
    for (std::size_t n : {3, 4, 7, 64, 1000}) {
      for (std::size_t m : {std::size_t(2), n / 2, n - 1}) {
        std::vector<double> v(n);
        for (std::size_t i = 0; i < n; ++i) v[i] = i < m ? vmin - 0.01 * double(i + 1) : vmin + 100 + double(i);
        CHECK(check_same_as_every_value(v, 5.586, 0.05, vmin) > 0);
        CHECK(ks_distance_kgamma(v, 5.586, 0.05, vmin) == std::max(double(m) / double(n), 1.0 - double(m) / double(n)));
      }
    }
  }
  SECTION("a near tie: the distance inside a run whose bound it attains, a hair above the one found first") {
    // n = 65: the first midpoint is i = 32. F_i = 0 for i < 32 (below vmin), so D = 32/65 at i = 31; at
    // i = 32, F a few ulps above 1/65 makes 33/65 - F_32 just below it, and the run (0, 32) has bound 32/65:
    // pruning that is too aggressive by more than those ulps keeps the distance found first.
    const std::size_t n = 65;
    const double k = 5.586, nd = double(n);
    std::vector<double> v(n);
    for (std::size_t i = 0; i < 32; ++i) v[i] = -1.0 - double(i);
    double x = gsl_cdf_gamma_Pinv(1 / nd, k, 1.0);
    while (!(33 / nd - kgamma_cdf(x, k, 1.0, 0.0) < 32 / nd)) x = std::nextafter(x, 2 * x);
    REQUIRE(32 / nd - (33 / nd - kgamma_cdf(x, k, 1.0, 0.0)) < 1e-14);
    v[32] = x;
    for (std::size_t i = 33; i < n; ++i)
      v[i] = gsl_cdf_gamma_Pinv(1 / nd + double(i - 32) / 32 * (1 - 1.5 / nd), k, 1.0);
    std::reverse(v.begin(), v.end());  // any order
    CHECK(check_same_as_every_value(v, k, 1.0, 0.0) < n);
    CHECK(ks_distance_kgamma(v, k, 1.0, 0.0) == 32 / nd);
  }
  SECTION("n = 1, NaN, infinities, non-finite vmin, invalid parameters: as before") {
    check_same_as_every_value({0.9}, 5.586, 0.05, vmin);
    check_same_as_every_value({0.5}, 5.586, 0.05, vmin);
    auto v = kgamma_sample(rng, 1000, 5.586, 0.05, vmin);
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    for (double bad : {nan, inf, -inf}) {
      auto w = v;
      w[500] = bad;
      w[3] = bad;
      check_same_as_every_value(w, 5.586, 0.05, vmin);
    }
    for (double m : {nan, inf, -inf}) check_same_as_every_value(v, 5.586, 0.05, m);
    check_same_as_every_value(v, 5.586, 1e-310, vmin);  // (x - vmin) / chi overflows to inf
    for (double k : {0.0, -1.0, nan, inf}) CHECK(std::isnan(ks_distance_kgamma(v, k, 0.05, vmin)));
    CHECK(std::isnan(ks_distance_kgamma(v, 5.586, 0.0, vmin)));
    CHECK(std::isnan(ks_distance_kgamma({}, 5.586, 0.05, vmin)));
  }
  SECTION("large k, where GSL's distribution function is not monotone: as before") {
    for (double k : {2e3, 5e4, 5e5, 1e6, 3e6}) {
      auto v = kgamma_sample(rng, 3000, k, 1.0, 0.0);
      check_same_as_every_value(v, k, 1.0, 0.0);
      const KGammaFit f = fit_kgamma(v, 0.0);
      if (std::isfinite(f.k_mle)) check_same_as_every_value(v, f.k_mle, f.chi_mle, 0.0);
    }
    // Quantiles of Gamma(5e5) (Wilson-Hilferty, F(x_i) ~ (i + 1/2)/n): every term is ~1/(2n) except where
    // GSL's F jitters by far more (its series losing digits, x ~ 0.9986 k), and there an F that steps back
    // hides a term from its run's bound: pruning such k without the guards differs from the reference.
    const double k = 5e5;
    for (std::size_t n : {300, 2000, 20000}) {
      std::vector<double> v(n);
      for (std::size_t i = 0; i < n; ++i) {
        const double z = gsl_cdf_ugaussian_Pinv((double(i) + 0.5) / double(n)), c = 1 / (9 * k);
        v[i] = k * std::pow(1 - c + z * std::sqrt(c), 3);
      }
      check_same_as_every_value(v, k, 1.0, 0.0);
    }
  }
}
