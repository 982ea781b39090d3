#include "paper/commands/commands.hpp"

namespace cdpr::paper {

const std::vector<std::string>& plan_fixed_flags() {
  static const std::vector<std::string> flags = {"--robot", "--joint", "--h", "--rp"};
  return flags;
}

}  // namespace cdpr::paper
