#include "util/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace granpack {

Progress::Progress(std::string label)
    : label_(std::move(label)), enabled_(::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

Progress::~Progress() {
  if (shown_) std::fputc('\n', stderr);
}

double Progress::elapsed_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::update(double fraction, const std::string& detail) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::milliseconds(250)) return;
  last_ = now;
  const double t = std::chrono::duration<double>(now - start_).count();
  char eta[64] = "";
  if (fraction > 1e-6 && fraction <= 1.0) std::snprintf(eta, sizeof eta, " ETA %.0fs", t * (1.0 - fraction) / fraction);
  std::fprintf(stderr, "\r%s: %s [%.0fs%s]\033[K", label_.c_str(), detail.c_str(), t, eta);
  std::fflush(stderr);
  shown_ = true;
}

}  // namespace granpack
