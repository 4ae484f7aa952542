#include "util/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

#include "util/error.hpp"
#include "util/options.hpp"

namespace granpack {

void declare_progress_options(Options& o) {
  o.value("--progress", "S", "when stderr is not a terminal, a 'progress:' line every S seconds (default 60)")
      .flag("--quiet", "no progress line or record (warnings and errors still print)");
}

ProgressSettings progress_settings(const Options& o) {
  ProgressSettings s;
  s.quiet = o.has("--quiet");
  s.period_seconds = o.get_double("--progress", 60.0);
  if (!(s.period_seconds > 0)) throw UsageError("--progress must be positive");
  if (s.quiet && o.has("--progress")) throw UsageError("give --progress or --quiet, not both");
  return s;
}

Progress::Progress(std::string label, ProgressSettings settings)
    : label_(std::move(label)),
      mode_(settings.quiet ? Mode::kOff : ::isatty(STDERR_FILENO) == 1 ? Mode::kTerminal : Mode::kRecords),
      period_(settings.period_seconds), start_(std::chrono::steady_clock::now()), last_(start_) {}

Progress::~Progress() {
  if (shown_ && mode_ == Mode::kTerminal) std::fputc('\n', stderr);
}

double Progress::elapsed_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::update(double fraction, const std::string& detail) {
  if (mode_ == Mode::kOff) return;
  const double t = elapsed_seconds();
  update_eta(fraction > 1e-6 && fraction <= 1.0 ? t * (1.0 - fraction) / fraction : -1.0, detail);
}

void Progress::update_eta(double eta_seconds, const std::string& detail) {
  if (mode_ == Mode::kOff) return;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (since < (mode_ == Mode::kTerminal ? 0.25 : period_)) return;
  last_ = now;
  const double t = std::chrono::duration<double>(now - start_).count();
  char eta[64] = "";
  const bool known = eta_seconds >= 0 && std::isfinite(eta_seconds);
  if (mode_ == Mode::kTerminal) {
    if (known) std::snprintf(eta, sizeof eta, " ETA %.0fs", eta_seconds);
    std::fprintf(stderr, "\r%s: %s [%.0fs%s]\033[K", label_.c_str(), detail.c_str(), t, eta);
  } else {
    if (known) std::snprintf(eta, sizeof eta, " eta %.0fs", eta_seconds);
    std::fprintf(stderr, "progress: %s elapsed %.0fs %s%s\n", label_.c_str(), t, detail.c_str(), eta);
  }
  std::fflush(stderr);
  shown_ = true;
}

}  // namespace granpack
