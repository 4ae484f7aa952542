// The event calendars on the engine's real update pattern: a jamming run is recorded (every reset and
// update the engine makes, in two windows: the compression at 0.3 < phi < 0.5 and the caged regime once
// Z > 1e4), then the trace is replayed on each calendar, best of 5, so machine load hardly matters. A calendar
// whose sequence of tops differs from the binary heap's on the trace is an error (exit 1), not a row.
//   bench_generate_ls_calendar N G
// prints TSV rows: n, growth_rate, window, calendar, updates, ns_per_update.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "alternative_calendars.hpp"
#include "generate/ls/calendar_queue.hpp"
#include "generate/ls/engine_impl.hpp"
#include "generate/ls/protocol.hpp"

namespace {

struct Op {
  std::uint32_t id;  // UINT32_MAX: reset of `size` entries at time t
  std::uint32_t size;
  double t;
};

std::vector<Op>* g_trace = nullptr;  // where the recording calendar writes, when recording

class RecordingCalendar : public granpack::ls::BinaryHeapCalendar {
 public:
  void reset(std::size_t n, double time) {
    if (g_trace) g_trace->push_back({UINT32_MAX, std::uint32_t(n), time});
    BinaryHeapCalendar::reset(n, time);
  }
  void update(std::uint32_t i, double t) {
    if (g_trace) g_trace->push_back({i, 0, t});
    BinaryHeapCalendar::update(i, t);
  }
};

struct Stop {};

// Best time of 5 replays; `tops` gets a hash of the sequence of tops (the same for every calendar that keeps
// the contract).
template <class Calendar>
double replay(const std::vector<Op>& trace, std::size_t& updates, std::uint64_t& tops) {
  double best = 1e300;
  for (int round = 0; round < 5; ++round) {
    Calendar cal;
    std::uint64_t sink = 0;
    updates = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (const Op& op : trace) {
      if (op.id == UINT32_MAX) {
        cal.reset(op.size, op.t);
      } else {
        cal.update(op.id, op.t);
        sink = sink * 1000003u + cal.top();
        ++updates;
      }
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    tops = sink;
    best = std::min(best, s);
  }
  return best;
}

}  // namespace

template class granpack::ls::Engine<RecordingCalendar>;

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: bench_generate_ls_calendar N G\n");
    return 2;
  }
  granpack::LsParameters p;
  p.n = std::strtoull(argv[1], nullptr, 10);
  p.growth_rate = std::strtod(argv[2], nullptr);
  p.seed = 1;
  std::vector<Op> compression, caged;
  int compression_cycles = 0, caged_cycles = 0;
  try {
    granpack::ls::run_protocol<RecordingCalendar>(p, [&](const granpack::LsProgress& s) {
      // Decide what the next cycle records (the callback runs between cycles).
      g_trace = nullptr;
      if (s.reduced_pressure > 1e4) {
        if (caged_cycles++ == 2) throw Stop{};
        g_trace = &caged;
      } else if (s.packing_fraction > 0.3 && s.packing_fraction < 0.5 && compression_cycles < 2) {
        ++compression_cycles;
        g_trace = &compression;
      }
    });
  } catch (const Stop&) {
  }
  g_trace = nullptr;
  for (const auto& [name, trace] : {std::pair<const char*, const std::vector<Op>*>{"compression", &compression},
                                    {"caged", &caged}}) {
    if (trace->empty()) continue;
    std::size_t updates = 0;
    std::uint64_t heap_tops = 0, heap4_tops = 0, tour_tops = 0, queue_tops = 0;
    const double heap = replay<granpack::ls::BinaryHeapCalendar>(*trace, updates, heap_tops);
    const double heap4 = replay<granpack::ls::QuaternaryHeapCalendar>(*trace, updates, heap4_tops);
    const double tour = replay<granpack::ls::TournamentCalendar>(*trace, updates, tour_tops);
    const double queue = replay<granpack::ls::CalendarQueue>(*trace, updates, queue_tops);
    if (heap4_tops != heap_tops || tour_tops != heap_tops || queue_tops != heap_tops) {
      std::fprintf(stderr, "bench_generate_ls_calendar: a calendar ordered the %s trace unlike the binary heap\n", name);
      return 1;
    }
    for (const auto& [cal, s] : {std::pair<const char*, double>{"binary_heap", heap}, {"quaternary_heap", heap4},
                                 {"tournament", tour}, {"calendar_queue", queue}})
      std::printf("%zu\t%g\t%s\t%s\t%zu\t%.2f\n", p.n, p.growth_rate, name, cal, updates, 1e9 * s / double(updates));
  }
  return 0;
}
