// The PISA/IIT SoftHand model of models/hands/, loaded once for the grasp tests that use it
// (test_softhand, test_softhand_grasp, test_closure_controller).
#pragma once

#include <string>

#include "bioaware/grasp/softhand.hpp"

namespace bioaware::test {

inline std::string softHandModelPath() {
  return std::string(BIOAWARE_SOURCE_DIR) + "/models/hands/pisa_iit_softhand.yaml";
}

inline const grasp::SoftHandModel& softHandModel() {
  static const grasp::SoftHandModel m = grasp::loadSoftHand(softHandModelPath());
  return m;
}

}  // namespace bioaware::test
