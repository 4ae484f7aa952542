// The LS protocol on the engine (generate/ls.hpp says what it does and why), in four steps: grow (cycles of
// growth and velocity rescaling until jammed, arrested, out of events or of motion), equilibrate (after an
// arrest, at fixed diameter), then rescale and describe (ls/stored_packing.hpp). A template over the event
// calendar, instantiated by generate/ls.cpp for its calendars and by benchmarks for their own.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <vector>

#include "generate/ls.hpp"
#include "generate/ls/engine.hpp"
#include "generate/ls/initial_state.hpp"
#include "generate/ls/observers.hpp"
#include "generate/ls/pair_prediction.hpp"
#include "generate/ls/stored_packing.hpp"

namespace granpack::ls {

constexpr double kDensestPacking = 0.74048048969306104;  // pi / sqrt(18): no packing of equal spheres is denser

inline double radius_at(double fraction, std::size_t n) { return std::cbrt(3.0 * fraction / (4.0 * M_PI * double(n))); }

inline double fraction_at(double radius, std::size_t n) { return double(n) * (4.0 * M_PI / 3.0) * radius * radius * radius; }

// Cells at least one largest diameter wide, as the reference code sizes them (from its maxpf).
inline int cells_per_side(double max_fraction, std::size_t n) {
  const double d = 2.0 * radius_at(max_fraction, n);
  return std::max(1, int(1.0 / d));
}

using CycleCallback = std::function<void(const LsProgress&)>;

template <class Calendar>
class ProtocolRun {
 public:
  ProtocolRun(const LsParameters& p, const CycleCallback& on_cycle);
  void grow();
  void equilibrate();  // after an arrest, for p.equilibrate_time
  bool arrested() const { return arrested_; }
  LsResult finish();   // rescale and describe

 private:
  static Engine<Calendar> start(const LsParameters& p, int cells);
  std::uint64_t events_left() const;
  void next_cycle(double mean_square_speed);
  void report(double reduced_pressure) const;

  const LsParameters& p_;
  const CycleCallback& on_cycle_;
  const std::size_t n_;
  const int cells_;
  const double target_radius_;
  const std::uint64_t per_cycle_, event_limit_;
  Engine<Calendar> engine_;
  LsStatistics st_;
  StopReason reason_ = StopReason::kEventLimit;
  PressureWindow previous_, last_;  // the last two cycles
  bool arrested_ = false;
  std::uint64_t cycle_start_ = 0;   // events counted when the current cycle began
};

template <class Calendar>
LsResult run_protocol(const LsParameters& p, const CycleCallback& on_cycle) {
  ProtocolRun<Calendar> run(p, on_cycle);
  run.grow();
  if (run.arrested() && p.equilibrate_time > 0) run.equilibrate();
  return run.finish();
}

template <class Calendar>
Engine<Calendar> ProtocolRun<Calendar>::start(const LsParameters& p, int cells) {
  const InitialState s = random_initial_state(p.n, p.seed);
  return Engine<Calendar>(s.positions, s.velocities, 0.0, p.growth_rate, cells);
}

template <class Calendar>
ProtocolRun<Calendar>::ProtocolRun(const LsParameters& p, const CycleCallback& on_cycle)
    : p_(p), on_cycle_(on_cycle), n_(p.n),
      cells_(cells_per_side(p.target_fraction ? *p.target_fraction : kDensestPacking, p.n)),
      target_radius_(p.target_fraction ? radius_at(*p.target_fraction, p.n) : kNever),
      per_cycle_(p.events_per_cycle * p.n), event_limit_(p.max_events ? *p.max_events : UINT64_MAX),
      engine_(start(p, cells_)) {
  if (!p.target_fraction && p.neighbour_lists_from_pressure <= 1) engine_.use_neighbour_lists();
  // The first predictions count in the first cycle, as the reference's initial checks do.
  engine_.predict_all();
  st_.cells_per_side = cells_;
}

template <class Calendar>
std::uint64_t ProtocolRun<Calendar>::events_left() const {
  const std::uint64_t done = engine_.counters().events();
  const std::uint64_t in_cycle = done - cycle_start_;
  const std::uint64_t cycle_left = in_cycle >= per_cycle_ ? 1 : per_cycle_ - in_cycle;
  return done >= event_limit_ ? std::uint64_t(0) : std::min(cycle_left, event_limit_ - done);
}

template <class Calendar>
void ProtocolRun<Calendar>::next_cycle(double mean_square_speed) {
  engine_.scale_velocities(1.0 / std::sqrt(mean_square_speed));
  if (!engine_.neighbour_lists() && !p_.target_fraction && last_.reduced_pressure(n_) > p_.neighbour_lists_from_pressure)
    engine_.use_neighbour_lists();
  engine_.predict_all();
  cycle_start_ = engine_.counters().events();
  ++st_.cycles;
}

template <class Calendar>
void ProtocolRun<Calendar>::report(double reduced_pressure) const {
  if (on_cycle_)
    on_cycle_({fraction_at(engine_.radius(), n_), reduced_pressure, engine_.counters().collisions,
               engine_.counters().events(), st_.simulated_time});
}

template <class Calendar>
void ProtocolRun<Calendar>::grow() {
  const double cell_width = 1.0 / cells_;
  while (true) {
    const std::uint64_t budget = events_left();
    if (budget == 0) {
      reason_ = StopReason::kEventLimit;
      break;
    }
    const double horizon = p_.target_fraction ? (target_radius_ - engine_.radius()) / engine_.growth_rate() : kNever;
    const CycleReport rep = engine_.run(budget, horizon);
    const double v2 = engine_.mean_square_speed();
    st_.simulated_time += rep.duration;
    previous_ = last_;
    last_.clear();
    last_.add(rep.virial, v2, rep.duration);
    if (rep.events < per_cycle_ / 2) last_.merge(previous_);  // a short last cycle alone is a noisy window
    if (rep.reached_horizon) {
      engine_.synchronize(target_radius_);
      arrested_ = true;
      reason_ = StopReason::kTargetFraction;
    } else {
      engine_.synchronize();
    }
    if (2.0 * engine_.radius() > cell_width) throw std::logic_error("LS: a sphere outgrew its cell");
    const double z = last_.reduced_pressure(n_);
    report(z);
    if (arrested_) break;
    if (rep.exhausted) {
      reason_ = StopReason::kExhausted;
      break;
    }
    if (z > p_.max_pressure) {
      reason_ = StopReason::kJammed;
      break;
    }
    next_cycle(v2);
  }
  st_.reduced_pressure = last_.reduced_pressure(n_);
}

template <class Calendar>
void ProtocolRun<Calendar>::equilibrate() {
  engine_.set_growth_rate(0.0);
  next_cycle(engine_.mean_square_speed());
  PressureWindow window;
  double remaining = p_.equilibrate_time;
  while (remaining > 0) {
    const std::uint64_t budget = events_left();
    if (budget == 0) {
      reason_ = StopReason::kEventLimit;
      break;
    }
    const CycleReport rep = engine_.run(budget, remaining);
    const double v2 = engine_.mean_square_speed();
    window.add(rep.virial, v2, rep.duration);
    st_.simulated_time += rep.duration;
    st_.equilibration_time += rep.duration;
    remaining = rep.reached_horizon ? 0.0 : remaining - rep.duration;
    engine_.synchronize();
    report(window.reduced_pressure(n_));
    if (rep.exhausted) break;
    if (remaining > 0) next_cycle(v2);
  }
  st_.equilibration_pressure = window.reduced_pressure(n_);
  st_.reduced_pressure = st_.equilibration_pressure;
}

template <class Calendar>
LsResult ProtocolRun<Calendar>::finish() {
  const EngineCounters& c = engine_.counters();
  st_.stop_reason = stop_reason_name(reason_);
  st_.collisions = c.collisions;
  st_.transfers = c.transfers;
  st_.checks = c.orphan_checks + c.resync_checks + c.collisions;
  st_.events = c.events();
  st_.recoveries = c.recoveries;
  st_.list_rebuilds = c.list_rebuilds;
  std::vector<Vec3> unit(n_);
  for (std::size_t i = 0; i < n_; ++i) unit[i] = engine_.position(i);
  LsResult out;
  out.packing = rescale_to_unit_diameter(unit, 2.0 * engine_.radius(), engine_.min_distance(), st_);
  describe(p_, st_, out.packing);
  out.stats = st_;
  return out;
}

}  // namespace granpack::ls
