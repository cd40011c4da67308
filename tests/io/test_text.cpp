// The text helpers every line-oriented reader shares (io/text.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "glidekit/io/text.hpp"

namespace glidekit::io {
namespace {

TEST(Text, TrimRemovesWhiteSpaceAtBothEnds) {
  EXPECT_EQ(trim("  a b\t\r\n"), "a b");
  EXPECT_EQ(trim(" \t "), "");
  EXPECT_EQ(trim("x"), "x");
}

TEST(Text, ToDoubleTakesAWholeFieldOrNothing) {
  EXPECT_DOUBLE_EQ(*to_double("12.5"), 12.5);
  EXPECT_DOUBLE_EQ(*to_double(" -3e-2 \r"), -0.03);
  EXPECT_DOUBLE_EQ(*to_double("+7"), 7.0);
  EXPECT_DOUBLE_EQ(*to_double("-9.990e-29"), -9.990e-29);  // a Sea-Bird bad flag
  EXPECT_FALSE(to_double(""));
  EXPECT_FALSE(to_double("  "));
  EXPECT_FALSE(to_double("+"));
  EXPECT_FALSE(to_double("1.2x"));
  EXPECT_FALSE(to_double("1.2 3"));
  EXPECT_FALSE(to_double("++1"));
  EXPECT_FALSE(to_double("1e999"));  // out of range
  // "nan" and "inf" parse; the readers reject them as non-finite with the column's name.
  ASSERT_TRUE(to_double("nan"));
  EXPECT_TRUE(std::isnan(*to_double("nan")));
  EXPECT_TRUE(std::isinf(*to_double("-inf")));
}

}  // namespace
}  // namespace glidekit::io
