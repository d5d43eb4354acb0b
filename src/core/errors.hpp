// core: the two kinds of failure. As in SUMO, recoverable user errors and fatal errors are different
// types. An InputError is the user's to fix (bad file, bad flag, bad number): the CLI prints its
// message once and exits with status 2. A SimulationError is a failure of the simulator or the
// program itself: exit status 1, and a started run is marked failed.
#pragma once

#include <exception>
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

// An exception that is neither of the two kinds (a library's std::bad_alloc, std::length_error,
// std::bad_array_new_length, c10::Error, ...) as text: its demangled type name and its message
// when that says more than the type ("std::bad_array_new_length", "std::length_error:
// vector::reserve"). InputError and SimulationError give their message alone.
std::string exception_text(const std::exception& e);

// Runs f(); an exception other than InputError, SimulationError or Interrupted leaves as a
// SimulationError that says where it came from: "<where>: unexpected <exception_text>". `where`
// is built only when one is thrown.
template <class F, class Where>
decltype(auto) with_context(Where&& where, F&& f);

}  // namespace starling

#include "core/interrupt.hpp"

namespace starling {

template <class F, class Where>
decltype(auto) with_context(Where&& where, F&& f) {
  try {
    return f();
  } catch (const InputError&) {
    throw;
  } catch (const SimulationError&) {
    throw;
  } catch (const Interrupted&) {
    throw;
  } catch (const std::exception& e) {
    throw SimulationError(std::string(where()) + ": unexpected " + exception_text(e));
  }
}

}  // namespace starling
