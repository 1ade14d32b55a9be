// Calibration datasets: CSV reading/writing with checked fields, and the simulated rig.
#include "bioaware/ftsense/calibration_data.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "bioaware/core/csv.hpp"
#include "bioaware/core/error.hpp"

namespace bioaware::ftsense {
namespace {

const char* kAxisNames[6] = {"fx_N", "fy_N", "fz_N", "tx_Nm", "ty_Nm", "tz_Nm"};

std::string gaugeName(int i) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "g%02d", i + 1);
  return buf;
}

std::string facesText(const std::vector<int>& faces) {
  if (faces.empty()) return "0";
  std::string s;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    if (i) s.push_back('+');
    s.push_back(static_cast<char>('0' + faces[i]));
  }
  return s;
}

std::vector<int> parseFaces(const std::string& text, const std::string& where) {
  std::vector<int> faces;
  if (text == "0" || text == "none") return faces;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, '+')) {
    if (part.size() != 1 || part[0] < '1' || part[0] > '6') {
      throw InputError(where, "expected faces 1..6 such as '3' or '1+3' (or '0' for none), got " + showValue(text));
    }
    faces.push_back(part[0] - '0');
  }
  if (faces.empty()) throw InputError(where, "empty; use '0' for an unloaded sample");
  return faces;
}

}  // namespace

void CalibrationDataset::append(const CalibrationDataset& other) {
  const Eigen::Index n = static_cast<Eigen::Index>(samples()), m = static_cast<Eigen::Index>(other.samples());
  Eigen::MatrixXd W2(kAxes, n + m), S2(kAxes, n + m);
  if (n) W2.leftCols(n) = W, S2.leftCols(n) = S;
  if (m) W2.rightCols(m) = other.W, S2.rightCols(m) = other.S;
  W = std::move(W2);
  S = std::move(S2);
  loaded.insert(loaded.end(), other.loaded.begin(), other.loaded.end());
}

std::vector<std::string> datasetColumns() {
  std::vector<std::string> cols{"loaded_face"};
  for (int f = 1; f <= kFaces; ++f) {
    for (const char* a : kAxisNames) {
      std::string name = "f";
      name.push_back(static_cast<char>('0' + f));
      name.push_back('_');
      name.append(a);
      cols.push_back(name);
    }
  }
  for (int g = 0; g < kAxes; ++g) cols.push_back(gaugeName(g));
  return cols;
}

namespace {
CalibrationDataset fromTable(const CsvTable& t) {
  const std::vector<std::string> cols = datasetColumns();
  std::vector<std::size_t> idx;
  for (const auto& c : cols) idx.push_back(t.column(c));
  CalibrationDataset d;
  const Eigen::Index n = static_cast<Eigen::Index>(t.rows());
  d.W.resize(kAxes, n);
  d.S.resize(kAxes, n);
  for (std::size_t r = 0; r < t.rows(); ++r) {
    d.loaded.push_back(parseFaces(t.text(r, idx[0]),
                                  t.source() + ":" + std::to_string(t.line(r)) + ": column 'loaded_face'"));
    for (int k = 0; k < kAxes; ++k) {
      d.W(k, static_cast<Eigen::Index>(r)) = t.number(r, idx[1 + k]);
      d.S(k, static_cast<Eigen::Index>(r)) = t.number(r, idx[1 + kAxes + k]);
    }
  }
  return d;
}
}  // namespace

CalibrationDataset readDataset(const std::string& path) { return fromTable(CsvTable::read(path)); }

CalibrationDataset parseDataset(const std::string& text, const std::string& source) {
  return fromTable(CsvTable::parse(text, source));
}

void writeDataset(const CalibrationDataset& data, const std::string& path) {
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw InputError(path, "cannot open the file for writing");
  out.precision(17);
  const auto cols = datasetColumns();
  for (std::size_t i = 0; i < cols.size(); ++i) out << (i ? "," : "") << cols[i];
  out << '\n';
  for (std::size_t r = 0; r < data.samples(); ++r) {
    const auto c = static_cast<Eigen::Index>(r);
    out << facesText(data.loaded[r]);
    for (int k = 0; k < kAxes; ++k) out << ',' << data.W(k, c);
    for (int k = 0; k < kAxes; ++k) out << ',' << data.S(k, c);
    out << '\n';
  }
  if (!out) throw InputError(path, "write failed");
}

Eigen::VectorXd faceWrenches(const SensorModel& model, const std::vector<int>& faces,
                             const std::vector<Vector6d>& applied, Flange flange, int flange_face) {
  Eigen::VectorXd w = Eigen::VectorXd::Zero(kAxes);
  const Pose& flangePose = model.faces[flange_face - 1];
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const int f = faces[i];
    w.segment<6>(6 * (f - 1)) += applied[i];
    if (flange == Flange::Face && f != flange_face) {
      // The flange face holds the object: it carries the reaction, -W_j moved to its frame.
      w.segment<6>(6 * (flange_face - 1)) -= transformWrench(model.faces[f - 1], flangePose, applied[i]);
    }
  }
  return w;
}

CalibrationDataset simulateRig(const SensorModel& model, const std::vector<std::vector<int>>& face_sets,
                               int per_set, double load_fraction, Flange flange, int flange_face,
                               std::mt19937_64& rng) {
  for (std::size_t i = 0; i < face_sets.size(); ++i) {
    if (face_sets[i].empty()) throw InputError("face_sets[" + std::to_string(i) + "]", "empty face set");
    for (int f : face_sets[i]) {
      if (f < 1 || f > kFaces) {
        throw InputError("face_sets[" + std::to_string(i) + "]", "faces are 1..6, got " + std::to_string(f));
      }
      if (flange == Flange::Frame && f == flange_face) {
        throw InputError("face_sets[" + std::to_string(i) + "]",
                         "face " + std::to_string(f) + " is covered by flange 1 and cannot be loaded");
      }
    }
  }
  if (face_sets.empty()) throw InputError("face_sets", "no face set given");
  if (flange_face < 1 || flange_face > kFaces) {
    throw InputError("flange_face", "must be a face 1..6, got " + std::to_string(flange_face));
  }
  if (!(load_fraction > 0.0 && load_fraction <= 1.0)) {
    throw InputError("load_fraction", "must be in (0, 1], got " + showValue(load_fraction));
  }
  if (per_set < 1) throw InputError("per_set", "must be >= 1, got " + std::to_string(per_set));
  // Refused before anything is allocated: the dataset holds W and S (2 x 36 doubles) and the
  // loaded faces of every sample, about kRigBytesPerSample bytes.
  const long long total_samples = static_cast<long long>(face_sets.size()) * per_set;
  if (total_samples > kMaxRigSamples) {
    throw InputError("per_set", std::to_string(per_set) + " wrenches x " + std::to_string(face_sets.size()) +
                                    " face sets = " + std::to_string(total_samples) + " samples would need about " +
                                    std::to_string(total_samples * kRigBytesPerSample / 1000000) +
                                    " MB; the rig's memory budget is " + std::to_string(kMaxRigSamples) +
                                    " samples (about " + std::to_string(kMaxRigSamples * kRigBytesPerSample / 1000000) +
                                    " MB)");
  }
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> n(0.0, 1.0);
  CalibrationDataset d;
  const Eigen::Index total = static_cast<Eigen::Index>(total_samples);
  d.W.resize(kAxes, total);
  d.S.resize(kAxes, total);
  d.loaded.reserve(static_cast<std::size_t>(total));
  Eigen::Index col = 0;
  for (const auto& faces : face_sets) {
    for (int k = 0; k < per_set; ++k, ++col) {
      std::vector<Vector6d> applied, reference;
      for (std::size_t i = 0; i < faces.size(); ++i) {
        Vector6d w, r;
        for (int a = 0; a < 6; ++a) {
          w[a] = load_fraction * model.full_scale[a] * u(rng);
          r[a] = w[a] + (a < 3 ? model.reference_noise_N : model.reference_noise_Nm) * n(rng);
        }
        applied.push_back(w);
        reference.push_back(r);
      }
      d.S.col(col) = gaugeReadings(model, faceWrenches(model, faces, applied, flange, flange_face), &rng);
      d.W.col(col) = faceWrenches(model, faces, reference, flange, flange_face);
      d.loaded.push_back(faces);
    }
  }
  return d;
}

}  // namespace bioaware::ftsense
