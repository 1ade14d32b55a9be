// What one component did under one injected fault: survived or not, and the evidence
// (recovery time, final status, commands), the cells of the fault matrix (docs/faults.md).
#pragma once

#include <string>
#include <vector>

#include "bioaware/core/fault_plan.hpp"

namespace bioaware::faults {

struct FaultOutcome {
  std::string component;
  FaultKind fault = FaultKind::Drop;
  bool survived = false;
  std::string status;       ///< what the component reported (its status word, or "ok")
  std::string detail;       ///< the evidence in words (for the matrix)
  double recovery_s = 0.0;  ///< observers: time after the fault's end until back in the band
};

/// Faults injected x components survived, as a text table (rows: components, columns: faults).
std::string matrixTable(const std::vector<FaultOutcome>& outcomes);

}  // namespace bioaware::faults
