#include "generate/ls.hpp"

#include <cmath>

#include "generate/ls/calendar_queue.hpp"
#include "generate/ls/protocol.hpp"
#include "util/error.hpp"

namespace granpack {

void validate(const LsParameters& p) {
  if (p.n < 2) throw UsageError("--n must be at least 2");
  if (p.n > 50000000) throw UsageError("--n must be at most 5e7");
  if (!(p.growth_rate > 0) || !std::isfinite(p.growth_rate)) throw UsageError("--growth-rate must be positive");
  if (p.target_fraction && !(*p.target_fraction > 0 && *p.target_fraction < 0.74))
    throw UsageError("--target-fraction must lie in (0, 0.74)");
  if (!(p.max_pressure > 1)) throw UsageError("--max-pressure must be greater than 1");
  if (!(p.equilibrate_time >= 0) || !std::isfinite(p.equilibrate_time))
    throw UsageError("--equilibrate-time must be non-negative");
  if (p.equilibrate_time > 0 && !p.target_fraction)
    throw UsageError("--equilibrate-time needs --target-fraction (a jammed packing cannot be equilibrated)");
  if (p.events_per_cycle < 1) throw UsageError("--events-per-cycle must be at least 1");
  if (p.max_events && *p.max_events < 1) throw UsageError("--max-events must be at least 1");
}

LsResult generate_ls(const LsParameters& p, const std::function<void(const LsProgress&)>& on_cycle) {
  validate(p);
  if (p.calendar == LsCalendar::kCalendarQueue) return ls::run_protocol<ls::CalendarQueue>(p, on_cycle);
  return ls::run_protocol<ls::BinaryHeapCalendar>(p, on_cycle);
}

}  // namespace granpack
