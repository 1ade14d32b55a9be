// Recorder: ring -> CSV rows (flushed every 100 rows and at the end) and column vectors
// written to a .mat file when the session ends.
#include "bioaware/server/recorder.hpp"

#include <matio.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>

#include "bioaware/core/csv.hpp"
#include "bioaware/core/error.hpp"

namespace bioaware::server {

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
  r.assign({double(s.tick), s.t, s.period * 1e3, double(s.state), double(s.mode), double(s.safety),
            double(s.presses), s.reference, s.finger_depth * 1e3, s.depth_true * 1e3, s.depth_est * 1e3,
            s.force, s.area * 1e6, s.stretch_cmd * deg, s.stretch_measured * deg, s.theta1 * deg,
            s.theta2 * deg, s.stiffness_true * 1e-3, s.frame ? 1.0 : 0.0, s.pair ? s.pair_area * 1e6 : nan,
            s.pair ? s.pair_force : nan, s.crown * 1e3, s.crown_ref * 1e3});
}

void writeMat(const std::string& path, const std::vector<std::string>& names,
              const std::vector<std::vector<double>>& columns) {
  mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, MAT_FT_MAT5);
  if (!mat) throw InputError(path, "cannot create the .mat file");
  bool ok = true;
  for (std::size_t i = 0; i < names.size() && ok; ++i) {
    size_t dims[2] = {columns[i].size(), 1};
    // matio does not write through the pointer (MAT_F_DONT_COPY_DATA off: it copies).
    matvar_t* v = Mat_VarCreate(names[i].c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                                const_cast<double*>(columns[i].data()), 0);
    ok = v && Mat_VarWrite(mat, v, MAT_COMPRESSION_NONE) == 0;
    if (v) Mat_VarFree(v);
  }
  Mat_Close(mat);
  if (!ok) throw InputError(path, "cannot write a variable of the .mat file");
}

struct Recorder::Csv {
  CsvWriter writer;
  Csv(const std::string& p) : writer(p, recordColumns(), 100) {}
};

Recorder::Recorder(DeviceLoop& loop, const std::string& dir, const std::string& stamp) : loop_(loop) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) throw InputError("--record", "cannot create directory " + showValue(dir));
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
  writeMat(mat_path_, recordColumns(), columns_);
}

}  // namespace bioaware::server
