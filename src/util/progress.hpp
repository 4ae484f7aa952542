// Progress for long runs: on a terminal, a single self-overwriting stderr line with rate and ETA at most a few
// times per second; otherwise (nohup, SLURM, a pipe) one "progress: ..." record every period, so a run of
// hours can be followed in its log; --quiet: nothing. Cheap enough to call from hot loops.
#pragma once
#include <chrono>
#include <string>

namespace granpack {

class Options;

struct ProgressSettings {
  bool quiet = false;
  double period_seconds = 60;  // between records when stderr is not a terminal
};

// Declares --progress S and --quiet on a command, and reads them back.
void declare_progress_options(Options& o);
ProgressSettings progress_settings(const Options& o);

class Progress {
 public:
  explicit Progress(std::string label, ProgressSettings settings = {});
  ~Progress();  // ends the terminal line if anything was shown

  bool enabled() const { return mode_ != Mode::kOff; }
  // fraction in [0,1] (ETA = elapsed (1 - f) / f) or < 0 if unknown; detail is appended as is.
  void update(double fraction, const std::string& detail);
  // The same with the remaining time estimated by the caller (< 0: unknown).
  void update_eta(double eta_seconds, const std::string& detail);
  double elapsed_seconds() const;

 private:
  enum class Mode { kOff, kTerminal, kRecords };
  std::string label_;
  Mode mode_;
  double period_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace granpack
