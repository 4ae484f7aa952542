// granpack generate ls: the Lubachevsky-Stillinger protocol of the Skoge et al. (2006) code, which the paper's
// LS packings come from, on the event-driven engine of generate/ls/.
//
// Units (those of the reference code, so that the paper's rates 500 .. 1e-5 mean what they meant): box side 1,
// mass 1, every radius grows as r(t) = r0 + G t, velocities rescaled to <v^2> = 1 after every cycle of
// events_per_cycle * N events (counted as the reference counts them). Times are in the unit in which the rms
// speed is 1 at the start of each cycle. The dimensionless rate is Gamma = (dD/dt) / v_rms = 2G: the diameter
// grows by 2G box units per unit time while the rms speed is 1 (the absolute diameter does not enter, so Gamma
// does not depend on N).
//
// Protocol: random points (zero diameter) with Maxwell velocities of zero total momentum; grow; after each
// cycle compute the reduced pressure Z (ls/observers.hpp) and stop when Z > max_pressure (jammed), or stop the
// growth exactly when the packing fraction reaches target_fraction (arrested) and then, with equilibrate_time
// T > 0, run at fixed diameter for T and report the time-averaged Z. The packing is rescaled to d = 1 for
// storage; if round-off left any pair closer than the final diameter, the diameter is shrunk to the closest
// distance first (recorded as overlap_removed, at the 1e-15 level; more than 1e-9 is refused as a defect).
#pragma once
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>

#include "analyze/contacts.hpp"
#include "io/packing.hpp"

namespace granpack {

enum class LsCalendar { kBinaryHeap, kCalendarQueue };

struct LsParameters {
  std::size_t n = 0;
  std::uint64_t seed = 0;
  double growth_rate = 0;                  // G, radius per unit time in box units, > 0
  std::optional<double> target_fraction;   // arrest at this packing fraction, in (0, 0.74)
  double max_pressure = 1e12;              // jammed when the reduced pressure exceeds this
  double equilibrate_time = 0;             // fixed-diameter run after the arrest (needs target_fraction)
  std::uint64_t events_per_cycle = 20;     // events per particle between velocity rescalings
  std::optional<std::uint64_t> max_events; // stop (unjammed) after this many events
  // Implementation choice, not protocol: predict from neighbour lists instead of the 27 cells once the
  // reduced pressure exceeds this (jamming runs only; +inf: never). Same physics, different bookkeeping.
  double neighbour_lists_from_pressure = 10;
  // Implementation choice (ls/event_calendar.hpp): same event order, same bytes; the calendar queue is the
  // default because it is the faster (docs/decisions-ls.md).
  LsCalendar calendar = LsCalendar::kCalendarQueue;
};

// Checks the parameters, throwing UsageError with a one-line message.
void validate(const LsParameters& p);

struct LsStatistics {
  std::string stop_reason;        // jammed | target_fraction | event_limit | no_events
  double packing_fraction = 0;    // of the stored packing
  double reduced_pressure = 0;    // last cycle, or the equilibration average
  double equilibration_pressure = std::numeric_limits<double>::quiet_NaN();
  std::uint64_t collisions = 0, events = 0, transfers = 0, checks = 0, recoveries = 0, cycles = 0;
  std::uint64_t list_rebuilds = 0;  // neighbour-list exits (bookkeeping, not reference events)
  double simulated_time = 0;      // total, box units
  double equilibration_time = 0;  // of it, at fixed diameter
  double overlap_removed = 0;     // relative shrink of the diameter applied before storing
  double min_distance = 0;        // closest pair of the stored packing, d
  int cells_per_side = 0;
  std::size_t backbone_size = 0;
  double backbone_mean_contacts = 0;
  double mean_contacts = 0;       // over all grains, contacts with gap < 1e-8 d
};

struct LsProgress {
  double packing_fraction, reduced_pressure;
  std::uint64_t collisions, events;
  double simulated_time;
};

struct LsResult {
  Packing packing;
  LsStatistics stats;
};

// Runs the protocol; `on_cycle` (optional) is called after every cycle. Deterministic: same parameters, same
// result, bit for bit.
LsResult generate_ls(const LsParameters& p, const std::function<void(const LsProgress&)>& on_cycle = {});

}  // namespace granpack
