#include "generate/ls.hpp"

#include <cmath>

#include "generate/ls/engine.hpp"
#include "generate/ls/initial_state.hpp"
#include "generate/ls/observers.hpp"
#include "generate/ls/pair_prediction.hpp"
#include "geometry/box.hpp"
#include "geometry/cell_grid.hpp"
#include "util/error.hpp"
#include "util/json.hpp"

namespace granpack {

namespace {

constexpr double kDensestPacking = 0.74048048969306104;  // pi / sqrt(18): no packing of equal spheres is denser
constexpr double kOverlapRefused = 1e-9;                 // relative overlap that would mean a defect

double radius_at(double fraction, std::size_t n) { return std::cbrt(3.0 * fraction / (4.0 * M_PI * double(n))); }

double fraction_at(double radius, std::size_t n) { return double(n) * (4.0 * M_PI / 3.0) * radius * radius * radius; }

// Cells at least one largest diameter wide, as the reference code sizes them (from its maxpf).
int cells_per_side(double max_fraction, std::size_t n) {
  const double d = 2.0 * radius_at(max_fraction, n);
  return std::max(1, int(1.0 / d));
}

}  // namespace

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

namespace {

template <class Calendar>
LsResult run_protocol(const LsParameters& p, const std::function<void(const LsProgress&)>& on_cycle) {
  using Engine = ls::Engine<Calendar>;
  const std::size_t n = p.n;
  const double max_fraction = p.target_fraction ? *p.target_fraction : kDensestPacking;
  const int cells = cells_per_side(max_fraction, n);
  const double cell_width = 1.0 / cells;
  const double target_radius = p.target_fraction ? radius_at(*p.target_fraction, n) : ls::kNever;

  ls::InitialState start = ls::random_initial_state(n, p.seed);
  Engine engine(start.positions, start.velocities, 0.0, p.growth_rate, cells);
  start = {};
  if (!p.target_fraction && p.neighbour_lists_from_pressure <= 1) engine.use_neighbour_lists();
  // The first predictions count in the first cycle, as the reference's initial checks do.
  engine.predict_all();

  LsStatistics st;
  st.cells_per_side = cells;
  const std::uint64_t per_cycle = p.events_per_cycle * n;
  const std::uint64_t event_limit = p.max_events ? *p.max_events : UINT64_MAX;
  ls::StopReason reason = ls::StopReason::kEventLimit;
  ls::PressureWindow previous, last;  // the last two cycles
  bool arrested = false;
  std::uint64_t cycle_start = 0;  // events counted when the current cycle began

  auto events_left = [&]() {
    const std::uint64_t done = engine.counters().events();
    const std::uint64_t in_cycle = done - cycle_start;
    const std::uint64_t cycle_left = in_cycle >= per_cycle ? 1 : per_cycle - in_cycle;
    return done >= event_limit ? std::uint64_t(0) : std::min(cycle_left, event_limit - done);
  };
  auto next_cycle = [&](double mean_square_speed) {
    engine.scale_velocities(1.0 / std::sqrt(mean_square_speed));
    if (!engine.neighbour_lists() && !p.target_fraction && last.reduced_pressure(n) > p.neighbour_lists_from_pressure)
      engine.use_neighbour_lists();
    engine.predict_all();
    cycle_start = engine.counters().events();
    ++st.cycles;
  };

  // Growth.
  while (true) {
    const std::uint64_t budget = events_left();
    if (budget == 0) {
      reason = ls::StopReason::kEventLimit;
      break;
    }
    const double horizon = p.target_fraction ? (target_radius - engine.radius()) / engine.growth_rate() : ls::kNever;
    const ls::CycleReport rep = engine.run(budget, horizon);
    const double v2 = engine.mean_square_speed();
    st.simulated_time += rep.duration;
    previous = last;
    last.clear();
    last.add(rep.virial, v2, rep.duration);
    if (rep.events < per_cycle / 2) last.merge(previous);  // a short last cycle alone is a noisy window
    if (rep.reached_horizon) {
      engine.synchronize(target_radius);
      arrested = true;
      reason = ls::StopReason::kTargetFraction;
    } else {
      engine.synchronize();
    }
    if (2.0 * engine.radius() > cell_width) throw std::logic_error("LS: a sphere outgrew its cell");
    const double z = last.reduced_pressure(n);
    if (on_cycle) on_cycle({fraction_at(engine.radius(), n), z, engine.counters().collisions, engine.counters().events(),
                            st.simulated_time});
    if (arrested) break;
    if (rep.exhausted) {
      reason = ls::StopReason::kExhausted;
      break;
    }
    if (z > p.max_pressure) {
      reason = ls::StopReason::kJammed;
      break;
    }
    next_cycle(v2);
  }
  st.reduced_pressure = last.reduced_pressure(n);

  // Equilibration at fixed diameter.
  if (arrested && p.equilibrate_time > 0) {
    engine.set_growth_rate(0.0);
    next_cycle(engine.mean_square_speed());
    ls::PressureWindow window;
    double remaining = p.equilibrate_time;
    while (remaining > 0) {
      const std::uint64_t budget = events_left();
      if (budget == 0) {
        reason = ls::StopReason::kEventLimit;
        break;
      }
      const ls::CycleReport rep = engine.run(budget, remaining);
      const double v2 = engine.mean_square_speed();
      window.add(rep.virial, v2, rep.duration);
      st.simulated_time += rep.duration;
      st.equilibration_time += rep.duration;
      remaining = rep.reached_horizon ? 0.0 : remaining - rep.duration;
      engine.synchronize();
      if (on_cycle) on_cycle({fraction_at(engine.radius(), n), window.reduced_pressure(n),
                              engine.counters().collisions, engine.counters().events(), st.simulated_time});
      if (rep.exhausted) break;
      if (remaining > 0) next_cycle(v2);
    }
    st.equilibration_pressure = window.reduced_pressure(n);
    st.reduced_pressure = st.equilibration_pressure;
  }

  const ls::EngineCounters& c = engine.counters();
  st.stop_reason = ls::stop_reason_name(reason);
  st.collisions = c.collisions;
  st.transfers = c.transfers;
  st.checks = c.orphan_checks + c.resync_checks + c.collisions;
  st.events = c.events();
  st.recoveries = c.recoveries;

  // Store at d = 1, shrinking the diameter to the closest distance if round-off left any pair closer.
  const double sigma = 2.0 * engine.radius();
  const double closest = engine.min_distance();
  const double diameter = std::min(sigma, closest);
  st.overlap_removed = 1.0 - diameter / sigma;
  if (st.overlap_removed > kOverlapRefused)
    throw Error("LS defect: two spheres overlap by " + format_double(st.overlap_removed) + " d (limit 1e-9)");
  LsResult out;
  Packing& pk = out.packing;
  std::vector<Vec3> unit(n);
  for (std::size_t i = 0; i < n; ++i) unit[i] = engine.position(i);
  double side = 1.0 / diameter;
  // Scaling rounds each coordinate: re-measure in the stored coordinates and widen the box until no pair is
  // closer than 1 (one pass in practice; the loop makes it a guarantee).
  for (int attempt = 0;; ++attempt) {
    pk.positions.resize(n);
    for (std::size_t i = 0; i < n; ++i) pk.positions[i] = wrap(unit[i] * side, side);
    pk.box = side;
    st.min_distance = closest_pair(pk.positions, pk.box).distance;
    if (st.min_distance >= 1.0) break;
    if (attempt == 8) throw std::logic_error("LS: cannot remove a rounding overlap");
    side *= (1.0 / st.min_distance) * (1.0 + 4e-16);
  }
  st.packing_fraction = pk.packing_fraction();

  const ContactNetwork net = contact_network(pk);
  const RigidBackbone bb = rigid_backbone(net);
  st.mean_contacts = net.mean_contacts();
  st.backbone_size = bb.size;
  st.backbone_mean_contacts = bb.mean_contacts;

  pk.provenance = base_provenance("ls");
  Attributes& pr = pk.provenance;
  pr.set("n", static_cast<long long>(n));
  pr.set("seed", static_cast<unsigned long long>(p.seed));
  pr.set("growth_rate", p.growth_rate);
  pr.set("mode", p.target_fraction ? "arrest" : "jam");
  if (p.target_fraction) pr.set("target_fraction", *p.target_fraction);
  pr.set("max_pressure", p.max_pressure);
  pr.set("equilibrate_time", p.equilibrate_time);
  pr.set("events_per_cycle", static_cast<unsigned long long>(p.events_per_cycle));
  if (p.max_events) pr.set("max_events", static_cast<unsigned long long>(*p.max_events));
  pr.set("initial_diameter", 0.0);
  pr.set("cells_per_side", cells);
  pr.set("rng", ls::kInitialStateRng);
  pr.set("protocol",
         "Lubachevsky-Stillinger as in Skoge et al. 2006: unit periodic box, mass 1, radius r0 + G t, collision = "
         "exchange of normal velocities plus a 2G kick each; <v^2> rescaled to 1 after every events_per_cycle * N "
         "events (collisions and their partner checks, cell transfers, orphan checks); reduced pressure "
         "1 + sum(u |x|) / (N <v^2>_end dt) per cycle; growth stopped exactly at target_fraction");
  pr.set("units", "growth_rate and times in box side 1 and rms speed 1 units; gamma = 2 growth_rate; lengths in d");

  Attributes& s = pk.summary;
  s.set("packing_fraction", st.packing_fraction);
  s.set("reduced_pressure", st.reduced_pressure);
  s.set("stop_reason", st.stop_reason);
  s.set("collisions", static_cast<unsigned long long>(st.collisions));
  s.set("events", static_cast<unsigned long long>(st.events));
  s.set("transfers", static_cast<unsigned long long>(st.transfers));
  s.set("checks", static_cast<unsigned long long>(st.checks));
  s.set("cycles", static_cast<unsigned long long>(st.cycles));
  s.set("recoveries", static_cast<unsigned long long>(st.recoveries));
  s.set("simulated_time", st.simulated_time);
  s.set("equilibration_time", st.equilibration_time);
  s.set("growth_rate", p.growth_rate);
  s.set("gamma", 2.0 * p.growth_rate);
  s.set("seed", static_cast<unsigned long long>(p.seed));
  s.set("n", static_cast<long long>(n));
  s.set("min_distance", st.min_distance);
  s.set("overlap_removed", st.overlap_removed);
  s.set("mean_contacts", st.mean_contacts);
  s.set("backbone_size", static_cast<unsigned long long>(st.backbone_size));
  s.set("backbone_mean_contacts", st.backbone_mean_contacts);
  out.stats = st;
  return out;
}

}  // namespace

LsResult generate_ls(const LsParameters& p, const std::function<void(const LsProgress&)>& on_cycle) {
  validate(p);
  if (p.calendar == LsCalendar::kTournament) return run_protocol<ls::TournamentCalendar>(p, on_cycle);
  return run_protocol<ls::BinaryHeapCalendar>(p, on_cycle);
}

}  // namespace granpack
