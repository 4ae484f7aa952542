// The future-event calendar of the LS engine: exactly one pending event per particle, keyed by the particle,
// so an update is "particle i's next event is now at time t" and the engine asks for the earliest particle.
//
// The contract every calendar keeps (Engine<Calendar> relies on nothing else):
//   void reset(std::size_t n, double time)   particles 0 .. n-1, every one's event at `time`.
//   std::uint32_t top() const                the particle with the smallest (time, index): ties go to the
//                                            lower index, so the event order depends on the state alone.
//   double top_time() const                  that particle's time.
//   double time(std::uint32_t i) const       particle i's time.
//   void update(std::uint32_t i, double t)   particle i's event is now at t: earlier or later, ties and +inf
//                                            (no event) allowed.
//   void prefetch(std::uint32_t i) const     a hint that update(i) comes soon; changes nothing.
//   std::size_t size() const                 n.
// A calendar may watch the updates to tune itself (CalendarQueue does), never to change the order: two
// calendars that keep the contract give the same run to the bit. The program carries two: BinaryHeapCalendar
// below, the plain reference, and CalendarQueue (calendar_queue.hpp), the default;
// tests/generate/test_generate_ls_calendar.cpp holds both to a sorted list, and other candidates live with the
// benchmarks (tests/bench/alternative_calendars.hpp).
#pragma once
#include <cstddef>
#include <cstdint>

#include "util/huge_pages.hpp"

namespace granpack::ls {

struct CalendarEntry {
  double time;
  std::uint32_t id;
};

inline bool earlier(const CalendarEntry& a, const CalendarEntry& b) {
  return a.time < b.time || (a.time == b.time && a.id < b.id);
}

// An indexed binary min-heap of (time, id) pairs, as in the 2006 reference code. An update sifts up or down
// from the particle's slot; replacing the top with a later time (the common case: the event just processed is
// replaced by the particle's next one) sifts down.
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

}  // namespace granpack::ls
