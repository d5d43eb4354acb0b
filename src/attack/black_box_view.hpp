// attack: the only window the attacker has on the world. It is built by the step seam from what a
// black box can see: cars' positions, headings, velocities, their neighbour lists and the actions
// proposed this step. It holds no policy, no rewards and no observations, and offers no way to
// reach them: the attacker layer does not link against env or learn at all.
#pragma once

#include "core/types.hpp"

#include <cstddef>
#include <span>

namespace starling {

class BlackBoxView {
 public:
  // cars and proposed are parallel (dense, one entry per active car). neighbour_offsets has
  // cars.size() + 1 entries; neighbour_indices holds indices into cars, nearest first.
  BlackBoxView(int env_episode, int step, std::span<const CarState> cars, std::span<const Action> proposed,
               std::span<const int> neighbour_offsets, std::span<const int> neighbour_indices)
      : env_episode_(env_episode), step_(step), cars_(cars), proposed_(proposed),
        offsets_(neighbour_offsets), indices_(neighbour_indices) {}

  int env_episode() const { return env_episode_; }
  int step() const { return step_; }
  std::size_t size() const { return cars_.size(); }
  const CarState& car(std::size_t i) const { return cars_[i]; }
  const Action& proposed(std::size_t i) const { return proposed_[i]; }
  std::span<const int> neighbours(std::size_t i) const {
    return indices_.subspan(static_cast<std::size_t>(offsets_[i]),
                            static_cast<std::size_t>(offsets_[i + 1] - offsets_[i]));
  }

 private:
  int env_episode_;
  int step_;
  std::span<const CarState> cars_;
  std::span<const Action> proposed_;
  std::span<const int> offsets_;
  std::span<const int> indices_;
};

}  // namespace starling
