// Progress for long runs: a single self-overwriting stderr line with rate and ETA, shown only when stderr is
// a terminal (logs stay clean), and at most a few times per second so it costs nothing in hot loops.
#pragma once
#include <chrono>
#include <string>

namespace granpack {

class Progress {
 public:
  explicit Progress(std::string label);
  ~Progress();  // ends the line if anything was shown

  bool enabled() const { return enabled_; }
  // Cheap to call often: returns at once unless ~0.25 s passed. fraction in [0,1] or <0 if unknown;
  // detail is appended as is (e.g. "phi 0.61 p 3.2e5").
  void update(double fraction, const std::string& detail);
  double elapsed_seconds() const;

 private:
  std::string label_;
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace granpack
