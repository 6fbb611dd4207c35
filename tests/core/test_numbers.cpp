#include "ccnbd/core/numbers.hpp"

#include <gtest/gtest.h>

using ccnbd::parse_finite_double;
using ccnbd::Range;

TEST(Numbers, ParsesWholeFieldOnly)
{
  EXPECT_DOUBLE_EQ(*parse_finite_double(" 2.5 "), 2.5);
  EXPECT_DOUBLE_EQ(*parse_finite_double("1e-3"), 1e-3);
  EXPECT_FALSE(parse_finite_double(""));
  EXPECT_FALSE(parse_finite_double("   "));
  EXPECT_FALSE(parse_finite_double("1.0abc"));
  EXPECT_FALSE(parse_finite_double("abc"));
  EXPECT_FALSE(parse_finite_double("1,5"));
}

TEST(Numbers, RejectsNanAndInfinity)
{
  EXPECT_FALSE(parse_finite_double("nan"));
  EXPECT_FALSE(parse_finite_double("NaN"));
  EXPECT_FALSE(parse_finite_double("inf"));
  EXPECT_FALSE(parse_finite_double("-Infinity"));
  EXPECT_FALSE(parse_finite_double("1e999"));
}

TEST(Numbers, RangesPrintAndContain)
{
  EXPECT_EQ(Range::positive().str(), "(0, inf)");
  EXPECT_EQ(Range::open(0, 1).str(), "(0, 1)");
  EXPECT_EQ(Range::closed(0, 10).str(), "[0, 10]");
  EXPECT_FALSE(Range::positive().contains(0.0));
  EXPECT_TRUE(Range::positive().contains(1e-30));
  EXPECT_FALSE(Range::open(0, 1).contains(1.0));
  EXPECT_TRUE(Range::closed(0, 1).contains(1.0));
}
