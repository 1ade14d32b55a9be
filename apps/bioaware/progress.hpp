// Progress of a long simulation on stderr: silent for a run that ends within a second, then
// a line that rewrites itself on a terminal, or a line every 10 % into a log file.
#pragma once

#include <chrono>
#include <string>

namespace bioaware::cli {

class Progress {
 public:
  /// `label` starts every line ("impedance simulate").
  explicit Progress(std::string label);
  ~Progress();  ///< ends a terminal's rewritten line
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// The fraction done, 0..1; prints at most 4 times a second (terminal) or every 10 %.
  void operator()(double fraction);

 private:
  using Clock = std::chrono::steady_clock;
  std::string label_;
  Clock::time_point start_, last_;
  bool tty_ = false, shown_ = false;
  int last_decile_ = -1;
};

}  // namespace bioaware::cli
