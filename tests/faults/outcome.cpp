// The fault matrix as text.
#include "outcome.hpp"

#include <algorithm>
#include <iomanip>
#include <map>
#include <sstream>

namespace bioaware::faults {

std::string matrixTable(const std::vector<FaultOutcome>& outcomes) {
  std::vector<std::string> components;
  std::map<std::pair<std::string, int>, const FaultOutcome*> cell;
  for (const auto& o : outcomes) {
    if (std::find(components.begin(), components.end(), o.component) == components.end()) components.push_back(o.component);
    cell[{o.component, int(o.fault)}] = &o;
  }
  std::size_t width = 9;
  for (const auto& c : components) width = std::max(width, c.size());
  std::ostringstream s;
  s << std::left << "| " << std::setw(int(width)) << "component" << " |";
  for (FaultKind k : allFaultKinds()) s << ' ' << toString(k) << " |";
  s << "\n|" << std::string(width + 2, '-') << '|';
  for (FaultKind k : allFaultKinds()) s << std::string(std::string(toString(k)).size() + 2, '-') << '|';
  s << '\n';
  for (const auto& c : components) {
    s << "| " << std::setw(int(width)) << c << " |";
    for (FaultKind k : allFaultKinds()) {
      const auto it = cell.find({c, int(k)});
      const char* mark = it == cell.end() ? "-" : (it->second->survived ? "yes" : "NO");
      s << ' ' << std::setw(int(std::string(toString(k)).size())) << mark << " |";
    }
    s << '\n';
  }
  return s.str();
}

}  // namespace bioaware::faults
