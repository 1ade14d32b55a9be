// Recorder: ring -> CSV rows (flushed every 100 rows and at the end) and column vectors
// written to a .mat file when the session ends.
#include "bioaware/runtime/recorder.hpp"

#include <chrono>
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

Recorder::Recorder(DeviceLoop& loop, const std::string& dir, const std::string& stamp) : loop_(loop) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) throw InputError("dir", "cannot create directory " + showValue(dir));
  csv_path_ = (std::filesystem::path(dir) / ("session-" + stamp + ".csv")).string();
  mat_path_ = (std::filesystem::path(dir) / ("session-" + stamp + ".mat")).string();
  csv_ = std::make_unique<Csv>(csv_path_);
  columns_.resize(recordColumns().size());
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

void Recorder::drain() {
  Sample s;
  while (loop_.popRecord(s)) {
    sampleRow(s, row_);
    csv_->writer.row(row_);
    for (std::size_t i = 0; i < row_.size(); ++i) columns_[i].push_back(row_[i]);
    samples_.fetch_add(1, std::memory_order_relaxed);
  }
}

void Recorder::finish() {
  if (finished_) return;
  finished_ = true;
  stop_.store(true, std::memory_order_release);
  if (thread_.joinable()) thread_.join();
  drain();  // what the loop pushed after the thread's last pass
  csv_->writer.flush();
  csv_.reset();  // closes the file
  io::writeMat(mat_path_, recordColumns(), columns_);
}

}  // namespace bioaware::runtime
