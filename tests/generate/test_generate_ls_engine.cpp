// generate/ls engine: the event bookkeeping (calendar, cells, images, partner stealing, delayed updates)
// against a brute-force event-driven simulation, exact two-body cases, and invariants over long runs.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "generate/ls/collision_law.hpp"
#include "generate/ls/engine.hpp"
#include "generate/ls/initial_state.hpp"
#include "generate/ls/pair_prediction.hpp"
#include "util/rng.hpp"

using namespace granpack;
using namespace granpack::ls;

namespace {

using HeapEngine = Engine<BinaryHeapCalendar>;

// Non-overlapping random spheres of radius r in the unit box (random sequential addition, all images).
std::vector<Vec3> random_spheres(std::size_t n, double r, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Vec3> x;
  while (x.size() < n) {
    const Vec3 p(rng.uniform(), rng.uniform(), rng.uniform());
    bool ok = true;
    for (const auto& q : x) {
      Vec3 d = p - q;
      for (int k = 0; k < 3; ++k) d[k] -= std::nearbyint(d[k]);
      if (d.norm() < 2 * r * 1.001) ok = false;
    }
    if (ok) x.push_back(p);
  }
  return x;
}

// The reference: all particles at one common time, every pair and image examined before each step.
struct BruteForce {
  std::vector<Vec3> x, v;
  double r, g, t = 0;
  struct Hit {
    double time;
    std::size_t i, j;
  };
  Hit step() {
    Hit best{kNever, 0, 0};
    Vec3 best_image;
    for (std::size_t i = 0; i < x.size(); ++i)
      for (std::size_t j = i + 1; j < x.size(); ++j)
        for (int a = -1; a <= 1; ++a)
          for (int b = -1; b <= 1; ++b)
            for (int c = -1; c <= 1; ++c) {
              const Vec3 m(a, b, c);
              const Vec3 dx = x[i] - x[j] - m, dv = v[i] - v[j];
              const double tau = contact_time(dx.data(), dv.data(), 2 * r, 2 * g);
              if (tau < best.time) {
                best = {tau, i, j};
                best_image = m;
              }
            }
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += v[i] * best.time;
    r += g * best.time;
    t += best.time;
    const Vec3 dx = x[best.i] - x[best.j] - best_image;
    const Vec3 n = dx / dx.norm();
    const CollisionOutcome out = collision_outcome((v[best.i] - v[best.j]).dot(n), dx.norm(), 2 * r, g);
    v[best.i] += out.impulse * n;
    v[best.j] -= out.impulse * n;
    for (auto& p : x)
      for (int k = 0; k < 3; ++k) p[k] -= std::floor(p[k]);
    best.time = t;
    return best;
  }
};

void compare_with_brute_force(std::size_t n, double fraction, double g, int collisions, std::uint64_t seed,
                              bool lists = false) {
  const double r = std::cbrt(3 * fraction / (4 * M_PI * n));
  const double d_max = 2 * std::cbrt(3 * 0.7405 / (4 * M_PI * n));
  const std::vector<Vec3> x = random_spheres(n, r, seed);
  const InitialState s = random_initial_state(n, seed);
  HeapEngine engine(x, s.velocities, r, g, std::max(1, int(1 / d_max)));
  if (lists) REQUIRE(engine.use_neighbour_lists());
  engine.predict_all();
  BruteForce ref{x, s.velocities, r, g};
  std::vector<Vec3> before(n);
  for (int c = 0; c < collisions; ++c) {
    const BruteForce::Hit hit = ref.step();
    for (std::size_t i = 0; i < n; ++i) before[i] = engine.velocity(i);
    const std::uint64_t done = engine.counters().collisions;
    while (engine.counters().collisions == done) engine.run(1, kNever);
    // The same pair collided at the same time (to round-off amplified by a few collisions).
    std::vector<std::size_t> changed;
    for (std::size_t i = 0; i < n; ++i)
      if (engine.velocity(i) != before[i]) changed.push_back(i);
    REQUIRE(changed.size() == 2);
    REQUIRE(changed[0] == hit.i);
    REQUIRE(changed[1] == hit.j);
    REQUIRE(engine.now() == Approx(hit.time).epsilon(1e-9));
    for (std::size_t i = 0; i < n; ++i) REQUIRE((engine.velocity(i) - ref.v[i]).norm() < 1e-8 * (1 + ref.v[i].norm()));
  }
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 d = engine.position(i) - ref.x[i];
    for (int k = 0; k < 3; ++k) d[k] -= std::nearbyint(d[k]);
    REQUIRE(d.norm() < 1e-9);
  }
}

}  // namespace

TEST_CASE("test_generate_ls_engine head-on pairs, direct and through the boundary", "[generate][ls]") {
  for (double g : {0.0, 0.05}) {
    for (bool across : {false, true}) {
      // Gap 0.2 - 2r closing at 2 (+ 2G from the growth): contact at (0.4 - 2r) / (2 + 2G).
      const double r = 0.05;
      std::vector<Vec3> x = {{0.3, 0.5, 0.5}, {0.7, 0.5, 0.5}};
      std::vector<Vec3> v = {{1, 0, 0}, {-1, 0, 0}};
      if (across) {
        x = {{0.2, 0.5, 0.5}, {0.8, 0.5, 0.5}};
        v = {{-1, 0, 0}, {1, 0, 0}};
      }
      HeapEngine e(x, v, r, g, 3);
      e.predict_all();
      const double contact = (0.4 - 2 * r) / (2 + 2 * g);
      e.run(1000, contact * (1 - 1e-12));
      CHECK(e.counters().collisions == 0);
      e.run(1000, contact * (1 + 1e-9));
      REQUIRE(e.counters().collisions == 1);
      // separation after: 2 + 4G
      const double w = (e.velocity(across ? 1 : 0) - e.velocity(across ? 0 : 1))[0];
      CHECK(w == Approx(-(2 + 4 * g)));
      CHECK(e.momentum().norm() < 1e-15);
    }
  }
}

TEST_CASE("test_generate_ls_engine matches a brute-force simulation event by event", "[generate][ls]") {
  SECTION("N=30, 2 cells per side (every cell seen under two images)") { compare_with_brute_force(30, 0.3, 0.0, 200, 1); }
  SECTION("N=30, growing") { compare_with_brute_force(30, 0.2, 0.02, 200, 2); }
  SECTION("N=5, 1 cell per side, fast growth") { compare_with_brute_force(5, 0.1, 1.0, 100, 3); }
  SECTION("N=200, 5 cells per side, growing") { compare_with_brute_force(200, 0.35, 0.01, 300, 4); }
  SECTION("N=200, neighbour lists, growing") { compare_with_brute_force(200, 0.35, 0.01, 600, 5, true); }
  SECTION("N=100, neighbour lists, fixed") { compare_with_brute_force(100, 0.3, 0.0, 600, 6, true); }
  SECTION("N=60, neighbour lists, 3 cells per side, fast growth") { compare_with_brute_force(60, 0.2, 0.5, 400, 7, true); }
}

TEST_CASE("test_generate_ls_engine conserves what it must over long runs", "[generate][ls]") {
  const std::size_t n = 500;
  const double r = std::cbrt(3 * 0.3 / (4 * M_PI * n));  // random sequential addition jams near 0.38
  const std::vector<Vec3> x = random_spheres(n, r, 5);
  const InitialState s = random_initial_state(n, 5);
  const bool lists = GENERATE(false, true);
  CAPTURE(lists);
  auto start = [&](HeapEngine& e) {
    if (lists) REQUIRE(e.use_neighbour_lists());
    e.predict_all();
  };
  SECTION("fixed diameter: energy and momentum to round-off, no overlap") {
    HeapEngine e(x, s.velocities, r, 0.0, 5);
    start(e);
    const double e0 = e.mean_square_speed();
    for (int cycle = 0; cycle < 10; ++cycle) {
      e.run(20 * n, kNever);
      e.synchronize();
      e.predict_all();
    }
    CHECK(e.counters().collisions > 20000);
    CHECK(e.mean_square_speed() == Approx(e0).epsilon(1e-12));
    CHECK(e.momentum().norm() < 1e-12);
    CHECK(e.min_distance() >= 2 * r * (1 - 1e-14));
    CHECK(e.counters().recoveries == 0);
  }
  SECTION("growing: momentum to round-off, energy grows only through the kicks, all particles in the box") {
    const double g = 0.01;
    HeapEngine e(x, s.velocities, r, g, 5);
    start(e);
    for (int cycle = 0; cycle < 10; ++cycle) {
      const double k0 = 0.5 * n * e.mean_square_speed();
      const CycleReport rep = e.run(20 * n, kNever);
      // dK = 2G (u + 2G) per collision, summed; round-off ~1e-16 per collision relative to K.
      const double k1 = 0.5 * n * e.mean_square_speed();
      CHECK(k1 - k0 == Approx(2 * g * rep.approach + 4 * g * g * rep.collisions).epsilon(1e-9));
      e.synchronize();
      e.scale_velocities(1 / std::sqrt(e.mean_square_speed()));
      e.predict_all();
      CHECK(e.momentum().norm() < 1e-12);
      CHECK(e.min_distance() >= 2 * e.radius() * (1 - 1e-14));
    }
    std::size_t counted = 0;
    for (std::uint32_t c = 0; c < e.cells().cell_count(); ++c) counted += e.cells().count(c);
    CHECK(counted == n);
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 p = e.position(i);
      for (int k = 0; k < 3; ++k) REQUIRE((p[k] >= 0 && p[k] < 1));
      // each particle is in the cell its position says (up to a rounding error at a face)
      const auto& cl = e.cells();
      const double w = cl.width();
      const std::uint32_t cell = e.cell_of(i);
      const int cx = int(cell % cl.per_side()), cy = int((cell / cl.per_side()) % cl.per_side()),
                cz = int(cell / (cl.per_side() * cl.per_side()));
      const int c[3] = {cx, cy, cz};
      for (int k = 0; k < 3; ++k) {
        REQUIRE(p[k] >= c[k] * w - 1e-15);
        REQUIRE(p[k] <= (c[k] + 1) * w + 1e-15);
      }
    }
  }
}
