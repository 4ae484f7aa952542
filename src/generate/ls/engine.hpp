// The scheduler of the Lubachevsky-Stillinger generator: N equal hard spheres of radius r(t) = r0 + G t in
// the periodic unit cube, mass 1, flying freely between collisions, with the event structure of the Skoge et
// al. 2006 code, whose event counts define the protocol's cycle. Its parts live apart: the candidates of a
// prediction come from the 27 cells (geometry/cell_list.hpp) or, near jamming, from the bounding-sphere lists
// (neighbour_lists.hpp); candidate_screen.hpp drops those that cannot come first; pair_prediction.hpp times a
// contact, collision_law.hpp resolves it, the periodic boundary is geometry/periodic_image.hpp, and the
// calendar (event_calendar.hpp) orders the events.
//  - One pending event per particle: a collision with a partner (mutual: the partner holds the same event), a
//    transfer (crossing a cell face), a check (re-predict) or, with lists, an exit (rebuild the list).
//  - A candidate j is accepted only if the contact comes before j's own event; then j's event is replaced
//    ("stolen") and j's old partner gets a check at its old time.
//  - After a collision both particles re-predict at once; the partner's re-prediction is still counted as the
//    check event it is in the reference, so that "20 N events per cycle" spans the same time. Exits and list
//    rebuilds are not events of the reference and are not counted.
//  - Delayed updates: a position is stored at its particle's last event and extrapolated on demand;
//    synchronize() brings everyone to the present and rebases the clock to zero (every cycle, so that times
//    keep their digits however long the run).
//  - Memory order: particles are renumbered by cell at every synchronisation, so a prediction's 27 cells hold
//    particles close in memory; the accessors below take the original index. All of a particle but its motion
//    shares one cache line (ParticleState). Why each of these, measured: docs/decisions-ls.md.
//
// Counted events (the reference's neventstot): collisions, the partner's check after each collision,
// transfers, checks of orphaned partners; plus N checks after every synchronisation (the re-prediction).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "generate/ls/event_calendar.hpp"
#include "generate/ls/neighbour_lists.hpp"
#include "geometry/cell_list.hpp"
#include "geometry/vec3.hpp"
#include "util/huge_pages.hpp"

namespace granpack::ls {

struct alignas(64) Body {
  double x[3];        // position at local time t (box units)
  double t;           // local time of the last update
  double v[3];        // velocity
  double event_time;  // this particle's pending event (copy of the calendar's key, read by neighbours)
  // The position at time `now` (unwrapped): stored at the particle's last event, extrapolated on demand.
  void position_at(double now, double out[3]) const {
    const double dt = now - t;  // written out, not as a loop: GCC -O2 keeps a 3-trip loop rolled
    out[0] = x[0] + v[0] * dt;
    out[1] = x[1] + v[1] * dt;
    out[2] = x[2] + v[2] * dt;
  }
};

// A candidate of a prediction from the 27 cells: particle j, seen through periodic image `image` (0..26).
struct CellCandidate {
  std::uint32_t j;
  std::uint8_t image;
};

enum class EventKind : std::uint8_t { kNone, kCollision, kTransfer, kCheck, kExit };

struct PendingEvent {
  std::uint32_t partner;  // collision partner
  EventKind kind;
  std::uint8_t code;      // collision: partner's image (0..26); transfer: 2 axis + (1 if towards +)
};

struct EngineCounters {
  std::uint64_t collisions = 0;
  std::uint64_t transfers = 0;
  std::uint64_t orphan_checks = 0;  // check events of particles whose partner was stolen
  std::uint64_t resync_checks = 0;  // the N re-predictions after each synchronisation
  std::uint64_t recoveries = 0;     // the collision law's round-off guard acted (see collision_law.hpp)
  std::uint64_t list_rebuilds = 0;  // neighbour-list exits (not reference events)
  // As the reference counts them: each collision is followed by its partner's check event.
  std::uint64_t events() const { return 2 * collisions + transfers + orphan_checks + resync_checks; }
};

// What one call of run() did.
struct CycleReport {
  double duration = 0;          // simulated time covered
  double virial = 0;            // sum over collisions of u * |x| (box units^2 / time)
  double approach = 0;          // sum over collisions of u (the kinetic energy grows by 2G (u + 2G) each)
  std::uint64_t events = 0;     // counted as the reference counts them
  std::uint64_t collisions = 0;
  bool reached_horizon = false;
  bool exhausted = false;       // no event will ever happen (all at rest, G = 0)
};

template <class Calendar>
class Engine {
 public:
  // positions in [0, 1)^3 (box units), velocities, radius at time 0, growth rate G (radius per unit time),
  // cells per side (each cell must stay wider than the largest diameter the run reaches). Nothing is
  // predicted yet: optionally use_neighbour_lists(), then predict_all() before run().
  Engine(const std::vector<Vec3>& positions, const std::vector<Vec3>& velocities, double radius, double growth_rate,
         int cells_per_side);

  std::size_t size() const { return body_.size(); }
  double now() const { return now_; }
  double radius() const { return r0_ + growth_rate_ * now_; }
  double growth_rate() const { return growth_rate_; }
  int cells_per_side() const { return cells_.per_side(); }
  const EngineCounters& counters() const { return counters_; }

  // Processes events until `max_events` (counted as above) or until the next event is later than `horizon`
  // (then the clock stops exactly at the horizon).
  CycleReport run(std::uint64_t max_events, double horizon);

  // Brings every particle to now(), rebases the clock to 0 (r0 becomes r(now), or exactly `radius` if given).
  void synchronize();
  void synchronize(double exact_radius);
  // After synchronize(): multiply all velocities / change G, then predict_all() before run().
  void scale_velocities(double factor);
  void set_growth_rate(double g) { growth_rate_ = g; }
  // Switches the prediction to neighbour lists (after synchronize(), before predict_all()); false if the box
  // has fewer than 3 cells per side or the cells leave no room for a skin.
  bool use_neighbour_lists();
  bool neighbour_lists() const { return use_lists_; }
  void predict_all();

  double mean_square_speed() const;  // <v^2>
  Vec3 momentum() const;
  // Particle i (original index): position at now(), wrapped into [0, 1); velocity; cell.
  Vec3 position(std::size_t i) const;
  Vec3 velocity(std::size_t i) const {
    const Body& b = body_[slot_[i]];
    return {b.v[0], b.v[1], b.v[2]};
  }
  std::uint32_t cell_of(std::size_t i) const { return state_[slot_[i]].cell; }
  const CellList& cells() const { return cells_; }

  // The smallest centre distance over all pairs and images at now() (box units), via the cell list.
  double min_distance() const;

 private:
  void reorder_by_cell();
  void advance(std::uint32_t i);
  void predict(std::uint32_t i) { use_lists_ ? predict_listed(i) : predict_cells(i); }
  // The 27 cells around i's (the walk's order, each with the image code of its members), their slots asked for.
  void neighbour_cells(std::uint32_t i, std::uint32_t cell[27], std::uint8_t image[27]) const;
  void predict_cells(std::uint32_t i);
  // Memory-latency hiding (no effect on results): ask for the lines a prediction of i will read, or for the
  // bodies of i's listed neighbours, before they are needed. At N >= 1e5 the state does not fit in cache.
  void prefetch_for_prediction(std::uint32_t i) const;
  void prefetch_bodies(const std::uint32_t* list, std::uint32_t count) const;
  void prefetch_neighbours(std::uint32_t i) const;
  void predict_listed(std::uint32_t i);
  double transfer_time(std::uint32_t i, const double xi[3], std::uint8_t& face) const;
  bool face_before(std::uint32_t i, const double xi[3], double tau) const;
  void steal(std::uint32_t i, std::uint32_t j, double t, std::uint8_t image);
  double skin() const;
  void rebuild_list(std::uint32_t i);
  void schedule(std::uint32_t i, double t, EventKind kind, std::uint32_t partner, std::uint8_t code);
  void process_collision(std::uint32_t i, CycleReport& report);
  void process_transfer(std::uint32_t i);

  // The per-particle arrays are read at random: on huge pages (util/huge_pages.hpp). ParticleState is one
  // line, so an event reads three lines of each particle it touches (body, state, list), not six.
  struct alignas(64) ParticleState {
    BoundingSphere sphere;              // with neighbour lists
    PendingEvent event;
    CellList::Coord coord;              // cell coordinates
    std::uint32_t cell;                 // flat cell index
    std::uint32_t original;             // internal index -> original index
  };
  static_assert(sizeof(ParticleState) == 64);
  HugePageVector<Body> body_;
  HugePageVector<ParticleState> state_;
  HugePageVector<std::uint32_t> slot_;  // original index -> internal index
  CellList cells_;
  Calendar calendar_;
  bool use_lists_ = false;
  // predict_cells' gathered candidates (27 cells' worth; grows with the cell capacity).
  std::vector<CellCandidate> candidates_;
  // The candidates of a prediction that survive the branch-free screen (indices into the candidates or list).
  std::vector<std::uint32_t> survivors_;
  bool four_lanes_;  // the screens run in four lanes (candidate_screen.hpp: where the processor has AVX)
  NeighbourLists lists_;
  double now_ = 0, r0_ = 0, growth_rate_ = 0;
  EngineCounters counters_;
};

}  // namespace granpack::ls
