// core: the two kinds of failure. As in SUMO, recoverable user errors and fatal errors are different
// types. An InputError is the user's to fix (bad file, bad flag, bad number): the CLI prints its
// message once and exits with status 2. A SimulationError is a failure of the simulator or the
// program itself: exit status 1, and a started run is marked failed.
#pragma once

#include <stdexcept>
#include <string>

namespace starling {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

class SimulationError : public std::runtime_error {
 public:
  explicit SimulationError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace starling
