// The definitions of Engine<Calendar>, included by engine.cpp (which instantiates it for the calendars of
// event_calendar.hpp) and by benchmarks that instantiate it with a calendar of their own.
#pragma once
#include "generate/ls/engine.hpp"

#include <cmath>
#include <stdexcept>

#include "generate/ls/candidate_screen.hpp"
#include "generate/ls/cell_faces.hpp"
#include "generate/ls/collision_law.hpp"
#include "generate/ls/pair_prediction.hpp"
#include "geometry/box.hpp"

namespace granpack::ls {

// The test every prediction runs per candidate: the contact time of i with j (r: x_i minus the image of x_j,
// both now at t0) if it comes before both `best` and j's own pending event, else kNever.
// Forced inline: it is the body of the two hottest loops, and GCC left it out of line.
[[gnu::always_inline]] inline double sooner_contact(const double r[3], const Body& bi, const Body& bj, double sigma,
                                                    double rate, double t0, double best) {
  const double v[3] = {bi.v[0] - bj.v[0], bi.v[1] - bj.v[1], bi.v[2] - bj.v[2]};
  const ContactCoefficients k = contact_coefficients(r, v, sigma, rate);
  if (k.b >= 0.0 && k.a >= 0.0) return kNever;  // opening for ever
  // Most candidates that pass the screen end here: their contact is later than the best so far.
  if (cannot_beat(k.a, k.b, k.c, std::min(best, bj.event_time) - t0)) return kNever;
  const double t = t0 + first_contact_time(k.a, k.b, k.c);
  return t < best && t < bj.event_time ? t : kNever;
}

template <class Calendar>
Engine<Calendar>::Engine(const std::vector<Vec3>& positions, const std::vector<Vec3>& velocities, double radius,
                         double growth_rate, int cells_per_side)
    : body_(positions.size()), state_(positions.size()), slot_(positions.size()),
      cells_(cells_per_side, positions.size()), four_lanes_(four_lane_screen_available()), r0_(radius),
      growth_rate_(growth_rate) {
  if (positions.size() != velocities.size() || positions.size() < 2 || positions.size() >= (1u << 31))
    throw std::logic_error("Engine: need matching positions and velocities, 2 <= n < 2^31");
  for (std::size_t i = 0; i < positions.size(); ++i) {
    Body& b = body_[i];
    for (int k = 0; k < 3; ++k) {
      if (!(positions[i][k] >= 0.0 && positions[i][k] < 1.0)) throw std::logic_error("Engine: position outside [0,1)");
      b.x[k] = positions[i][k];
      b.v[k] = velocities[i][k];
      state_[i].coord[k] = std::int16_t(cells_.coordinate(b.x[k]));
    }
    b.t = 0;
    b.event_time = 0;
    state_[i].cell = cells_.index(state_[i].coord[0], state_[i].coord[1], state_[i].coord[2]);
    state_[i].original = slot_[i] = std::uint32_t(i);
    cells_.insert(std::uint32_t(i), state_[i].cell);
  }
}

template <class Calendar>
void Engine<Calendar>::reorder_by_cell() {
  const std::size_t n = body_.size();
  std::vector<std::uint32_t> start(cells_.cell_count() + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++start[state_[i].cell + 1];
  for (std::size_t c = 0; c + 1 < start.size(); ++c) start[c + 1] += start[c];
  std::vector<std::uint32_t> order(n);  // new index -> old index
  for (std::uint32_t i = 0; i < n; ++i) order[start[state_[i].cell]++] = i;
  // Fresh arrays every cycle: buffers kept between cycles, or mapped with mmap, were slower
  // (docs/decisions-ls.md).
  HugePageVector<Body> body(n);
  HugePageVector<ParticleState> state(n);
  for (std::size_t k = 0; k < n; ++k) {
    body[k] = body_[order[k]];
    state[k] = state_[order[k]];
    slot_[state[k].original] = std::uint32_t(k);
  }
  if (use_lists_) lists_.renumber(order);
  body_.swap(body);
  state_.swap(state);
  cells_.clear();
  for (std::uint32_t k = 0; k < n; ++k) cells_.insert(k, state_[k].cell);
}

template <class Calendar>
void Engine<Calendar>::advance(std::uint32_t i) {
  Body& b = body_[i];
  b.position_at(now_, b.x);
  b.t = now_;
}

template <class Calendar>
void Engine<Calendar>::schedule(std::uint32_t i, double t, EventKind kind, std::uint32_t partner, std::uint8_t code) {
  state_[i].event = {partner, kind, code};
  body_[i].event_time = t;
  calendar_.update(i, t);
}

template <class Calendar>
double Engine<Calendar>::transfer_time(std::uint32_t i, const double xi[3], std::uint8_t& face) const {
  double best = delay_to_face(xi, body_[i].v, state_[i].coord.data(), cells_.width(), face);
  if (best < 0) best = 0;  // a centre a rounding error past its face: cross now
  return now_ + best;
}

template <class Calendar>
void Engine<Calendar>::steal(std::uint32_t i, std::uint32_t j, double t, std::uint8_t image) {
  // j's old partner (if any, and not i) is left with a check at its old time.
  calendar_.prefetch(j);  // j's calendar entry loads while its state line does
  PendingEvent& ej = state_[j].event;
  if (ej.kind == EventKind::kCollision && ej.partner != i) state_[ej.partner].event.kind = EventKind::kCheck;
  schedule(j, t, EventKind::kCollision, i, opposite_image(image));
  schedule(i, t, EventKind::kCollision, j, image);
}

template <class Calendar>
void Engine<Calendar>::neighbour_cells(std::uint32_t i, std::uint32_t cell[27], std::uint8_t image[27]) const {
  int q = 0;
  cells_.for_each_neighbour_cell(state_[i].coord, [&](std::uint32_t c, std::uint8_t code) {
    cell[q] = c;
    image[q++] = code;
    cells_.prefetch(c);
  });
}

template <class Calendar>
void Engine<Calendar>::predict_cells(std::uint32_t i) {
  const Body& bi = body_[i];
  const double t0 = now_;
  double xi[3];
  bi.position_at(t0, xi);
  // Collisions with the particles of the 27 neighbour cells (and their images). Three passes, so that the
  // memory latency is paid once per pass rather than once per candidate (at N = 1e5 the bodies do not fit in
  // cache): find the 27 cells and prefetch their slots; gather the candidates and prefetch their bodies; then
  // test them, in the order of the cell walk (same arithmetic, same result).
  std::uint32_t cell[27];
  std::uint8_t cell_image[27];
  neighbour_cells(i, cell, cell_image);
  const std::size_t room = 27 * std::size_t(cells_.capacity()) + 4;
  if (candidates_.size() < room) candidates_.resize(room);
  CellCandidate* cand = candidates_.data();
  std::uint32_t m = 0;
  if (cells_.per_side() >= 3) {
    // Each cell once, i only in its own (the middle of the walk): every other cell's first four slots are
    // copied whatever its count (a loop of fixed length, where a count of 0-3 made the exit a coin flip; the
    // slots past the count hold stale indices, overwritten or never read), then any further members.
    for (int q = 0; q < 27; ++q) {
      const std::uint32_t* members = cells_.members(cell[q]);
      const std::uint32_t count = cells_.count(cell[q]);
      if (q == 13) {
        for (std::uint32_t s = 0; s < count; ++s) {
          cand[m] = {members[s], cell_image[q]};
          m += members[s] != i;
        }
        continue;
      }
      for (std::uint32_t s = 0; s < 4; ++s) cand[m + s] = {members[s], cell_image[q]};
      for (std::uint32_t s = 4; s < count; ++s) cand[m + s] = {members[s], cell_image[q]};
      m += count;
    }
  } else {
    for (int q = 0; q < 27; ++q) {  // a cell comes up under several images, i among them
      const std::uint32_t* members = cells_.members(cell[q]);
      for (std::uint32_t s = 0, count = cells_.count(cell[q]); s < count; ++s) {
        cand[m] = {members[s], cell_image[q]};
        m += members[s] != i;
      }
    }
  }
  for (std::uint32_t s = 0; s < m; ++s) __builtin_prefetch(&body_[cand[s].j]);
  const double sigma = 2.0 * (r0_ + growth_rate_ * t0);
  const double rate = 2.0 * growth_rate_;
  if (survivors_.size() < m + 3) survivors_.resize(m + 3);
  std::uint32_t* kept = survivors_.data();
  const std::uint32_t n_kept = screen_cells(body_.data(), cand, m, xi, bi, sigma, rate, t0, kept, four_lanes_);
  double best = kNever;
  std::uint32_t partner = 0;
  std::uint8_t image = 0;
  bool found = false;
  for (std::uint32_t q = 0; q < n_kept; ++q) {
    const std::uint32_t s = kept[q];
    const std::uint32_t j = cand[s].j;
    const Body& bj = body_[j];
    double r[3];
    image_relative(xi, bj, cand[s].image, t0, r);
    const double t = sooner_contact(r, bi, bj, sigma, rate, t0, best);
    if (t < kNever) {
      best = t;
      partner = j;
      image = cand[s].image;
      found = true;
    }
  }
  // The transfer, computed exactly only if it may come first (a collision wins only if strictly earlier).
  std::uint8_t face = 0;
  const double transfer = found && !face_before(i, xi, best - t0) ? kNever : transfer_time(i, xi, face);
  if (found && best < transfer) steal(i, partner, best, image);
  else if (transfer < kNever) schedule(i, transfer, EventKind::kTransfer, 0, face);
  else schedule(i, kNever, EventKind::kNone, 0, 0);
}

template <class Calendar>
bool Engine<Calendar>::face_before(std::uint32_t i, const double xi[3], double tau) const {
  // A face is reached within tau only if some axis's distance to it is below |v_k| tau (no divisions); a
  // margin of 1e-12 tau keeps rounding on the safe side (then the exact time decides).
  const Body& b = body_[i];
  const double w = cells_.width();
  const auto& ci = state_[i].coord;
  for (int k = 0; k < 3; ++k) {
    const double v = b.v[k];
    if (distance_to_face_ahead(xi[k], v, ci[k], w) <= std::abs(v) * tau * (1.0 + 1e-12)) return true;
  }
  return false;
}

template <class Calendar>
void Engine<Calendar>::prefetch_for_prediction(std::uint32_t i) const {
  __builtin_prefetch(&body_[i]);
  __builtin_prefetch(&state_[i]);
  if (use_lists_) lists_.prefetch(i);
}

template <class Calendar>
void Engine<Calendar>::prefetch_bodies(const std::uint32_t* list, std::uint32_t count) const {
  // The first eight unconditionally (a loop of fixed length, no mispredicted exit): a list's entries past its
  // count are indices below n all the same (NeighbourLists keeps it so, tested).
  for (std::uint32_t s = 0; s < 8; ++s) __builtin_prefetch(&body_[list[s]]);
  for (std::uint32_t s = 8; s < count; ++s) __builtin_prefetch(&body_[list[s]]);
}

template <class Calendar>
void Engine<Calendar>::prefetch_neighbours(std::uint32_t i) const {
  const std::uint32_t* list = lists_.members(i);
  prefetch_bodies(list, lists_.count(i));
}

template <class Calendar>
void Engine<Calendar>::predict_listed(std::uint32_t i) {
  const Body& bi = body_[i];
  const double t0 = now_;
  double xi[3];
  bi.position_at(t0, xi);
  const double sigma = 2.0 * (r0_ + growth_rate_ * t0);
  const double rate = 2.0 * growth_rate_;
  double best = kNever;
  std::uint32_t partner = 0;
  std::uint8_t image = 0;
  bool found = false;
  const std::uint32_t* list = lists_.members(i);
  const std::uint32_t count = lists_.count(i);
  // The neighbours' lines are the latency of this loop: ask for all of them at once.
  prefetch_bodies(list, count);
  if (survivors_.size() < count + 3) survivors_.resize(count + 3);
  std::uint32_t* kept = survivors_.data();
  const std::uint32_t n_kept = screen_list(body_.data(), list, count, xi, bi, sigma, rate, t0, kept, four_lanes_);
  for (std::uint32_t q = 0; q < n_kept; ++q) {
    const std::uint32_t j = kept[q];
    const Body& bj = body_[j];
    double r[3];
    nearest_relative(xi, bj, t0, r);
    const double t = sooner_contact(r, bi, bj, sigma, rate, t0, best);
    if (t < kNever) {
      best = t;
      partner = j;
      found = true;
      __builtin_prefetch(&state_[j]);  // steal() reads the partner's pending event
    }
  }
  // Transfer and exit, computed exactly only if they may come before the collision found.
  std::uint8_t face = 0;
  const double transfer = found && !face_before(i, xi, best - t0) ? kNever : transfer_time(i, xi, face);
  const BoundingSphere& sphere = state_[i].sphere;
  const double exit = found && !exit_within(xi, bi.v, radius(), growth_rate_, sphere, best - t0)
                          ? kNever
                          : now_ + exit_delay(xi, bi.v, radius(), growth_rate_, sphere);
  if (found && !(best < transfer && best < exit)) found = false;
  if (found) {
    // The image that brings the partner next to i, for process_collision.
    const Body& bj = body_[partner];
    double xj[3];
    bj.position_at(t0, xj);
    int m[3];
    for (int k = 0; k < 3; ++k) m[k] = image_shift(xi[k] - xj[k]);
    image = image_code(m[0], m[1], m[2]);
    steal(i, partner, best, image);
  } else if (exit < transfer) {
    schedule(i, exit, EventKind::kExit, 0, 0);
  } else if (transfer < kNever) {
    schedule(i, transfer, EventKind::kTransfer, 0, face);
  } else {
    schedule(i, kNever, EventKind::kNone, 0, 0);
  }
}

template <class Calendar>
double Engine<Calendar>::skin() const {
  return (cells_.width() - 2.0 * radius()) / 3.0 * (1.0 - 1e-9);
}

template <class Calendar>
void Engine<Calendar>::rebuild_list(std::uint32_t i) {
  lists_.unlink_all(i);
  advance(i);
  BoundingSphere& si = state_[i].sphere;
  for (int k = 0; k < 3; ++k) si.c[k] = body_[i].x[k];
  si.rho = radius() + skin();
  // Two passes, as in predict_cells: gather the 27 cells' members and ask for their state lines (the spheres
  // are there), then test them in the order of the cell walk (the same links in the same order).
  std::uint32_t cell[27];
  std::uint8_t cell_image[27];
  neighbour_cells(i, cell, cell_image);
  if (candidates_.size() < 27 * std::size_t(cells_.capacity())) candidates_.resize(27 * std::size_t(cells_.capacity()));
  CellCandidate* cand = candidates_.data();
  std::uint32_t m = 0;
  for (int q = 0; q < 27; ++q) {
    const std::uint32_t* members = cells_.members(cell[q]);
    for (std::uint32_t s = 0, count = cells_.count(cell[q]); s < count; ++s) {
      const std::uint32_t j = members[s];
      __builtin_prefetch(&state_[j]);
      cand[m].j = j;
      m += j != i;
    }
  }
  for (std::uint32_t s = 0; s < m; ++s)
    if (spheres_overlap(si, state_[cand[s].j].sphere)) lists_.link(i, cand[s].j);
  ++counters_.list_rebuilds;
}

template <class Calendar>
bool Engine<Calendar>::use_neighbour_lists() {
  if (cells_.per_side() < 3 || !(skin() > 1e-3 * cells_.width())) return false;
  const std::size_t n = body_.size();
  lists_.assign(n);
  const double rho = radius() + skin();
  for (std::uint32_t i = 0; i < n; ++i) {
    advance(i);
    for (int k = 0; k < 3; ++k) state_[i].sphere.c[k] = body_[i].x[k];
    state_[i].sphere.rho = rho;
  }
  // Every pair once (j > i): with >= 3 cells per side each cell pair is met once, and the nearest image is
  // the only one within reach.
  for (std::uint32_t i = 0; i < n; ++i) {
    cells_.for_each_neighbour_cell(state_[i].coord, [&](std::uint32_t cell, std::uint8_t) {
      for (std::uint32_t s = 0; s < cells_.count(cell); ++s) {
        const std::uint32_t j = cells_.members(cell)[s];
        if (j > i && spheres_overlap(state_[i].sphere, state_[j].sphere)) lists_.link(i, j);
      }
    });
  }
  use_lists_ = true;
  return true;
}

template <class Calendar>
void Engine<Calendar>::process_collision(std::uint32_t i, CycleReport& report) {
  const std::uint32_t j = state_[i].event.partner;
  prefetch_for_prediction(j);
  double m[3];
  image_offset(state_[i].event.code, m);
  advance(i);
  advance(j);
  Body& bi = body_[i];
  Body& bj = body_[j];
  double r[3];
  for (int k = 0; k < 3; ++k) r[k] = bi.x[k] - (bj.x[k] + m[k]);
  const double dist = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  const double sigma = 2.0 * radius();
  // A processed collision is at contact to round-off (or inside it by round-off, when resolved at once);
  // anything else is a bookkeeping defect, and continuing would hide it.
  if (!(dist < sigma * (1 + 1e-9) && dist > sigma * (1 - 1e-6)))
    throw std::logic_error("Engine: collision processed away from contact");
  double nrm[3];
  for (int k = 0; k < 3; ++k) nrm[k] = r[k] / dist;
  const double w = (bi.v[0] - bj.v[0]) * nrm[0] + (bi.v[1] - bj.v[1]) * nrm[1] + (bi.v[2] - bj.v[2]) * nrm[2];
  const CollisionOutcome out = collision_outcome(w, dist, sigma, growth_rate_);
  for (int k = 0; k < 3; ++k) {
    bi.v[k] += out.impulse * nrm[k];
    bj.v[k] -= out.impulse * nrm[k];
  }
  report.virial += out.virial * dist;
  report.approach += out.virial;
  ++report.collisions;
  ++counters_.collisions;
  if (out.recovered) ++counters_.recoveries;
  // The partner's pending event is now a check at this instant (so i cannot pick it again now); both
  // re-predict, i first, as in the reference.
  state_[j].event.kind = EventKind::kCheck;
  if (use_lists_) prefetch_neighbours(j);  // j's list line was asked for on entry; its neighbours load meanwhile
  predict(i);
  predict(j);
}

template <class Calendar>
void Engine<Calendar>::process_transfer(std::uint32_t i) {
  advance(i);
  const int axis = state_[i].event.code / 2;
  const bool up = state_[i].event.code % 2 == 1;
  const WrappedCell c = wrap_cell(state_[i].coord[axis] + (up ? 1 : -1), cells_.per_side());
  if (c.image != 0) {  // across the box: the particle moves to the image inside it
    const double shift = -double(c.image);
    body_[i].x[axis] += shift;
    if (use_lists_) state_[i].sphere.c[axis] += shift;
  }
  cells_.remove(i, state_[i].cell);
  state_[i].coord[axis] = std::int16_t(c.cell);
  state_[i].cell = cells_.index(state_[i].coord[0], state_[i].coord[1], state_[i].coord[2]);
  cells_.insert(i, state_[i].cell);
  ++counters_.transfers;
  predict(i);
}

template <class Calendar>
CycleReport Engine<Calendar>::run(std::uint64_t max_events, double horizon) {
  CycleReport report;
  const double start = now_;
  const std::uint64_t events0 = counters_.events();
  while (counters_.events() - events0 < max_events) {
    const std::uint32_t i = calendar_.top();
    prefetch_for_prediction(i);
    const double t = calendar_.top_time();
    if (t > horizon) {
      now_ = horizon;
      report.reached_horizon = true;
      break;
    }
    if (state_[i].event.kind == EventKind::kNone) {
      report.exhausted = true;
      break;
    }
    now_ = t;
    switch (state_[i].event.kind) {
      case EventKind::kCollision: process_collision(i, report); break;
      case EventKind::kTransfer: process_transfer(i); break;
      case EventKind::kCheck:
        ++counters_.orphan_checks;
        predict(i);
        break;
      case EventKind::kExit:
        rebuild_list(i);
        predict(i);
        break;
      case EventKind::kNone: break;
    }
  }
  report.duration = now_ - start;
  report.events = counters_.events() - events0;
  return report;
}

template <class Calendar>
void Engine<Calendar>::synchronize() {
  synchronize(r0_ + growth_rate_ * now_);
}

template <class Calendar>
void Engine<Calendar>::synchronize(double exact_radius) {
  for (std::uint32_t i = 0; i < body_.size(); ++i) {
    advance(i);
    body_[i].t = 0;
  }
  r0_ = exact_radius;
  now_ = 0;
}

template <class Calendar>
void Engine<Calendar>::scale_velocities(double factor) {
  for (auto& b : body_)
    for (int k = 0; k < 3; ++k) b.v[k] *= factor;
}

template <class Calendar>
void Engine<Calendar>::predict_all() {
  // As after the reference's synchronisation: everyone holds a check at now, processed in index order, so
  // each pair is first examined by its later particle.
  reorder_by_cell();
  for (std::uint32_t i = 0; i < body_.size(); ++i) {
    state_[i].event = {0, EventKind::kCheck, 0};
    body_[i].event_time = now_;
  }
  calendar_.reset(body_.size(), now_);
  for (std::uint32_t i = 0; i < body_.size(); ++i) predict(i);
  counters_.resync_checks += body_.size();
}

template <class Calendar>
double Engine<Calendar>::mean_square_speed() const {
  double s = 0;
  for (const auto& b : body_) s += b.v[0] * b.v[0] + b.v[1] * b.v[1] + b.v[2] * b.v[2];
  return s / double(body_.size());
}

template <class Calendar>
Vec3 Engine<Calendar>::momentum() const {
  Vec3 p = Vec3::Zero();
  for (const auto& b : body_) p += Vec3(b.v[0], b.v[1], b.v[2]);
  return p;
}

template <class Calendar>
Vec3 Engine<Calendar>::position(std::size_t i) const {
  const Body& b = body_[slot_[i]];
  double at[3];
  b.position_at(now_, at);
  return {wrap_coordinate(at[0], 1.0), wrap_coordinate(at[1], 1.0), wrap_coordinate(at[2], 1.0)};
}

template <class Calendar>
double Engine<Calendar>::min_distance() const {
  double best2 = kNever;
  for (std::uint32_t i = 0; i < body_.size(); ++i) {
    const Body& bi = body_[i];
    double xi[3];
    bi.position_at(now_, xi);
    cells_.for_each_neighbour_cell(state_[i].coord, [&](std::uint32_t cell, std::uint8_t image) {
      double m[3];
      image_offset(image, m);
      for (std::uint32_t s = 0; s < cells_.count(cell); ++s) {
        const std::uint32_t j = cells_.members(cell)[s];
        if (j == i) continue;
        const Body& bj = body_[j];
        double xj[3];
        bj.position_at(now_, xj);
        double d2 = 0;
        for (int k = 0; k < 3; ++k) {
          const double d = xi[k] - (xj[k] + m[k]);
          d2 += d * d;
        }
        if (d2 < best2) best2 = d2;
      }
    });
  }
  return std::sqrt(best2);
}


}  // namespace granpack::ls
