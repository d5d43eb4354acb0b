#include "core/types.hpp"

namespace starling {

std::string_view to_string(EpisodeOutcome outcome) {
  switch (outcome) {
    case EpisodeOutcome::Success: return "success";
    case EpisodeOutcome::Crash: return "crash";
    case EpisodeOutcome::Out: return "out";
    case EpisodeOutcome::Timeout: return "timeout";
  }
  return "unknown";
}

}  // namespace starling
