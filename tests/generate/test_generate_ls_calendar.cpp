// generate/ls calendars: both orderings agree with a sorted list under the engine's kind of updates
// (top replaced by a later time, arbitrary particles moved earlier or later, ties, infinities).
#include <catch2/catch.hpp>
#include <algorithm>
#include <limits>
#include <vector>

#include "generate/ls/event_calendar.hpp"
#include "util/rng.hpp"

using namespace granpack;
using namespace granpack::ls;

namespace {

template <class Calendar>
void check_against_sorted_list(std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  Calendar cal;
  cal.reset(n, 0.0);
  std::vector<double> t(n, 0.0);
  const double inf = std::numeric_limits<double>::infinity();
  for (int step = 0; step < 20000; ++step) {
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

TEST_CASE("test_generate_ls_calendar tournament tree orders like a sorted list", "[generate][ls]") {
  for (std::size_t n : {1, 2, 3, 7, 64, 100, 1000}) check_against_sorted_list<TournamentCalendar>(n, n);
}
