#include "generate/ls/stored_packing.hpp"

#include <algorithm>
#include <stdexcept>

#include "analyze/contacts.hpp"
#include "generate/ls/initial_state.hpp"
#include "geometry/box.hpp"
#include "geometry/cell_grid.hpp"
#include "util/error.hpp"
#include "util/json.hpp"

namespace granpack::ls {

namespace {
constexpr double kOverlapRefused = 1e-9;  // relative overlap that would mean a defect
}  // namespace

Packing rescale_to_unit_diameter(const std::vector<Vec3>& unit, double sigma, double closest, LsStatistics& st) {
  const double diameter = std::min(sigma, closest);
  st.overlap_removed = 1.0 - diameter / sigma;
  if (st.overlap_removed > kOverlapRefused)
    throw Error("LS defect: two spheres overlap by " + format_double(st.overlap_removed) + " d (limit 1e-9)");
  const std::size_t n = unit.size();
  Packing pk;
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
  return pk;
}

void describe(const LsParameters& p, LsStatistics& st, Packing& pk) {
  const ContactNetwork net = contact_network(pk);
  const RigidBackbone bb = rigid_backbone(net);
  st.mean_contacts = net.mean_contacts();
  st.backbone_size = bb.size;
  st.backbone_mean_contacts = bb.mean_contacts;

  pk.provenance = base_provenance("ls");
  Attributes& pr = pk.provenance;
  pr.set("n", static_cast<long long>(p.n));
  pr.set("seed", static_cast<unsigned long long>(p.seed));
  pr.set("growth_rate", p.growth_rate);
  pr.set("mode", p.target_fraction ? "arrest" : "jam");
  if (p.target_fraction) pr.set("target_fraction", *p.target_fraction);
  pr.set("max_pressure", p.max_pressure);
  pr.set("equilibrate_time", p.equilibrate_time);
  pr.set("events_per_cycle", static_cast<unsigned long long>(p.events_per_cycle));
  if (p.max_events) pr.set("max_events", static_cast<unsigned long long>(*p.max_events));
  pr.set("initial_diameter", 0.0);
  pr.set("cells_per_side", st.cells_per_side);
  pr.set("rng", kInitialStateRng);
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
  s.set("n", static_cast<long long>(p.n));
  s.set("min_distance", st.min_distance);
  s.set("overlap_removed", st.overlap_removed);
  s.set("mean_contacts", st.mean_contacts);
  s.set("backbone_size", static_cast<unsigned long long>(st.backbone_size));
  s.set("backbone_mean_contacts", st.backbone_mean_contacts);
}

}  // namespace granpack::ls
