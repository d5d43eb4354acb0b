// cli: `starling train` and `starling eval` when the learning layer is not built yet.
#include "cli/commands.hpp"

#include <iostream>

namespace starling::cli {

#ifndef STARLING_WITH_TORCH
int train_command(const std::vector<std::string>&) {
  std::cerr << "starling train: error: this build has no learning layer\n";
  return 2;
}
int eval_command(const std::vector<std::string>&) {
  std::cerr << "starling eval: error: this build has no learning layer\n";
  return 2;
}
#endif

}  // namespace starling::cli
