// The bias choice (see bias.hpp).
#include "onlooker/obs/bias.hpp"

namespace onlooker::obs {

std::vector<std::string> bias_files(const Discovery& d) {
  std::vector<std::string> out;
  if (d.stacks) out.push_back("stacks");
  out.push_back(d.board_dimensions == 2 ? "board_2d" : "board_1d");
  if (!d.stacks) out.push_back("moves");
  return out;
}

}  // namespace onlooker::obs
