// learn: the registry of victim algorithms. Each line names the function that returns one
// algorithm's description (defined in its own file); registry order is --help's order.
#include "learn/algorithm.hpp"

#include "core/errors.hpp"

#include <array>

namespace starling::learn {

#define STARLING_ALGORITHMS(X) \
  X(ippo)                      \
  X(ippo_local)                \
  X(mfpo)                      \
  X(copo)

#define STARLING_DECLARE(fn) const AlgorithmSpec& fn##_algorithm();
STARLING_ALGORITHMS(STARLING_DECLARE)
#undef STARLING_DECLARE

std::span<const Algorithm> algorithms() {
#define STARLING_ENTRY(fn) Algorithm(fn##_algorithm()),
  static const std::array all{STARLING_ALGORITHMS(STARLING_ENTRY)};
#undef STARLING_ENTRY
  return all;
}

Algorithm::Algorithm() : spec_(&ippo_algorithm()) {}

std::string algorithm_names(std::string_view separator) {
  std::string out;
  for (const Algorithm& a : algorithms()) {
    if (!out.empty()) out += separator;
    out += a.name();
  }
  return out;
}

std::string_view to_string(Algorithm algorithm) { return algorithm.name(); }

Algorithm parse_algorithm(std::string_view name) {
  for (const Algorithm& a : algorithms()) {
    if (a.name() == name) return a;
  }
  throw InputError("unknown algorithm '" + std::string(name) + "' (" + algorithm_names() + ")");
}

std::vector<double> own_gamma(const PpoDef& ppo, const LcfDef&) { return {ppo.gamma}; }
int policy_sized_critic(int, int policy_dim) { return policy_dim; }

}  // namespace starling::learn
