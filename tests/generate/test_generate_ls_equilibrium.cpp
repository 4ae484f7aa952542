// generate ls at fixed diameter: the equation of state of the hard-sphere fluid (Carnahan-Starling).
#include <catch2/catch.hpp>
#include <cmath>

#include "generate/ls.hpp"

using namespace granpack;

namespace {

double carnahan_starling(double phi) {
  return (1 + phi + phi * phi - phi * phi * phi) / ((1 - phi) * (1 - phi) * (1 - phi));
}

// Kolafa, Labik & Malijevsky (2004), fitted to precise simulations: CS plus a small correction.
double kolafa(double phi) {
  return (1 + phi + phi * phi - 2.0 / 3.0 * phi * phi * phi * (1 + phi)) / ((1 - phi) * (1 - phi) * (1 - phi));
}

double equilibrium_pressure(double phi, std::uint64_t seed, double time) {
  LsParameters p;
  p.n = 2000;
  p.seed = seed;
  p.growth_rate = 0.01;
  p.target_fraction = phi;
  p.equilibrate_time = time;
  const LsResult r = generate_ls(p);
  REQUIRE(r.stats.stop_reason == "target_fraction");
  REQUIRE(r.stats.equilibration_time == Approx(time));
  REQUIRE(r.stats.packing_fraction == Approx(phi).epsilon(1e-12));
  return r.stats.reduced_pressure;
}

}  // namespace

TEST_CASE("test_generate_ls_equilibrium pressure follows Carnahan-Starling", "[generate][ls]") {
  // N = 2000, grown at G = 0.01 to phi, then T = 3 at fixed diameter (~1e5-1e6 collisions). Measured here over
  // 5 seeds, the deviation from CS is +0.04, +0.28, +0.24, +0.19 % at phi = 0.2, 0.3, 0.4, 0.45 with a
  // single-run scatter of 0.17-0.19 % (the few-tenths excess is CS's own error: see the slow case below);
  // 1.5 % is thus > 6 standard deviations from anything but a real error of the virial or the dynamics.
  for (double phi : {0.2, 0.3, 0.4, 0.45}) {
    const double z = equilibrium_pressure(phi, 1, 3.0);
    CAPTURE(phi, z, carnahan_starling(phi));
    CHECK(z == Approx(carnahan_starling(phi)).epsilon(0.015));
  }
}

TEST_CASE("test_generate_ls_equilibrium Carnahan-Starling over seeds, with the error measured", "[generate][ls][slow]") {
  // The same over 8 seeds and a longer window: the mean must lie within 1.5 % of CS, and the standard error
  // of that mean (measured, not assumed) must be small enough for the statement to mean something. At that
  // precision the mean resolves CS's own error (it underestimates by 0.13, 0.26, 0.29, 0.28 %): it agrees with
  // the more accurate Kolafa-Labik-Malijevsky equation of state within 4 standard errors (measured here:
  // +0.14, +0.27, +0.28 % above CS at 0.2, 0.3, 0.4, standard errors 0.03-0.05 %).
  for (double phi : {0.2, 0.3, 0.4, 0.45}) {
    double sum = 0, sum2 = 0, sum_klm = 0;
    const int seeds = 8;
    for (int s = 1; s <= seeds; ++s) {
      const double z = equilibrium_pressure(phi, std::uint64_t(100 + s), 6.0);
      const double dev = z / carnahan_starling(phi) - 1;
      sum += dev;
      sum2 += dev * dev;
      sum_klm += z / kolafa(phi) - 1;
    }
    const double mean = sum / seeds;
    const double sd = std::sqrt((sum2 - seeds * mean * mean) / (seeds - 1));
    const double stderr_mean = sd / std::sqrt(double(seeds));
    CAPTURE(phi, mean, stderr_mean, sum_klm / seeds);
    CHECK(std::abs(mean) < 0.015);
    CHECK(stderr_mean < 0.003);
    CHECK(std::abs(sum_klm / seeds) < 4 * stderr_mean + 2e-4);  // + the fit's own ~0.02 % precision
  }
}
