// tests/support: the hand-built neighbourhood the learning tests compute rewards on.
// Four rows; row 3 did not act this step (an empty or dead slot) but appears in row 0's list.
//   row 0: neighbours {1, 3, 2}   row 1: {0}   row 2: none   row 3: {0}
#pragma once

#include <cstdint>
#include <vector>

namespace starling::learn::testing_hood {

struct Hood {
  std::vector<float> reward{1.0f, 2.0f, 4.0f, 100.0f};
  std::vector<std::uint8_t> acted{1, 1, 1, 0};
  std::vector<int> offsets{0, 3, 4, 4, 5};
  std::vector<int> rows{1, 3, 2, 0, 0};
};

}  // namespace starling::learn::testing_hood
