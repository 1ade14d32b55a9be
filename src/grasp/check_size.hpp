// Entry checks of the grasp functions: a matrix argument's size and finiteness, with the
// argument named in the InputError (internal header of src/grasp).
#pragma once

#include <Eigen/Core>
#include <string>

#include "bioaware/core/error.hpp"

namespace bioaware::grasp::detail {

inline void checkSize(const Eigen::MatrixXd& m, Eigen::Index rows, Eigen::Index cols, const char* name) {
  if (m.rows() != rows || m.cols() != cols) {
    throw InputError(name, "expected " + std::to_string(rows) + "x" + std::to_string(cols) + ", got " +
                               std::to_string(m.rows()) + "x" + std::to_string(m.cols()));
  }
  if (!m.allFinite()) throw InputError(name, "must be finite");
}

}  // namespace bioaware::grasp::detail
