// generate ls, the whole protocol: jamming densities and contact networks against the reference code's
// figures (issue 3), exact arrest, determinism, and the stress cases near jamming.
#include <catch2/catch.hpp>
#include <cmath>

#include "generate/ls.hpp"
#include "util/error.hpp"

using namespace granpack;

namespace {

LsResult run(std::size_t n, double g, std::uint64_t seed = 1) {
  LsParameters p;
  p.n = n;
  p.seed = seed;
  p.growth_rate = g;
  return generate_ls(p);
}

// What every stored LS packing must satisfy, whatever happened on the way.
void check_sound(const LsResult& r, std::size_t n) {
  REQUIRE(r.packing.size() == n);
  REQUIRE(r.packing.box);
  const double L = *r.packing.box;
  for (const auto& x : r.packing.positions)
    for (int k = 0; k < 3; ++k) REQUIRE((x[k] >= 0 && x[k] < L));
  // No overlap before the storage shrink beyond round-off (the limit of the issue is 1e-9 d), none after.
  CHECK(r.stats.overlap_removed <= 1e-12);
  CHECK(r.stats.min_distance >= 1.0);
  CHECK(r.stats.packing_fraction == Approx(double(n) * M_PI / 6 / (L * L * L)).epsilon(1e-14));
}

}  // namespace

TEST_CASE("test_generate_ls_protocol jamming densities at N=1000 and the contact network", "[generate][ls]") {
  // Reference: the Skoge/Donev code on these machines, single seeds, +-0.004 (issue 3). The spread between
  // seeds here is ~0.0015 at G = 500 (4 seeds: 0.5655..0.5680), so +-0.004 is a >2-sigma band.
  const LsResult fast = run(1000, 500);
  const LsResult medium = run(1000, 0.5);
  const LsResult slow = run(1000, 0.0069);
  for (const LsResult* r : {&fast, &medium, &slow}) {
    check_sound(*r, 1000);
    CHECK(r->stats.stop_reason == "jammed");
    CHECK(r->stats.reduced_pressure > 1e12);
  }
  CHECK(fast.stats.packing_fraction == Approx(0.565).margin(0.004));
  CHECK(medium.stats.packing_fraction == Approx(0.571).margin(0.004));
  CHECK(slow.stats.packing_fraction == Approx(0.639).margin(0.004));
  // phi_J rises as G falls.
  CHECK(fast.stats.packing_fraction < medium.stats.packing_fraction);
  CHECK(medium.stats.packing_fraction < slow.stats.packing_fraction);
  // Rigid backbone: the reference gives 5.49 at G = 0.0069 (match within 0.2) and none at fast rates, where
  // p = 1e12 comes from the growth kicks of a few caged clusters, not from a contact network.
  CHECK(slow.stats.backbone_size > 500);
  CHECK(slow.stats.backbone_mean_contacts == Approx(5.49).margin(0.2));
  CHECK(fast.stats.backbone_size == 0);
  CHECK(medium.stats.backbone_size == 0);
}

TEST_CASE("test_generate_ls_protocol no rigid backbone at G >= 0.02", "[generate][ls]") {
  for (double g : {0.05, 0.02}) {
    const LsResult r = run(1000, g);
    check_sound(r, 1000);
    CHECK(r.stats.stop_reason == "jammed");
    CHECK(r.stats.backbone_size == 0);
  }
}

TEST_CASE("test_generate_ls_protocol arrest is exact and runs are reproducible", "[generate][ls]") {
  LsParameters p;
  p.n = 800;
  p.seed = 42;
  p.growth_rate = 0.01;
  p.target_fraction = 0.3;
  const LsResult a = generate_ls(p);
  const LsResult b = generate_ls(p);
  check_sound(a, 800);
  CHECK(a.stats.stop_reason == "target_fraction");
  // The growth stops at the target radius itself: only the storage rounding remains.
  CHECK(a.stats.packing_fraction == Approx(0.3).epsilon(1e-13));
  CHECK(a.stats.overlap_removed == 0);
  CHECK(a.stats.backbone_size == 0);
  REQUIRE(a.packing.positions == b.packing.positions);
  CHECK(a.stats.collisions == b.stats.collisions);
  CHECK(a.stats.reduced_pressure == b.stats.reduced_pressure);
  p.seed = 43;
  CHECK(generate_ls(p).packing.positions != a.packing.positions);
}

TEST_CASE("test_generate_ls_protocol every calendar gives the same run", "[generate][ls]") {
  // The calendars order events by (time, index) alike, so a jam is the same event by event: same positions
  // to the bit, same counts. N = 1500 at G = 0.05 jams through the neighbour-list phase; the calendar queue
  // retunes its buckets at every cycle on the way.
  LsParameters p;
  p.n = 1500;
  p.seed = 9;
  p.growth_rate = 0.05;
  p.calendar = LsCalendar::kBinaryHeap;
  const LsResult heap = generate_ls(p);
  REQUIRE(heap.stats.stop_reason == "jammed");
  p.calendar = LsCalendar::kCalendarQueue;
  const LsResult queue = generate_ls(p);
  CHECK(queue.stats.collisions == heap.stats.collisions);
  CHECK(queue.stats.events == heap.stats.events);
  CHECK(queue.packing.positions == heap.packing.positions);
}

TEST_CASE("test_generate_ls_protocol tiny systems jam cleanly at every rate", "[generate][ls]") {
  // N = 2..20 at G = 500 (kicks dominate) and 0.01: each reaches p > 1e12 with gaps ~1e-12 d, in a bounded
  // number of events, without overlap. N = 2 and N = 4 in the unit cell can only end as BCC and FCC.
  for (std::size_t n : {2, 3, 4, 5, 7, 8, 13, 20}) {
    for (double g : {500.0, 0.01}) {
      LsParameters p;
      p.n = n;
      p.seed = n;
      p.growth_rate = g;
      p.max_events = 2000000;
      const LsResult r = generate_ls(p);
      check_sound(r, n);
      CHECK(r.stats.stop_reason == "jammed");
      CHECK(r.stats.events < 200000);
      if (n == 2) CHECK(r.stats.packing_fraction == Approx(M_PI * std::sqrt(3.0) / 8).epsilon(1e-9));
      if (n == 4) CHECK(r.stats.packing_fraction == Approx(M_PI / std::sqrt(18.0)).epsilon(1e-9));
    }
  }
}

TEST_CASE("test_generate_ls_protocol slowest rate for a bounded time", "[generate][ls]") {
  for (std::size_t n : {2, 5, 20, 300}) {
    LsParameters p;
    p.n = n;
    p.seed = 7;
    p.growth_rate = 1e-5;
    p.max_events = 300000;
    const LsResult r = generate_ls(p);
    check_sound(r, n);
    CHECK(r.stats.events <= 300000 + n + 1);  // the limit is checked per event; the last re-prediction adds N
    if (r.stats.stop_reason != "jammed") CHECK(r.stats.stop_reason == "event_limit");
  }
}

TEST_CASE("test_generate_ls_protocol rejects bad parameters", "[generate][ls]") {
  LsParameters p;
  p.n = 100;
  p.seed = 1;
  p.growth_rate = 0.1;
  auto bad = [&](auto change) {
    LsParameters q = p;
    change(q);
    CHECK_THROWS_AS(validate(q), UsageError);
  };
  bad([](LsParameters& q) { q.n = 1; });
  bad([](LsParameters& q) { q.growth_rate = 0; });
  bad([](LsParameters& q) { q.growth_rate = -1; });
  bad([](LsParameters& q) { q.target_fraction = 0.0; });
  bad([](LsParameters& q) { q.target_fraction = 0.74; });
  bad([](LsParameters& q) { q.equilibrate_time = 1; });
  bad([](LsParameters& q) { q.max_pressure = 0.5; });
  CHECK_NOTHROW(validate(p));
}
