// Calendars measured against the two the program carries (generate/ls/event_calendar.hpp has the contract
// they keep) and not faster in the engine (docs/decisions-ls.md): kept for the benchmarks only, so that the
// comparison can be repeated on another machine. bench_generate_ls_calendar checks that each orders a recorded
// trace exactly as the binary heap does before it reports a time.
//  - QuaternaryHeapCalendar: the binary heap with four children per node: half the depth, and the four
//    children are adjacent in memory (64 bytes), so a sift-down costs fewer cache misses for more comparisons.
//  - TournamentCalendar: a complete binary tournament tree over the particles (DynamO's CBT): leaves are the
//    particles, each internal node holds the winner of its two children; an update replays the matches on the
//    leaf's path to the root. Always log2 N steps, but each is one branch-light comparison.
#pragma once
#include <cstdint>
#include <limits>

#include "generate/ls/event_calendar.hpp"
#include "util/huge_pages.hpp"

namespace granpack::ls {

class QuaternaryHeapCalendar {
 public:
  void reset(std::size_t n, double time) {
    heap_.resize(n);
    slot_.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      heap_[k] = {time, std::uint32_t(k)};
      slot_[k] = std::uint32_t(k);
    }
  }
  std::size_t size() const { return heap_.size(); }
  std::uint32_t top() const { return heap_[0].id; }
  double top_time() const { return heap_[0].time; }
  double time(std::uint32_t i) const { return heap_[slot_[i]].time; }
  void prefetch(std::uint32_t i) const { __builtin_prefetch(&slot_[i]); }

  void update(std::uint32_t i, double t) {
    std::size_t k = slot_[i];
    const double old = heap_[k].time;
    const CalendarEntry e{t, i};
    if (t < old) {
      while (k > 0) {
        const std::size_t parent = (k - 1) / 4;
        if (!earlier(e, heap_[parent])) break;
        place(k, heap_[parent]);
        k = parent;
      }
    } else {
      const std::size_t n = heap_.size();
      while (true) {
        const std::size_t first = 4 * k + 1;
        if (first >= n) break;
        std::size_t best = first;
        const std::size_t last = first + 4 < n ? first + 4 : n;
        for (std::size_t c = first + 1; c < last; ++c)
          if (earlier(heap_[c], heap_[best])) best = c;
        if (!earlier(heap_[best], e)) break;
        place(k, heap_[best]);
        k = best;
      }
    }
    place(k, e);
  }

 private:
  void place(std::size_t k, const CalendarEntry& e) {
    heap_[k] = e;
    slot_[e.id] = std::uint32_t(k);
  }
  HugePageVector<CalendarEntry> heap_;
  HugePageVector<std::uint32_t> slot_;
};

class TournamentCalendar {
 public:
  void reset(std::size_t n, double time) {
    leaves_ = 1;
    while (leaves_ < n) leaves_ *= 2;
    n_ = n;
    node_.assign(2 * leaves_, CalendarEntry{std::numeric_limits<double>::infinity(), std::uint32_t(-1)});
    for (std::size_t k = 0; k < n; ++k) node_[leaves_ + k] = {time, std::uint32_t(k)};
    for (std::size_t k = leaves_ - 1; k >= 1; --k) node_[k] = winner(node_[2 * k], node_[2 * k + 1]);
  }
  std::size_t size() const { return n_; }
  std::uint32_t top() const { return node_[1].id; }
  double top_time() const { return node_[1].time; }
  double time(std::uint32_t i) const { return node_[leaves_ + i].time; }
  void prefetch(std::uint32_t i) const { __builtin_prefetch(&node_[leaves_ + i]); }

  void update(std::uint32_t i, double t) {
    std::size_t k = leaves_ + i;
    node_[k].time = t;
    CalendarEntry w = node_[k];
    while (k > 1) {
      const CalendarEntry& other = node_[k ^ 1];
      if (earlier(other, w)) w = other;
      k >>= 1;
      node_[k] = w;
    }
  }

 private:
  static CalendarEntry winner(const CalendarEntry& a, const CalendarEntry& b) { return earlier(b, a) ? b : a; }
  std::size_t leaves_ = 1, n_ = 0;
  HugePageVector<CalendarEntry> node_;  // 1-based; node_[leaves_ + i] is particle i
};

}  // namespace granpack::ls
