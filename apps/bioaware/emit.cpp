// Printing a subcommand's result: one JSON object with --json, else indented text.
#include <iostream>

#include "commands.hpp"

namespace bioaware::cli {

void emit(const Json& result, bool json) {
  if (json) {
    std::cout << result.dump() << std::endl;
  } else {
    std::cout << result.dump(2) << std::endl;
  }
}

}  // namespace bioaware::cli
