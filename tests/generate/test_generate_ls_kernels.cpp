// generate/ls kernels: the contact-time root and the collision law, each against its defining property.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "generate/ls/collision_law.hpp"
#include "generate/ls/candidate_screen.hpp"
#include "generate/ls/engine_impl.hpp"
#include "generate/ls/pair_prediction.hpp"
#include "util/rng.hpp"

using namespace granpack;
using namespace granpack::ls;

namespace {

// f(tau) = |x + v tau|^2 - (sigma + rate tau)^2, evaluated directly.
double gap_function(const double x[3], const double v[3], double sigma, double rate, double tau) {
  double s = 0;
  for (int k = 0; k < 3; ++k) s += (x[k] + v[k] * tau) * (x[k] + v[k] * tau);
  return s - (sigma + rate * tau) * (sigma + rate * tau);
}

}  // namespace

TEST_CASE("test_generate_ls_kernels contact time is the first closing root", "[generate][ls]") {
  Rng rng(7);
  int collisions = 0, misses = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    double x[3], v[3];
    for (int k = 0; k < 3; ++k) {
      x[k] = 2.0 * rng.uniform() - 1.0;
      v[k] = rng.normal();
    }
    const double distance = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    const double sigma = distance * rng.uniform();         // apart at tau = 0
    const double rate = trial % 3 == 0 ? 0.0 : 2.0 * rng.uniform();  // from fixed to fast growth
    const double tau = contact_time(x, v, sigma, rate);
    if (tau == kNever) {
      // No root: f stays positive on a long grid (closest approach outside, or opening for ever).
      ++misses;
      for (double s = 0.01; s < 100; s *= 1.05) REQUIRE(gap_function(x, v, sigma, rate, s) > 0);
      continue;
    }
    ++collisions;
    REQUIRE(tau >= 0);
    // f(tau) = 0 to round-off relative to the terms of f (|x|^2 scale), and f > 0 before: the first root.
    const double scale = distance * distance + (sigma + rate * tau) * (sigma + rate * tau);
    CHECK(std::abs(gap_function(x, v, sigma, rate, tau)) < 1e-12 * scale);
    for (int k = 1; k < 64; ++k) REQUIRE(gap_function(x, v, sigma, rate, tau * k / 64.0) > -1e-12 * scale);
    // closing at contact: d/dtau f < 0
    double slope = 0;
    for (int q = 0; q < 3; ++q) slope += 2 * (x[q] + v[q] * tau) * v[q];
    slope -= 2 * rate * (sigma + rate * tau);
    CHECK(slope <= 1e-9 * std::sqrt(scale));
  }
  CHECK(collisions > 5000);
  CHECK(misses > 1000);
}

TEST_CASE("test_generate_ls_kernels contact time keeps its digits at jamming gaps", "[generate][ls]") {
  // Head-on pair at gap h = 1e-13 sigma closing at speed 1: tau = h / (1 + rate) exactly, to ~1e-3 relative
  // (c = |x|^2 - sigma^2 carries the gap with an absolute error of a few ulp of sigma^2).
  const double sigma = 0.05;
  for (double rate : {0.0, 1e-5, 0.02, 1000.0}) {
    const double h = 1e-13 * sigma;
    const double x[3] = {sigma + h, 0, 0};
    const double v[3] = {-1.0, 0, 0};
    const double tau = contact_time(x, v, sigma, rate);
    CHECK(tau == Approx(h / (1.0 + rate)).epsilon(2e-3));
  }
  // Inside contact by round-off and closing: collide now. Inside and opening: never.
  const double x[3] = {0.05 * (1 - 1e-16), 0, 0};
  const double in[3] = {-1, 0, 0}, out[3] = {1, 0, 0};
  CHECK(contact_time(x, in, 0.05, 0.0) == 0.0);
  CHECK(contact_time(x, out, 0.05, 0.0) == kNever);
  // Opening slower than the contact grows: caught up later (the a < 0 branch).
  const double far[3] = {1.0, 0, 0}, slow[3] = {0.1, 0, 0};
  CHECK(contact_time(far, slow, 0.5, 1.0) == Approx(0.5 / 0.9));
}

TEST_CASE("test_generate_ls_kernels collision law invariants", "[generate][ls]") {
  Rng rng(3);
  for (int trial = 0; trial < 10000; ++trial) {
    const double g = trial % 4 == 0 ? 0.0 : std::pow(10.0, -5 + 8 * rng.uniform());  // 1e-5 .. 1e3
    double n[3], vi[3], vj[3];
    double norm = 0;
    for (int k = 0; k < 3; ++k) {
      n[k] = rng.normal();
      norm += n[k] * n[k];
      vi[k] = rng.normal() * (1 + g);
      vj[k] = rng.normal() * (1 + g);
    }
    for (auto& c : n) c /= std::sqrt(norm);
    double w = 0;
    for (int k = 0; k < 3; ++k) w += (vi[k] - vj[k]) * n[k];
    const double sigma = 0.05, distance = sigma;
    if (w >= 2 * g) continue;  // not a collision (opening faster than the contact grows)
    const CollisionOutcome out = collision_outcome(w, distance, sigma, g);
    REQUIRE_FALSE(out.recovered);
    double wi[3], wj[3];
    for (int k = 0; k < 3; ++k) {
      wi[k] = vi[k] + out.impulse * n[k];
      wj[k] = vj[k] - out.impulse * n[k];
    }
    const double scale = 1 + std::abs(w) + g;
    double w_after = 0, p0 = 0, p1 = 0, e0 = 0, e1 = 0;
    for (int k = 0; k < 3; ++k) {
      w_after += (wi[k] - wj[k]) * n[k];
      REQUIRE(std::abs((vi[k] + vj[k]) - (wi[k] + wj[k])) < 1e-14 * scale);  // momentum
      p0 += vi[k] * vi[k] + vj[k] * vj[k];
      p1 += wi[k] * wi[k] + wj[k] * wj[k];
      // tangential parts unchanged
      const double ti = vi[k] - (vi[0] * n[0] + vi[1] * n[1] + vi[2] * n[2]) * n[k];
      const double ti_after = wi[k] - (wi[0] * n[0] + wi[1] * n[1] + wi[2] * n[2]) * n[k];
      REQUIRE(std::abs(ti - ti_after) < 1e-13 * scale);
    }
    e0 = 0.5 * p0;
    e1 = 0.5 * p1;
    // separation after = approach before + 4G; energy changes only through the kick: 2G (u + 2G).
    REQUIRE(w_after == Approx(-w + 4 * g).epsilon(1e-12).margin(1e-13 * scale));
    REQUIRE(e1 - e0 == Approx(2 * g * (-w + 2 * g)).margin(1e-12 * scale * scale));
    REQUIRE(out.virial == Approx(-w));
  }
}

TEST_CASE("test_generate_ls_kernels collision law guard always opens the pair", "[generate][ls]") {
  // A pair found inside contact (distance < sigma) separating at almost exactly the growth rate: the plain law
  // would leave it closing in the growth-adjusted sense; the guard must make it open.
  const double g = 0.3, sigma = 1.0;
  for (double eps : {1e-16, 1e-15, 1e-13}) {
    const double distance = sigma * (1 - eps);
    const double opening = 2 * g * sigma / distance;
    for (double w : {opening * (1 - 1e-16), 2 * g, 2 * g * (1 - eps), opening}) {
      const CollisionOutcome out = collision_outcome(w, distance, sigma, g);
      const double w_after = w + 2 * out.impulse;
      CHECK(w_after >= opening);  // gap opens (or holds) after
    }
  }
  // At G = 0 a separating pair is left alone, an approaching one reflects.
  CHECK(collision_outcome(0.1, 1.0, 1.0, 0.0).impulse == 0.0);
  CHECK(collision_outcome(-0.1, 1.0, 1.0, 0.0).impulse == Approx(0.1));
}

TEST_CASE("test_generate_ls_kernels the branch-free screen rejects only pairs the exact test rejects",
          "[generate][ls]") {
  // Near-contact pairs as at jamming, partners' own events and the best time so far both spread around the
  // contact times: a screened-out pair must come out kNever from sooner_contact whatever `best` is.
  Rng rng(11);
  const double sigma = 0.05, rate = 0.01, t0 = 0.3;
  int screened = 0, kept = 0, kept_and_sooner = 0, wrong = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    Body bi{}, bj{};
    double r[3];
    double len = 0;
    for (int k = 0; k < 3; ++k) {
      r[k] = rng.normal();
      len += r[k] * r[k];
      bi.v[k] = rng.normal();
      bj.v[k] = rng.normal();
    }
    const double scale = sigma * (1.0 + std::pow(10.0, -12.0 * rng.uniform())) / std::sqrt(len);
    for (double& c : r) c *= scale;
    bj.event_time = t0 + 1e-3 * rng.uniform() * (trial % 7 == 0 ? 1e9 : 1.0);
    const double best = trial % 3 == 0 ? kNever : t0 + 1e-3 * rng.uniform();
    const bool out = screened_out(r, bi, bj, sigma, rate, t0);
    const double t = sooner_contact(r, bi, bj, sigma, rate, t0, best);
    if (out) {
      ++screened;
      wrong += t != kNever;
    } else {
      ++kept;
      kept_and_sooner += t < kNever;
    }
  }
  CHECK(wrong == 0);
  // Both branches are exercised: the screen rejects many pairs, and many it keeps do collide sooner.
  CHECK(screened > 50000);
  CHECK(kept_and_sooner > 10000);
}

namespace {

// A random prediction's neighbourhood for the screen comparisons: particle bi, and `count` partners with the
// edge cases of each test: differences of exactly +-1/2 (the nearest image's ties), partners' events at
// infinity, resting partners, near-contact pairs, partners' events right at the screen's bound.
struct ScreenScene {
  Body bi{};
  double xi[3];
  std::vector<Body> body = std::vector<Body>(64);
  std::uint32_t count = 0;
};

ScreenScene random_screen_scene(Rng& rng, double sigma, double rate, double t0) {
  ScreenScene sc;
  Body& bi = sc.bi;
  for (int k = 0; k < 3; ++k) {
    bi.x[k] = rng.uniform();
    bi.v[k] = rng.normal();
  }
  bi.t = t0;
  bi.position_at(t0, sc.xi);
  const double* xi = sc.xi;
  sc.count = std::uint32_t(rng.uniform() * 40);  // lengths of every residue mod 4, and 0
  for (std::uint32_t s = 0; s < sc.count; ++s) {
    Body& bj = sc.body[s];
    const int kind = int(rng.uniform() * 5);
    double n[3], len = 0;  // a random direction: near-contact partners sit just outside sigma along it
    for (double& e : n) {
      e = rng.normal();
      len += e * e;
    }
    const double gap = sigma * (1.0 + 1e-9 * rng.uniform()) / std::sqrt(len);
    for (int k = 0; k < 3; ++k) {
      const double near = xi[k] + gap * n[k];
      bj.x[k] = kind == 0 ? rng.uniform() : (kind == 1 ? xi[k] + 0.5 : near - std::floor(near));
      bj.v[k] = kind == 2 ? 0.0 : rng.normal();
    }
    bj.t = t0 - 1e-3 * rng.uniform();
    bj.event_time = kind == 3 ? kNever : t0 + 1e-3 * rng.uniform();
    if (kind == 4) {  // the partner's event right at the screen's bound c = -2 b (event - t0)
      double xj[3], r[3], b = -sigma * rate, c = -sigma * sigma;
      bj.position_at(t0, xj);
      for (int k = 0; k < 3; ++k) {
        r[k] = nearest_image(xi[k] - xj[k]);
        b += r[k] * (bi.v[k] - bj.v[k]);
        c += r[k] * r[k];
      }
      if (b < 0 && c > 0) bj.event_time = t0 + c / (-2.0 * b) * (1.0 + 1e-12 * (rng.uniform() - 0.5));
    }
  }
  return sc;
}

}  // namespace

TEST_CASE("test_generate_ls_kernels the two- and four-lane cell screens keep exactly the scalar screen's candidates",
          "[generate][ls]") {
  // The cell screen sees each partner through a given image; random images, and for the near-contact
  // partners the image that brings them next to i (so that both outcomes of the screen are common).
  const bool four = four_lane_screen_available();
  if (!four) WARN("this processor has no AVX: only the two-lane cell screen is compared");
  Rng rng(17);
  std::vector<CellCandidate> cand(64);
  std::vector<std::uint32_t> a(64 + 3), b(64), c(64);
  const double sigma = 0.08, rate = 0.004, t0 = 0.25;
  long survivors = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const ScreenScene sc = random_screen_scene(rng, sigma, rate, t0);
    for (std::uint32_t s = 0; s < sc.count; ++s) {
      double xj[3];
      sc.body[s].position_at(t0, xj);
      int m[3];
      for (int k = 0; k < 3; ++k) m[k] = image_shift(sc.xi[k] - xj[k]);
      const std::uint8_t near = image_code(m[0], m[1], m[2]);
      cand[s] = {s, rng.uniform() < 0.5 ? near : std::uint8_t(rng.uniform() * 27)};
    }
    const std::uint32_t nb = screen_cells_scalar(sc.body.data(), cand.data(), 0, sc.count, sc.xi, sc.bi, sigma, rate,
                                                 t0, b.data(), 0);
    const std::uint32_t nc = screen_cells(sc.body.data(), cand.data(), sc.count, sc.xi, sc.bi, sigma, rate, t0,
                                          c.data(), false);
    REQUIRE(nc == nb);
    for (std::uint32_t k = 0; k < nc; ++k) REQUIRE(c[k] == b[k]);
    if (four) {
      const std::uint32_t na = screen_cells(sc.body.data(), cand.data(), sc.count, sc.xi, sc.bi, sigma, rate, t0,
                                            a.data(), true);
      REQUIRE(na == nb);
      for (std::uint32_t k = 0; k < na; ++k) REQUIRE(a[k] == b[k]);
    }
    survivors += nb;
  }
  CHECK(survivors > 10000);
}

TEST_CASE("test_generate_ls_kernels the two- and four-lane list screens keep exactly the scalar screen's candidates",
          "[generate][ls]") {
  Rng rng(13);
  std::vector<std::uint32_t> list(64), a(64 + 3), b(64), c(64 + 3);
  const double sigma = 0.08, rate = 0.004, t0 = 0.25;
  const bool four = four_lane_screen_available();
  if (!four) WARN("this processor has no AVX: only the two-lane list screen is compared");
  long survivors = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    // A random permutation as the list, so that the list order (not the storage order) is what is kept.
    const ScreenScene sc = random_screen_scene(rng, sigma, rate, t0);
    for (std::uint32_t s = 0; s < sc.count; ++s) list[s] = s;
    for (std::uint32_t s = sc.count; s > 1; --s) std::swap(list[s - 1], list[std::uint32_t(rng.uniform() * s)]);
    const std::uint32_t na = screen_list(sc.body.data(), list.data(), sc.count, sc.xi, sc.bi, sigma, rate, t0,
                                         a.data(), false);
    const std::uint32_t nb = screen_list_scalar(sc.body.data(), list.data(), 0, sc.count, sc.xi, sc.bi, sigma, rate,
                                                t0, b.data(), 0);
    REQUIRE(na == nb);
    for (std::uint32_t k = 0; k < na; ++k) REQUIRE(a[k] == b[k]);
    if (four) {
      const std::uint32_t nc = screen_list(sc.body.data(), list.data(), sc.count, sc.xi, sc.bi, sigma, rate, t0,
                                           c.data(), true);
      REQUIRE(nc == nb);
      for (std::uint32_t k = 0; k < nc; ++k) REQUIRE(c[k] == b[k]);
    }
    survivors += na;
  }
  CHECK(survivors > 10000);  // the screen keeps some: the comparison is not between two empty lists
}
