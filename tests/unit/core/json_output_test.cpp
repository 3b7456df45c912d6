#include "percept/core/json_output.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

TEST(JsonOutput, NonFiniteBecomesNullWithWarning) {
  nlohmann::json v = {{"p", std::numeric_limits<double>::quiet_NaN()},
                      {"list", {1.0, std::numeric_limits<double>::infinity()}}};
  percept::json_output::sanitize(v);
  EXPECT_TRUE(v["p"].is_null());
  EXPECT_TRUE(v["list"][1].is_null());
  ASSERT_EQ(v["warnings"].size(), 2u);
  EXPECT_EQ(v["warnings"][0], "/list/1 is +infinity; written as null");
  EXPECT_EQ(v["warnings"][1], "/p is NaN; written as null");
}

TEST(JsonOutput, NumbersRoundTrip) {
  const double values[] = {0.1,
                           1.0 / 3.0,
                           1e-300,
                           5e-324,
                           1.7976931348623157e308,
                           -2.2250738585072014e-308,
                           123456789.123456789};
  for (double x : values) {
    std::ostringstream out;
    percept::json_output::emit(out, {{"x", x}});
    const auto back = nlohmann::json::parse(out.str());
    EXPECT_EQ(back["x"].get<double>(), x) << out.str();
    EXPECT_FALSE(back.contains("warnings"));
  }
}

TEST(JsonOutput, EmitIsOneLine) {
  std::ostringstream out;
  percept::json_output::emit(out, {{"a", 1}, {"b", {{"c", 2}}}});
  const std::string s = out.str();
  EXPECT_EQ(s.find('\n'), s.size() - 1);
}
