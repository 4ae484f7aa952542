// The future-event calendar of the LS engine: exactly one pending event per particle, keyed by the particle,
// so an update is "particle i's next event is now at time t" and the engine asks for the earliest particle.
// Order is by (time, particle index): ties are broken by index, so the event order (and the output bytes) never
// depends on anything but the state.
//
// Interchangeable implementations with the same interface (the engine is a template over them):
//  - BinaryHeapCalendar: an indexed binary min-heap of (time, id) pairs, as in the 2006 reference code. An
//    update sifts up or down from the particle's slot; replacing the top with a later time (the common case:
//    the event just processed is replaced by the particle's next one) sifts down.
//  - QuaternaryHeapCalendar: the same with four children per node: half the depth, and the four children
//    are adjacent in memory (64 bytes), so a sift-down costs fewer cache misses for more comparisons.
//  - TournamentCalendar: a complete binary tournament tree over the particles (DynamO's CBT): leaves are the
//    particles, each internal node holds the winner of its two children; an update replays the matches on the
//    leaf's path to the root. Always log2 N steps, but each is one branch-light comparison.
//  - CalendarQueue (calendar_queue.hpp): time buckets, O(1) per update.
// tests/generate/test_generate_ls_calendar.cpp checks all against a sorted list; bench_generate_ls_calendar
// times them on the engine's real update pattern; whole jams in make bench decided the default (generate/ls.hpp).
#pragma once
#include <cstdint>
#include <limits>
#include <vector>

#include "util/huge_pages.hpp"

namespace granpack::ls {

struct CalendarEntry {
  double time;
  std::uint32_t id;
};

inline bool earlier(const CalendarEntry& a, const CalendarEntry& b) {
  return a.time < b.time || (a.time == b.time && a.id < b.id);
}

class BinaryHeapCalendar {
 public:
  // n particles, every event at `time`.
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

  // Asks for the line an update of i reads first (its slot), so that it loads alongside the engine's own
  // reads of i.
  void prefetch(std::uint32_t i) const { __builtin_prefetch(&slot_[i]); }

  void update(std::uint32_t i, double t) {
    std::size_t k = slot_[i];
    // A sift-up's path is known from the slot alone: ask for the first ancestors at once, while the slot's own
    // entry loads (below the cached top levels each would be a miss, one after the other). Harmless for the
    // top entry (no ancestors) and for a sift-down.
    for (std::size_t a = k, level = 0; a > 0 && level < 6; ++level) {
      a = (a - 1) / 2;
      __builtin_prefetch(&heap_[a]);
    }
    const double old = heap_[k].time;
    const CalendarEntry e{t, i};
    if (t < old) {
      while (k > 0) {
        const std::size_t parent = (k - 1) / 2;
        if (!earlier(e, heap_[parent])) break;
        place(k, heap_[parent]);
        k = parent;
      }
    } else {
      const std::size_t n = heap_.size();
      while (true) {
        std::size_t child = 2 * k + 1;
        if (child >= n) break;
        // Ask for the four grandchildren (64 bytes, over at most two cache lines) while comparing the children:
        // below the cached top levels of a large heap each level is a miss, and this overlaps them.
        if (4 * k + 6 < n) {
          __builtin_prefetch(&heap_[4 * k + 3]);
          __builtin_prefetch(&heap_[4 * k + 6]);
        }
        if (child + 1 < n && earlier(heap_[child + 1], heap_[child])) ++child;
        if (!earlier(heap_[child], e)) break;
        place(k, heap_[child]);
        k = child;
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
