// core/setting.hpp: a range's membership and its wording, and the one message format.
#include "core/errors.hpp"
#include "core/setting.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace starling {
namespace {

TEST(Range, HoldsExactlyItsInterval) {
  const Range oc = Range::open_closed(0, 1);
  EXPECT_FALSE(oc.holds(0.0));
  EXPECT_TRUE(oc.holds(std::nextafter(0.0, 1.0)));
  EXPECT_TRUE(oc.holds(1.0));
  EXPECT_FALSE(oc.holds(std::nextafter(1.0, 2.0)));
  EXPECT_FALSE(oc.holds(std::nan("")));
  const Range al = Range::at_least(2);
  EXPECT_TRUE(al.holds(2.0));
  EXPECT_FALSE(al.holds(1.0));
  EXPECT_FALSE(al.holds(std::numeric_limits<double>::infinity())) << "settings are finite";
  const Range off = Range::above(1).or_off(0);
  EXPECT_TRUE(off.holds(0.0));
  EXPECT_FALSE(off.holds(0.5));
  EXPECT_FALSE(off.holds(1.0));
  EXPECT_TRUE(off.holds(1.5));
  EXPECT_TRUE(Range::any().holds(std::nan(""))) << "a choice or a bool has no numeric range";
}

TEST(Range, SaysItsIntervalInWords) {
  EXPECT_EQ(Range::open_closed(0, 1).text(false), "in (0, 1]");
  EXPECT_EQ(Range::closed(-10, 2).text(false), "in [-10, 2]");
  EXPECT_EQ(Range::open(-1, 1).text(false), "in (-1, 1)");
  EXPECT_EQ(Range::closed(1, 1000).text(true), "in 1..1000");
  EXPECT_EQ(Range::at_least(2).text(true), "at least 2");
  EXPECT_EQ(Range::above(0).text(true), "at least 1") << "an integer above 0 is at least 1";
  EXPECT_EQ(Range::at_least(0).text(false), "a finite number >= 0");
  EXPECT_EQ(Range::above(0).text(false), "a finite number > 0");
  EXPECT_EQ(Range::finite().text(false), "a finite number");
  EXPECT_EQ(Range::open_closed(0, 2).or_off(0).text(false), "0 (off) or in (0, 2]");
  EXPECT_EQ(Range::at_least(2).or_off(0, "= --minibatch").text(true), "0 (= --minibatch) or at least 2");
}

TEST(Setting, OneMessageFormatNamedAsTheSurfaceSpellsIt) {
  const SettingInfo s{"max-brake", "max_brake", "m/s^2", Range::open_closed(0, 100), "deceleration at full brake", "double"};
  auto message = [&](SettingNamer name, double v) {
    try {
      check_setting(s, v, name);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message(setting_flag, 0), "--max-brake must be in (0, 100], got 0");
  EXPECT_EQ(message(setting_python, 101), "max_brake must be in (0, 100], got 101");
  EXPECT_EQ(message(setting_key, std::nan("")), "max-brake must be in (0, 100], got nan");
  EXPECT_EQ(message(setting_flag, 17.7), "accepted");
  EXPECT_EQ(setting_help(s), "deceleration at full brake (in (0, 100]; m/s^2)");
  const SettingInfo i{"epochs", "", "", Range::closed(1, 1000), "passes", "int"};
  try {
    check_setting(i, 1001, setting_flag);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--epochs must be in 1..1000, got 1001");
  }
  EXPECT_EQ(setting_python(i), "epochs") << "a row without a Python keyword is named by its key";
}

}  // namespace
}  // namespace starling
