// Recorder: ring -> CSV rows (flushed every 100 rows and at the end) and .mat segments written
// as the session goes, concatenated into one .mat when it ends.
#include "bioaware/runtime/recorder.hpp"

#include <chrono>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>

#include "bioaware/core/csv.hpp"
#include "bioaware/core/error.hpp"
#include "bioaware/io/mat_file.hpp"

namespace bioaware::runtime {

const std::vector<std::string>& recordColumns() {
  static const std::vector<std::string> c = {
      "tick", "t_s", "period_ms", "state", "mode", "safety", "presses", "reference_SI",
      "finger_depth_mm", "depth_true_mm", "depth_est_mm", "force_N", "area_mm2",
      "stretch_cmd_deg", "stretch_measured_deg", "motor1_deg", "motor2_deg",
      "stiffness_true_N_per_mm", "frame", "pair_area_mm2", "pair_force_N", "crown_mm", "crown_ref_mm"};
  return c;
}

void sampleRow(const Sample& s, std::vector<double>& r) {
  constexpr double deg = 180.0 / std::numbers::pi;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  r.assign({double(s.tick), s.t_s, s.period_s * 1e3, double(s.state), double(s.mode), double(s.safety),
            double(s.presses), s.reference_SI, s.finger_depth_m * 1e3, s.depth_true_m * 1e3, s.depth_est_m * 1e3,
            s.force_N, s.area_m2 * 1e6, s.stretch_cmd_rad * deg, s.stretch_measured_rad * deg, s.theta1_rad * deg,
            s.theta2_rad * deg, s.stiffness_true_N_per_m * 1e-3, s.frame ? 1.0 : 0.0, s.pair ? s.pair_area_m2 * 1e6 : nan,
            s.pair ? s.pair_force_N : nan, s.crown_m * 1e3, s.crown_ref_m * 1e3});
}

struct Recorder::Csv {
  CsvWriter writer;
  Csv(const std::string& p) : writer(p, recordColumns(), 100) {}
};

Recorder::Recorder(DeviceLoop& loop, const std::string& dir, const std::string& stamp, std::size_t segment_samples,
                   double max_bytes)
    : loop_(loop), segment_samples_(segment_samples), max_bytes_(max_bytes) {
  if (segment_samples_ < 1) throw InputError("segment_samples", "must be at least 1");
  if (!(max_bytes_ >= 0.0 && std::isfinite(max_bytes_))) throw InputError("max_bytes", "must be >= 0, got " + showValue(max_bytes_));
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) throw InputError("dir", "cannot create directory " + showValue(dir));
  csv_path_ = (std::filesystem::path(dir) / ("session-" + stamp + ".csv")).string();
  mat_path_ = (std::filesystem::path(dir) / ("session-" + stamp + ".mat")).string();
  csv_ = std::make_unique<Csv>(csv_path_);
  part_prefix_ = (std::filesystem::path(dir) / ("session-" + stamp + ".part-")).string();
  columns_.resize(recordColumns().size());
  for (auto& c : columns_) c.reserve(segment_samples_);
}

Recorder::~Recorder() {
  try {
    finish();
  } catch (...) {
  }
}

void Recorder::start() {
  thread_ = std::thread([this] {
    while (!stop_.load(std::memory_order_acquire)) {
      drain();
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  });
}

double Recorder::bytes() const {
  std::error_code ec;
  const auto csv = std::filesystem::file_size(csv_path_, ec);
  // The .mat holds one double per column and sample (MAT 5, uncompressed), plus its headers.
  return (ec ? 0.0 : double(csv)) + double(samples()) * double(recordColumns().size()) * sizeof(double);
}

void Recorder::add(const Sample& s) {
  if (capped_.load(std::memory_order_relaxed)) {
    skipped_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  sampleRow(s, row_);
  csv_->writer.row(row_);
  for (std::size_t i = 0; i < row_.size(); ++i) columns_[i].push_back(row_[i]);
  const std::uint64_t n = samples_.fetch_add(1, std::memory_order_relaxed) + 1;
  if (columns_[0].size() >= segment_samples_) writeSegment();
  if (max_bytes_ > 0.0 && n % 100 == 0 && bytes() >= max_bytes_) capped_.store(true, std::memory_order_relaxed);
}

void Recorder::writeSegment() {
  char number[16];
  std::snprintf(number, sizeof number, "%04zu", parts_.size() + 1);
  const std::string part = part_prefix_ + number + ".mat";
  io::writeMat(part + ".tmp", recordColumns(), columns_);
  std::filesystem::rename(part + ".tmp", part);  // a part on disk is always a whole file
  parts_.push_back(part);
  for (auto& c : columns_) c.clear();  // capacity kept: the next segment allocates nothing
}

void Recorder::drain() {
  Sample s;
  while (loop_.popRecord(s)) add(s);
}

void Recorder::finish() {
  if (finished_) return;
  finished_ = true;
  stop_.store(true, std::memory_order_release);
  if (thread_.joinable()) thread_.join();
  drain();  // what the loop pushed after the thread's last pass
  csv_->writer.flush();
  csv_.reset();  // closes the file
  if (!columns_[0].empty() || parts_.empty()) writeSegment();
  io::concatenateMat(parts_, mat_path_, recordColumns());
  for (const std::string& part : parts_) std::filesystem::remove(part);
}

}  // namespace bioaware::runtime
