// Progress lines on stderr for the CLI's long simulations.
#include "progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace bioaware::cli {

Progress::Progress(std::string label)
    : label_(std::move(label)), start_(Clock::now()), last_(start_), tty_(isatty(STDERR_FILENO) == 1) {}

Progress::~Progress() {
  if (tty_ && shown_) std::fprintf(stderr, "\n");
}

void Progress::operator()(double fraction) {
  const auto now = Clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (elapsed < 1.0 || !(fraction > 0.0)) return;  // a short run says nothing
  const double eta = elapsed * (1.0 - fraction) / fraction;
  if (tty_) {
    if (std::chrono::duration<double>(now - last_).count() < 0.25) return;
    std::fprintf(stderr, "\r%s: %3.0f %% (%.0f s elapsed, ~%.0f s left)  ", label_.c_str(), 100.0 * fraction, elapsed, eta);
  } else {
    const int decile = static_cast<int>(fraction * 10.0);
    if (decile <= last_decile_) return;
    last_decile_ = decile;
    std::fprintf(stderr, "%s: %.0f %% (%.0f s elapsed, ~%.0f s left)\n", label_.c_str(), 100.0 * fraction, elapsed, eta);
  }
  std::fflush(stderr);
  last_ = now;
  shown_ = true;
}

}  // namespace bioaware::cli
