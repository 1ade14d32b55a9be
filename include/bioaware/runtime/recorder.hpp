// Session recording: every Sample of the device loop, drained from its ring on a thread of
// its own, to CSV (units in the column names, flushed as it goes) and to MATLAB .mat (io::writeMat).
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "bioaware/runtime/device_loop.hpp"

namespace bioaware::runtime {

/// The column names of the recording (CSV header and .mat variable names).
const std::vector<std::string>& recordColumns();
/// One Sample as a row of recordColumns() (mm, deg, N, mm^2 as the names say; NaN = none).
void sampleRow(const Sample& s, std::vector<double>& row);

class Recorder {
 public:
  /// Creates `dir` (and the CSV there, session-<stamp>.csv / .mat). Throws InputError naming
  /// "dir" when the directory cannot be created, the path when the file cannot be written.
  Recorder(DeviceLoop& loop, const std::string& dir, const std::string& stamp);
  ~Recorder();
  void start();
  /// Call after the loop thread has stopped: drains every remaining sample, closes the CSV,
  /// writes the .mat. Idempotent.
  void finish();
  std::uint64_t samples() const { return samples_.load(std::memory_order_relaxed); }
  const std::string& csvPath() const { return csv_path_; }
  const std::string& matPath() const { return mat_path_; }

 private:
  void drain();
  DeviceLoop& loop_;
  std::string csv_path_, mat_path_;
  struct Csv;
  std::unique_ptr<Csv> csv_;
  std::vector<std::vector<double>> columns_;
  std::vector<double> row_;
  std::atomic<std::uint64_t> samples_{0};
  std::atomic<bool> stop_{false};
  bool finished_ = false;
  std::thread thread_;
};

}  // namespace bioaware::runtime
