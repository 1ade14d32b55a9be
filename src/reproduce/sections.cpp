// The list of reproduction sections, in the order of the thesis's chapters.
#include "bioaware/reproduce/sections.hpp"

namespace bioaware::reproduce {

const std::vector<Section>& sections() {
  static const std::vector<Section> all = {
      kinematicsSection(),
      graspSection(),
  };
  return all;
}

}  // namespace bioaware::reproduce
