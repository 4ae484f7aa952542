// What the LS driver measures and decides between cycles, apart from the engine that produces it.
//  - Reduced pressure Z = PV/(N kT) from the collision virial over a window of simulated time dt:
//      Z = 1 + sum(u |x|) / (3 N kT dt),  3 kT = <v^2> (mass 1),
//    with <v^2> taken at the end of the window, as the 2006 reference code does (its 2 E per particle). The
//    kinetic energy grows within a cycle through the growth kicks (by ~2G u per collision) and is reset to
//    <v^2> = 1 at the next rescale; the reference figures (jamming densities, the "kinetic" pressure of fast
//    rates) were measured with the end-of-cycle value, so it is used here too. At G = 0 it is the textbook
//    virial pressure, since <v^2> is then constant.
//  - A window that sums several cycles (the equilibration average): Z = 1 + sum V / (N sum <v^2>_c dt_c).
//  - Why the run stopped.
#pragma once
#include <cstdint>
#include <limits>
#include <string>

namespace granpack::ls {

class PressureWindow {
 public:
  void add(double virial, double mean_square_speed, double duration) {
    virial_ += virial;
    weight_ += mean_square_speed * duration;
    duration_ += duration;
  }
  void merge(const PressureWindow& o) {
    virial_ += o.virial_;
    weight_ += o.weight_;
    duration_ += o.duration_;
  }
  void clear() { *this = PressureWindow(); }
  double duration() const { return duration_; }
  // Z for n particles; +inf when no time passed (every event at one instant: an infinite collision rate).
  double reduced_pressure(std::size_t n) const {
    if (!(weight_ > 0)) return std::numeric_limits<double>::infinity();
    return 1.0 + virial_ / (double(n) * weight_);
  }

 private:
  double virial_ = 0, weight_ = 0, duration_ = 0;
};

enum class StopReason { kJammed, kTargetFraction, kEventLimit, kExhausted };

inline std::string stop_reason_name(StopReason r) {
  switch (r) {
    case StopReason::kJammed: return "jammed";
    case StopReason::kTargetFraction: return "target_fraction";
    case StopReason::kEventLimit: return "event_limit";
    case StopReason::kExhausted: return "no_events";
  }
  return "?";
}

}  // namespace granpack::ls
