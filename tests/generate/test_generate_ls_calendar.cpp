// generate/ls calendars: both orderings agree with a sorted list under the engine's kind of updates
// (top replaced by a later time, arbitrary particles moved earlier or later, ties, infinities).
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "generate/ls/calendar_queue.hpp"
#include "generate/ls/event_calendar.hpp"
#include "util/rng.hpp"

using namespace granpack;
using namespace granpack::ls;

namespace {

// reset_every > 0: the engine's cycles (everyone back at the present time, as after a synchronisation);
// spread > 1: some events far ahead (a heavy tail, so that the calendar queue's overflow and its jumps over
// empty buckets are exercised).
template <class Calendar>
void check_against_sorted_list(std::size_t n, std::uint64_t seed, int reset_every = 0, double spread = 1) {
  Rng rng(seed);
  Calendar cal;
  cal.reset(n, 0.0);
  std::vector<double> t(n, 0.0);
  const double inf = std::numeric_limits<double>::infinity();
  for (int step = 0; step < 20000; ++step) {
    if (reset_every > 0 && step > 0 && step % reset_every == 0) {
      const double now = cal.top_time() < inf ? cal.top_time() : 0.0;
      cal.reset(n, now);
      std::fill(t.begin(), t.end(), now);
    }
    // The reference: the smallest (time, id).
    std::uint32_t best = 0;
    for (std::uint32_t i = 1; i < n; ++i)
      if (t[i] < t[best] || (t[i] == t[best] && i < best)) best = i;
    REQUIRE(cal.top() == best);
    REQUIRE(cal.top_time() == t[best]);
    const double now = t[best];
    const int kind = int(rng.below(4));
    std::uint32_t i = kind == 0 ? std::uint32_t(rng.below(n)) : best;
    double next;
    if (kind == 1) next = now + double(rng.below(3));  // ties on purpose
    else if (kind == 2) next = now + rng.uniform();
    else if (kind == 3) next = rng.below(50) == 0 ? inf : now + 2 * rng.uniform();
    else next = now + rng.uniform() * 0.5;
    if (spread > 1 && next < inf && rng.below(10) == 0) next = now + std::pow(spread, rng.uniform());
    t[i] = next;
    cal.update(i, next);
    REQUIRE(cal.time(i) == next);
    // Full order: drain a copy and compare with the sorted reference.
    if (step % 2000 == 0) {
      Calendar copy = cal;
      std::vector<std::pair<double, std::uint32_t>> sorted;
      for (std::uint32_t k = 0; k < n; ++k) sorted.push_back({t[k], k});
      std::sort(sorted.begin(), sorted.end());
      for (const auto& e : sorted) {
        if (e.first == inf) break;  // drained entries are parked at inf, behind every finite one
        REQUIRE(copy.top() == e.second);
        REQUIRE(copy.top_time() == e.first);
        copy.update(copy.top(), inf);
      }
    }
  }
}

}  // namespace

TEST_CASE("test_generate_ls_calendar binary heap orders like a sorted list", "[generate][ls]") {
  for (std::size_t n : {1, 2, 3, 7, 64, 100, 1000}) check_against_sorted_list<BinaryHeapCalendar>(n, n);
}

TEST_CASE("test_generate_ls_calendar calendar queue orders like a sorted list", "[generate][ls]") {
  // n = 1000 is tuned after its first 1000 processed events, so both the untuned and the bucketed regime run;
  // resets retune from the measured rate; the heavy tail (up to 1e6 times the typical step) fills the overflow.
  for (std::size_t n : {1, 2, 3, 7, 64, 100, 1000}) check_against_sorted_list<CalendarQueue>(n, n);
  for (std::size_t n : {2, 64, 1000}) check_against_sorted_list<CalendarQueue>(n, 100 + n, 2500, 1e6);
  for (std::size_t n : {7, 500}) check_against_sorted_list<CalendarQueue>(n, 200 + n, 0, 1e12);
}

TEST_CASE("test_generate_ls_calendar calendar queue tunes its buckets", "[generate][ls]") {
  // Each particle rescheduled U(0, 4) ahead: a steady 1000 events per unit time (1e-3 apart). Tuned after 3n
  // processed events, the first n of them the ties at t = 0: width 2 x span / 3n, ~1.3e-3 (the aim, two
  // events' worth, times 2/3); then most entries wait in buckets, not in the heap.
  const std::size_t n = 2000;
  Rng rng(5);
  CalendarQueue cal;
  cal.reset(n, 0.0);
  CHECK(cal.bucket_width() == 0.0);
  for (int step = 0; step < 5 * int(n); ++step) {
    const double now = cal.top_time();
    cal.update(cal.top(), now + 2.0 * double(n) * 1e-3 * rng.uniform());
  }
  CHECK(cal.bucket_width() > 0.5e-3);
  CHECK(cal.bucket_width() < 4e-3);
  CHECK(cal.waiting() > n / 2);
}
