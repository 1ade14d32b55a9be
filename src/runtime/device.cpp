// The words of the control modes.
#include "bioaware/runtime/device.hpp"

namespace bioaware::runtime {

const char* toString(ControlMode m) {
  switch (m) {
    case ControlMode::Stiffness: return "stiffness";
    case ControlMode::Fa: return "fa";
    case ControlMode::Manual: return "manual";
  }
  return "?";
}

}  // namespace bioaware::runtime
