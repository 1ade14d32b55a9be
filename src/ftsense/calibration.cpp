// Least-squares calibration of the 36-axis object: (6.1)-(6.3), (6.4)-(6.8), (6.9)-(6.13).
#include "bioaware/ftsense/calibration.hpp"
#include "bioaware/ftsense/model_text.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>
#include <fstream>
#include <yaml-cpp/yaml.h>

#include "bioaware/core/error.hpp"
#include "bioaware/core/yaml.hpp"

namespace bioaware::ftsense {

const char* methodName(CalibrationMethod m) {
  switch (m) {
    case CalibrationMethod::FaceByFace: return "face-by-face";
    case CalibrationMethod::QuasiGlobal: return "quasi-global";
    case CalibrationMethod::Global: return "global";
  }
  return "?";
}

CalibrationMethod parseMethod(const std::string& name, const std::string& field) {
  for (auto m : {CalibrationMethod::FaceByFace, CalibrationMethod::QuasiGlobal, CalibrationMethod::Global}) {
    if (name == methodName(m)) return m;
  }
  throw InputError(field, "unknown method " + showValue(name) + " (face-by-face, quasi-global, global)");
}

namespace {

bool contains(const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); }

/// Numerical rank of a matrix whose rows have been scaled to comparable units.
/// (Rank-revealing QR of the transpose: cheaper than an SVD, enough for a yes/no on rank.)
int numericalRank(const Eigen::MatrixXd& M, double rel = 1e-9) {
  if (M.size() == 0) return 0;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(M.transpose());
  qr.setThreshold(rel);
  return static_cast<int>(qr.rank());
}

/// One least-squares block: rows W (m x N) from gauges S (g x N), optional offset column.
/// Returns [C b] (m x (g+1)) and updates the diagnostics with this block's conditioning.
struct Block {
  Eigen::MatrixXd C;
  Eigen::VectorXd b;
};

Block solveBlock(const Eigen::MatrixXd& W, const Eigen::MatrixXd& S, bool offsets, const std::string& what,
                 CalibrationDiagnostics& diag) {
  const Eigen::Index g = S.rows(), N = S.cols();
  const Eigen::Index unknowns = g + (offsets ? 1 : 0);
  if (N < unknowns) {
    throw InputError("data", what + ": " + std::to_string(N) + " loadings cannot determine " +
                                 std::to_string(unknowns) + " unknowns per row; apply at least " +
                                 std::to_string(unknowns) + " different wrenches");
  }
  // X = [S; 1], rows scaled to unit rms so the condition number is unit-free.
  Eigen::MatrixXd X(unknowns, N);
  X.topRows(g) = S;
  if (offsets) X.row(g).setOnes();
  Eigen::VectorXd scale(unknowns);
  for (Eigen::Index r = 0; r < unknowns; ++r) {
    const double rms = std::sqrt(X.row(r).squaredNorm() / static_cast<double>(N));
    scale[r] = rms > 0.0 ? rms : 1.0;
    X.row(r) /= scale[r];
  }
  // QR of X^T (N x unknowns); the singular values of X^T are those of its R factor, so the
  // diagnostics cost a small SVD of R only.
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X.transpose());
  const Eigen::MatrixXd R = qr.matrixR().topRows(unknowns).triangularView<Eigen::Upper>();
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(R).singularValues();
  int rank = 0;
  for (Eigen::Index i = 0; i < sv.size(); ++i) rank += sv[i] > 1e-9 * sv[0] ? 1 : 0;
  if (rank < unknowns) {
    throw InputError("data", what + ": the gauge readings span only " + std::to_string(rank) + " of " +
                                 std::to_string(unknowns) + " directions (" +
                                 (offsets ? "gauges + offset" : "gauges") +
                                 "); load the faces with more varied wrenches");
  }
  const double cond = sv[0] / sv[sv.size() - 1];
  if (cond > diag.condition) {
    diag.condition = cond;
    diag.gauge_rank = rank;
    diag.unknowns = static_cast<int>(unknowns);
  }
  if (sv.size() > diag.singular_values.size()) diag.singular_values = sv;
  // (6.2)/(6.7)/(6.12): C = W S^+; with S of full row rank S^+ = S^T (S S^T)^-1, which is
  // the least-squares solution of X^T C^T = W^T, solved by the QR.
  const Eigen::MatrixXd Ct = qr.solve(W.transpose());  // unknowns x m
  Eigen::MatrixXd Cs = Ct.transpose();
  for (Eigen::Index r = 0; r < unknowns; ++r) Cs.col(r) /= scale[r];
  Block out;
  out.C = Cs.leftCols(g);
  out.b = offsets ? Eigen::VectorXd(Cs.col(g)) : Eigen::VectorXd::Zero(W.rows());
  return out;
}

/// Refuses a face whose applied wrenches do not span its six components.
void requireExcited(const Eigen::MatrixXd& W6, const Vector6d& fs, int face, const std::string& method) {
  if (W6.cols() == 0) {
    throw InputError("data", method + ": face " + std::to_string(face) + " is never loaded" +
                                 (method == "face-by-face" ? " on its own" : "") +
                                 "; the method needs wrenches applied on it");
  }
  Eigen::MatrixXd scaled = fs.cwiseInverse().asDiagonal() * W6;
  const int r = numericalRank(scaled, 1e-6);
  if (r < 6) {
    throw InputError("data", method + ": the wrenches applied on face " + std::to_string(face) + " span only " +
                                 std::to_string(r) +
                                 " of its 6 force/torque components; apply forces and torques along every axis");
  }
}

/// Face f's 6 rows of the columns `cols` of M. Built directly: a row block of an empty
/// (36 x 0, null-data) matrix is undefined behaviour (UBSan: offset applied to a null pointer).
Eigen::MatrixXd faceColumns(const Eigen::MatrixXd& M, const std::vector<Eigen::Index>& cols, int f) {
  Eigen::MatrixXd out(6, static_cast<Eigen::Index>(cols.size()));
  for (std::size_t i = 0; i < cols.size(); ++i) {
    for (Eigen::Index r = 0; r < 6; ++r) out(r, static_cast<Eigen::Index>(i)) = M(6 * (f - 1) + r, cols[i]);
  }
  return out;
}

}  // namespace

Calibration calibrate(const CalibrationDataset& data, const CalibrationOptions& o, const Vector6d& full_scale) {
  if (data.W.rows() != kAxes || data.S.rows() != kAxes ||
      data.W.cols() != static_cast<Eigen::Index>(data.samples()) || data.S.cols() != data.W.cols()) {
    throw InputError("data", "expected 36 wrench and 36 gauge values per sample");
  }
  if (o.flange_face < 1 || o.flange_face > kFaces) {
    throw InputError("flange_face", "must be a face 1..6, got " + showValue(o.flange_face));
  }
  Calibration cal;
  cal.method = o.method;
  cal.full_scale = full_scale;
  cal.flange_face = o.flange_face;
  cal.C = Eigen::MatrixXd::Zero(kAxes, kAxes);
  cal.bias = Eigen::VectorXd::Zero(kAxes);
  auto& diag = cal.diagnostics;
  diag.samples = static_cast<int>(data.samples());
  diag.samples_per_face.assign(kFaces, 0);
  for (const auto& l : data.loaded) {
    for (int f : l) ++diag.samples_per_face[f - 1];
  }
  const std::string method = methodName(o.method);
  std::vector<int> fittedFaces;

  if (o.method == CalibrationMethod::FaceByFace) {
    // (6.1)-(6.3): per face i, C_i = W_i S_i^+ from the samples where only face i is loaded.
    for (int f = 1; f <= kFaces; ++f) {
      std::vector<Eigen::Index> cols;
      for (std::size_t k = 0; k < data.samples(); ++k) {
        if (data.loaded[k].size() == 1 && data.loaded[k][0] == f) cols.push_back(static_cast<Eigen::Index>(k));
      }
      const Eigen::MatrixXd W = faceColumns(data.W, cols, f);
      requireExcited(W, full_scale, f, method);
      const Eigen::MatrixXd S = faceColumns(data.S, cols, f);
      const Block b = solveBlock(W, S, o.estimate_offsets, method + ", face " + std::to_string(f), diag);
      cal.C.block<6, 6>(6 * (f - 1), 6 * (f - 1)) = b.C;
      cal.bias.segment<6>(6 * (f - 1)) = b.b;
      fittedFaces.push_back(f);
    }
  } else {
    // (6.4)-(6.8) quasi-global: the rows of the five accessible faces from all 36 gauges;
    // (6.9)-(6.13) global: all 36 rows (the flange face's row block holds its reactions).
    for (int f = 1; f <= kFaces; ++f) {
      if (o.method == CalibrationMethod::QuasiGlobal && f == o.flange_face) continue;
      std::vector<Eigen::Index> cols;
      for (std::size_t k = 0; k < data.samples(); ++k) {
        if (contains(data.loaded[k], f)) cols.push_back(static_cast<Eigen::Index>(k));
      }
      requireExcited(faceColumns(data.W, cols, f), full_scale, f, method);
      fittedFaces.push_back(f);
    }
    Eigen::MatrixXd W(6 * static_cast<Eigen::Index>(fittedFaces.size()), data.W.cols());
    for (std::size_t i = 0; i < fittedFaces.size(); ++i) {
      W.middleRows(6 * static_cast<Eigen::Index>(i), 6) = data.W.middleRows(6 * (fittedFaces[i] - 1), 6);
    }
    Eigen::MatrixXd Wscaled = W;
    for (Eigen::Index r = 0; r < W.rows(); ++r) Wscaled.row(r) /= full_scale[r % 6];
    const int wrank = numericalRank(Wscaled, 1e-6);
    if (wrank < W.rows()) {
      throw InputError("data", method + ": the applied wrenches span only " + std::to_string(wrank) + " of the " +
                                   std::to_string(W.rows()) +
                                   " face-wrench components; load the faces separately as well as together");
    }
    const Block b = solveBlock(W, data.S, o.estimate_offsets, method, diag);
    for (std::size_t i = 0; i < fittedFaces.size(); ++i) {
      const Eigen::Index r = 6 * (fittedFaces[i] - 1);
      cal.C.middleRows(r, 6) = b.C.middleRows(6 * static_cast<Eigen::Index>(i), 6);
      cal.bias.segment(r, 6) = b.b.segment(6 * static_cast<Eigen::Index>(i), 6);
    }
    if (o.method == CalibrationMethod::QuasiGlobal) {
      diag.notes.push_back("the rows of the flange face " + std::to_string(o.flange_face) +
                           " are zero: flange 1 makes that face inaccessible, its wrench is not estimated");
    }
  }
  if (diag.condition > 1e6) {
    diag.notes.push_back("gauge data ill-conditioned (condition " + std::to_string(diag.condition) +
                         "): some gauge directions carry only noise and cross-talk, C amplifies them");
  }
  // Fit residual over the fitted rows, % of full scale.
  double sum = 0.0;
  long count = 0;
  const Eigen::MatrixXd est = (cal.C * data.S).colwise() + cal.bias;
  for (int f : fittedFaces) {
    for (int a = 0; a < 6; ++a) {
      const Eigen::Index r = 6 * (f - 1) + a;
      for (std::size_t k = 0; k < data.samples(); ++k) {
        if (o.method == CalibrationMethod::FaceByFace &&
            !(data.loaded[k].size() == 1 && data.loaded[k][0] == f)) {
          continue;
        }
        const double e = (est(r, static_cast<Eigen::Index>(k)) - data.W(r, static_cast<Eigen::Index>(k))) / full_scale[a];
        sum += e * e;
        ++count;
      }
    }
  }
  cal.fit_rms_percent_fs = count ? 100.0 * std::sqrt(sum / static_cast<double>(count)) : 0.0;
  return cal;
}

Eigen::VectorXd estimateWrenches(const Calibration& cal, const Eigen::VectorXd& s) { return cal.C * s + cal.bias; }

Evaluation evaluate(const Calibration& cal, const CalibrationDataset& data) {
  if (data.samples() == 0) throw InputError("data", "no samples to evaluate");
  Evaluation e;
  const Eigen::MatrixXd err = ((cal.C * data.S).colwise() + cal.bias) - data.W;
  double total = 0.0;
  for (int f = 0; f < kFaces; ++f) {
    for (int a = 0; a < 6; ++a) {
      const double ms = err.row(6 * f + a).squaredNorm() / static_cast<double>(data.samples()) /
                        (cal.full_scale[a] * cal.full_scale[a]);
      e.rms_percent_fs(f, a) = 100.0 * std::sqrt(ms);
      total += ms;
    }
  }
  e.overall_rms_percent_fs = 100.0 * std::sqrt(total / kAxes);
  return e;
}

double overallRmsPercentFs(const Evaluation& e, const std::vector<int>& faces) {
  double total = 0.0;
  for (int f : faces) total += e.rms_percent_fs.row(f - 1).squaredNorm();
  return faces.empty() ? 0.0 : std::sqrt(total / (6.0 * static_cast<double>(faces.size())));
}

void saveCalibration(const Calibration& cal, const std::string& path) {
  YAML::Emitter y;
  y.SetDoublePrecision(17);
  y << YAML::BeginMap;
  y << YAML::Key << "method" << YAML::Value << methodName(cal.method);
  y << YAML::Key << "flange_face" << YAML::Value << cal.flange_face;
  y << YAML::Key << "full_scale" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (int a = 0; a < 6; ++a) y << cal.full_scale[a];
  y << YAML::EndSeq;
  y << YAML::Key << "fit_rms_percent_fs" << YAML::Value << cal.fit_rms_percent_fs;
  y << YAML::Key << "bias" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < kAxes; ++i) y << cal.bias[i];
  y << YAML::EndSeq;
  y << YAML::Key << "matrix" << YAML::Value << YAML::BeginSeq;
  for (int r = 0; r < kAxes; ++r) {
    y << YAML::Flow << YAML::BeginSeq;
    for (int c = 0; c < kAxes; ++c) y << cal.C(r, c);
    y << YAML::EndSeq;
  }
  y << YAML::EndSeq << YAML::EndMap;
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw InputError(path, "cannot open the file for writing");
  out << "# bioaware ftsense calibration: W = matrix * gauges + bias (N, N·m per face; full_scale\n"
         "# fx fy fz in N, tx ty tz in N·m). Rows/columns: face 1 fx..tz, ..., face 6.\n"
      << y.c_str() << '\n';
  if (!out) throw InputError(path, "write failed");
}

static Calibration readCalibration(const yaml::Field& root);
Calibration loadCalibration(const std::string& path) { return yaml::readWhole(yaml::loadFile(path), readCalibration); }
Calibration parseCalibration(const std::string& yaml_text, const std::string& source) {
  return yaml::readWhole(yaml::loadString(yaml_text, source), readCalibration);
}

static Calibration readCalibration(const yaml::Field& root) {
  Calibration cal;
  cal.method = parseMethod(root["method"].asString(), root["method"].path);
  cal.flange_face = root["flange_face"].asInt();
  cal.full_scale = root["full_scale"].asVector(6);
  for (int a = 0; a < 6; ++a) {
    if (!(cal.full_scale[a] > 0.0)) throw InputError(root["full_scale"][a].path, "must be > 0");
  }
  cal.fit_rms_percent_fs = root["fit_rms_percent_fs"].asNonNegative();
  cal.bias = root["bias"].asVector(kAxes);
  cal.C = root["matrix"].asMatrix(kAxes, kAxes);
  return cal;
}

}  // namespace bioaware::ftsense
