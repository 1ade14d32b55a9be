// The list of reproduction sections, in the order of the thesis's chapters.
#include "bioaware/reproduce/sections.hpp"

namespace bioaware::reproduce {

const std::vector<Section>& sections() {
  static const std::vector<Section> all = {
      kinematicsSection(),     // ch. 1
      graspSection(),          // ch. 1.5.2, ch. 2
      impedanceSection(),      // ch. 3
      softnessSection(),       // ch. 4-5
      psychophysicsSection(),  // ch. 4.2-4.3
      ftsenseSection(),        // ch. 6
  };
  return all;
}

}  // namespace bioaware::reproduce
