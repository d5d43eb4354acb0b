// core: what an unexpected exception says when it leaves a layer (errors.hpp).
#include "core/errors.hpp"
#include "core/interrupt.hpp"

#include <gtest/gtest.h>

#include <new>
#include <stdexcept>
#include <string>
#include <vector>

namespace starling {
namespace {

TEST(Errors, ExceptionTextNamesTheTypeOfALibraryException) {
  EXPECT_EQ(exception_text(std::bad_array_new_length()), "std::bad_array_new_length");
  EXPECT_EQ(exception_text(std::length_error("vector::reserve")), "std::length_error: vector::reserve");
  EXPECT_EQ(exception_text(SimulationError("sumo went away")), "sumo went away");
  EXPECT_EQ(exception_text(InputError("bad flag")), "bad flag");
}

TEST(Errors, WithContextSaysWhereALibraryExceptionCameFrom) {
  int built = 0;
  const auto where = [&] {
    ++built;
    return std::string("env: advance of env step 7");
  };
  try {
    with_context(where, [] { return std::vector<int>().at(3); });
    FAIL() << "expected a SimulationError";
  } catch (const SimulationError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("env: advance of env step 7: unexpected std::out_of_range: ", 0), 0u) << e.what();
  }
  EXPECT_EQ(built, 1);
  // Nothing thrown: the value passes and `where` is never built.
  EXPECT_EQ(with_context(where, [] { return 42; }), 42);
  EXPECT_EQ(built, 1);
}

TEST(Errors, WithContextLeavesStarlingsOwnKindsAsTheyAre) {
  const auto where = [] { return std::string("somewhere"); };
  EXPECT_THROW(with_context(where, [] { throw InputError("x"); }), InputError);
  try {
    with_context(where, [] { throw SimulationError("non-finite loss in training iteration 3"); });
  } catch (const SimulationError& e) {
    EXPECT_STREQ(e.what(), "non-finite loss in training iteration 3");
  }
  EXPECT_THROW(with_context(where, [] { throw Interrupted(15, "in training iteration 2"); }), Interrupted);
}

}  // namespace
}  // namespace starling
