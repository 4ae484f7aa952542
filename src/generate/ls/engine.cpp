#include "generate/ls/engine.hpp"

#include <cmath>
#include <stdexcept>

#include "generate/ls/collision_law.hpp"
#include "generate/ls/pair_prediction.hpp"

namespace granpack::ls {

namespace {

// Image codes: (mx + 1) + 3 (my + 1) + 9 (mz + 1) for offsets m in {-1, 0, 1}^3 box sides.
constexpr std::uint8_t image_code(int mx, int my, int mz) { return std::uint8_t((mx + 1) + 3 * (my + 1) + 9 * (mz + 1)); }
inline void image_offset(std::uint8_t code, double m[3]) {
  m[0] = double(code % 3) - 1.0;
  m[1] = double((code / 3) % 3) - 1.0;
  m[2] = double(code / 9) - 1.0;
}
constexpr std::uint8_t opposite_image(std::uint8_t code) { return std::uint8_t(26 - code); }

}  // namespace

template <class Calendar>
Engine<Calendar>::Engine(const std::vector<Vec3>& positions, const std::vector<Vec3>& velocities, double radius,
                         double growth_rate, int cells_per_side)
    : body_(positions.size()), event_(positions.size()), cell_(positions.size()), coord_(positions.size()),
      original_(positions.size()), slot_(positions.size()), cells_(cells_per_side, positions.size()), r0_(radius),
      growth_rate_(growth_rate) {
  if (positions.size() != velocities.size() || positions.size() < 2 || positions.size() >= (1u << 31))
    throw std::logic_error("Engine: need matching positions and velocities, 2 <= n < 2^31");
  for (std::size_t i = 0; i < positions.size(); ++i) {
    Body& b = body_[i];
    for (int k = 0; k < 3; ++k) {
      if (!(positions[i][k] >= 0.0 && positions[i][k] < 1.0)) throw std::logic_error("Engine: position outside [0,1)");
      b.x[k] = positions[i][k];
      b.v[k] = velocities[i][k];
      coord_[i][k] = std::int16_t(cells_.coordinate(b.x[k]));
    }
    b.t = 0;
    b.event_time = 0;
    cell_[i] = cells_.index(coord_[i][0], coord_[i][1], coord_[i][2]);
    original_[i] = slot_[i] = std::uint32_t(i);
  }
  predict_all();
}

template <class Calendar>
void Engine<Calendar>::reorder_by_cell() {
  const std::size_t n = body_.size();
  std::vector<std::uint32_t> start(cells_.cell_count() + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++start[cell_[i] + 1];
  for (std::size_t c = 0; c + 1 < start.size(); ++c) start[c + 1] += start[c];
  std::vector<std::uint32_t> order(n);  // new index -> old index
  for (std::uint32_t i = 0; i < n; ++i) order[start[cell_[i]]++] = i;
  std::vector<Body> body(n);
  std::vector<std::uint32_t> cell(n), original(n);
  std::vector<std::array<std::int16_t, 3>> coord(n);
  for (std::size_t k = 0; k < n; ++k) {
    body[k] = body_[order[k]];
    cell[k] = cell_[order[k]];
    coord[k] = coord_[order[k]];
    original[k] = original_[order[k]];
    slot_[original[k]] = std::uint32_t(k);
  }
  body_.swap(body);
  cell_.swap(cell);
  coord_.swap(coord);
  original_.swap(original);
  cells_.clear();
  for (std::uint32_t k = 0; k < n; ++k) cells_.insert(k, cell_[k]);
}

template <class Calendar>
void Engine<Calendar>::advance(std::uint32_t i) {
  Body& b = body_[i];
  const double dt = now_ - b.t;
  for (int k = 0; k < 3; ++k) b.x[k] += b.v[k] * dt;
  b.t = now_;
}

template <class Calendar>
void Engine<Calendar>::schedule(std::uint32_t i, double t, EventKind kind, std::uint32_t partner, std::uint8_t code) {
  event_[i] = {partner, kind, code};
  body_[i].event_time = t;
  calendar_.update(i, t);
}

template <class Calendar>
void Engine<Calendar>::predict(std::uint32_t i) {
  const Body& bi = body_[i];
  const double t0 = now_;
  const double dti = t0 - bi.t;
  const double xi[3] = {bi.x[0] + bi.v[0] * dti, bi.x[1] + bi.v[1] * dti, bi.x[2] + bi.v[2] * dti};
  const double w = cells_.width();
  const int n = cells_.per_side();
  const auto& ci = coord_[i];

  // Transfer: the first face of the own cell that the centre reaches.
  double best = kNever;
  std::uint8_t face = 0;
  for (int k = 0; k < 3; ++k) {
    double tk;
    if (bi.v[k] > 0) {
      tk = (double(ci[k] + 1) * w - xi[k]) / bi.v[k];
    } else if (bi.v[k] < 0) {
      tk = (double(ci[k]) * w - xi[k]) / bi.v[k];
    } else {
      continue;
    }
    if (tk < best) {
      best = tk;
      face = std::uint8_t(2 * k + (bi.v[k] > 0 ? 1 : 0));
    }
  }
  if (best < 0) best = 0;  // a centre a rounding error past its face: cross now
  const double transfer_time = t0 + best;

  // Collisions with the particles of the 27 neighbour cells (and their images).
  const double sigma = 2.0 * (r0_ + growth_rate_ * t0);
  const double rate = 2.0 * growth_rate_;
  double best_collision = transfer_time;  // a collision wins only if strictly earlier, as in the reference
  std::uint32_t partner = 0;
  std::uint8_t image = 0;
  bool found = false;
  for (int dz = -1; dz <= 1; ++dz) {
    int cz = ci[2] + dz;
    const int mz = cz < 0 ? -1 : (cz >= n ? 1 : 0);
    cz -= mz * n;
    for (int dy = -1; dy <= 1; ++dy) {
      int cy = ci[1] + dy;
      const int my = cy < 0 ? -1 : (cy >= n ? 1 : 0);
      cy -= my * n;
      for (int dx = -1; dx <= 1; ++dx) {
        int cx = ci[0] + dx;
        const int mx = cx < 0 ? -1 : (cx >= n ? 1 : 0);
        cx -= mx * n;
        const std::uint32_t cell = cells_.index(cx, cy, cz);
        const std::uint32_t* members = cells_.members(cell);
        const std::uint32_t count = cells_.count(cell);
        for (std::uint32_t s = 0; s < count; ++s) {
          const std::uint32_t j = members[s];
          if (j == i) continue;
          const Body& bj = body_[j];
          const double dtj = t0 - bj.t;
          const double rx = xi[0] - (bj.x[0] + bj.v[0] * dtj + mx);
          const double ry = xi[1] - (bj.x[1] + bj.v[1] * dtj + my);
          const double rz = xi[2] - (bj.x[2] + bj.v[2] * dtj + mz);
          const double vx = bi.v[0] - bj.v[0], vy = bi.v[1] - bj.v[1], vz = bi.v[2] - bj.v[2];
          const double b = rx * vx + ry * vy + rz * vz - sigma * rate;
          const double a = vx * vx + vy * vy + vz * vz - rate * rate;
          if (b >= 0.0 && a >= 0.0) continue;  // opening for ever
          const double c = rx * rx + ry * ry + rz * rz - sigma * sigma;
          const double t = t0 + first_contact_time(a, b, c);
          if (t < best_collision && t < bj.event_time) {
            best_collision = t;
            partner = j;
            image = image_code(mx, my, mz);
            found = true;
          }
        }
      }
    }
  }

  if (found) {
    // Steal j: its old partner (if any, and not i) is left with a check at its old time.
    PendingEvent& ej = event_[partner];
    if (ej.kind == EventKind::kCollision && ej.partner != i) event_[ej.partner].kind = EventKind::kCheck;
    schedule(partner, best_collision, EventKind::kCollision, i, opposite_image(image));
    schedule(i, best_collision, EventKind::kCollision, partner, image);
  } else if (transfer_time < kNever) {
    schedule(i, transfer_time, EventKind::kTransfer, 0, face);
  } else {
    schedule(i, kNever, EventKind::kNone, 0, 0);
  }
}

template <class Calendar>
void Engine<Calendar>::process_collision(std::uint32_t i, CycleReport& report) {
  const std::uint32_t j = event_[i].partner;
  double m[3];
  image_offset(event_[i].code, m);
  advance(i);
  advance(j);
  Body& bi = body_[i];
  Body& bj = body_[j];
  double r[3];
  for (int k = 0; k < 3; ++k) r[k] = bi.x[k] - (bj.x[k] + m[k]);
  const double dist = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  double nrm[3];
  for (int k = 0; k < 3; ++k) nrm[k] = r[k] / dist;
  const double w = (bi.v[0] - bj.v[0]) * nrm[0] + (bi.v[1] - bj.v[1]) * nrm[1] + (bi.v[2] - bj.v[2]) * nrm[2];
  const CollisionOutcome out = collision_outcome(w, dist, 2.0 * radius(), growth_rate_);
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
  event_[j].kind = EventKind::kCheck;
  predict(i);
  predict(j);
}

template <class Calendar>
void Engine<Calendar>::process_transfer(std::uint32_t i) {
  advance(i);
  const int axis = event_[i].code / 2;
  const bool up = event_[i].code % 2 == 1;
  const int n = cells_.per_side();
  int c = coord_[i][axis] + (up ? 1 : -1);
  if (c == n) {
    c = 0;
    body_[i].x[axis] -= 1.0;
  } else if (c < 0) {
    c = n - 1;
    body_[i].x[axis] += 1.0;
  }
  cells_.remove(i, cell_[i]);
  coord_[i][axis] = std::int16_t(c);
  cell_[i] = cells_.index(coord_[i][0], coord_[i][1], coord_[i][2]);
  cells_.insert(i, cell_[i]);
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
    const double t = calendar_.top_time();
    if (t > horizon) {
      now_ = horizon;
      report.reached_horizon = true;
      break;
    }
    if (event_[i].kind == EventKind::kNone) {
      report.exhausted = true;
      break;
    }
    now_ = t;
    switch (event_[i].kind) {
      case EventKind::kCollision: process_collision(i, report); break;
      case EventKind::kTransfer: process_transfer(i); break;
      case EventKind::kCheck:
        ++counters_.orphan_checks;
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
    event_[i] = {0, EventKind::kCheck, 0};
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
  Vec3 x;
  for (int k = 0; k < 3; ++k) {
    double y = b.x[k] + b.v[k] * (now_ - b.t);
    y -= std::floor(y);
    if (y >= 1.0) y = 0.0;
    x[k] = y;
  }
  return x;
}

template <class Calendar>
double Engine<Calendar>::min_distance() const {
  const int n = cells_.per_side();
  double best2 = kNever;
  for (std::uint32_t i = 0; i < body_.size(); ++i) {
    const Body& bi = body_[i];
    const double dti = now_ - bi.t;
    const double xi[3] = {bi.x[0] + bi.v[0] * dti, bi.x[1] + bi.v[1] * dti, bi.x[2] + bi.v[2] * dti};
    const auto& ci = coord_[i];
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          int c[3] = {ci[0] + dx, ci[1] + dy, ci[2] + dz};
          double m[3];
          for (int k = 0; k < 3; ++k) {
            m[k] = c[k] < 0 ? -1.0 : (c[k] >= n ? 1.0 : 0.0);
            c[k] -= int(m[k]) * n;
          }
          const std::uint32_t cell = cells_.index(c[0], c[1], c[2]);
          for (std::uint32_t s = 0; s < cells_.count(cell); ++s) {
            const std::uint32_t j = cells_.members(cell)[s];
            if (j == i) continue;
            const Body& bj = body_[j];
            const double dtj = now_ - bj.t;
            double d2 = 0;
            for (int k = 0; k < 3; ++k) {
              const double d = xi[k] - (bj.x[k] + bj.v[k] * dtj + m[k]);
              d2 += d * d;
            }
            if (d2 < best2) best2 = d2;
          }
        }
  }
  return std::sqrt(best2);
}

template class Engine<BinaryHeapCalendar>;
template class Engine<TournamentCalendar>;

}  // namespace granpack::ls
