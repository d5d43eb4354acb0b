#include "attack/attacker.hpp"
#include <gtest/gtest.h>
TEST(Attacker, Builds) { starling::Attacker a(starling::AttackDef{}); EXPECT_FALSE(a.is_target(0)); }
