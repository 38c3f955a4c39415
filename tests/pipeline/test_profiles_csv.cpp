// profiles.csv's writer (pipeline/results/profiles_csv.hpp): RFC 4180 quoting by its rules,
// written out by hand, and numbers as the shortest text that reads back to the same double
// (the round trip checked by strtod, which shares nothing with std::to_chars). The file of a
// real run is read back by Python's csv module in tests/python/test_outputs.py.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "results/profiles_csv.hpp"

namespace gp {
namespace {

TEST(ProfilesCsv, FieldsAreQuotedOnlyWhenTheyNeedIt) {
  EXPECT_EQ(csv_field("C2"), "C2");
  EXPECT_EQ(csv_field(""), "");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csv_field("cr\r"), "\"cr\r\"");
  EXPECT_EQ(csv_field("x y;z'"), "x y;z'");  // spaces, semicolons, single quotes need nothing
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string f; std::getline(s, f, ',');) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

TEST(ProfilesCsv, NumbersAreShortestRoundTripAndNaNIsEmpty) {
  EnsembleResults r;
  ConfigSummary c;
  c.name = "C2";
  ResponseSummary s;
  s.method = "linear";
  s.delta_d = 1e-4;
  DepthSummary d;
  d.depth = 2 * std::sqrt(2.0);
  d.cut.x = {-0.1, 0.1 + 0.2, 1.0 / 3.0};
  d.cut.value = {0.99, NAN, 5e-324};
  d.cut.error = {1e300, 0.25, NAN};
  d.radial.x = {0.5};
  d.radial.value = {2.0};  // no error estimate: an empty field
  s.depths.push_back(d);
  c.responses.push_back(s);
  r.configs.push_back(c);
  std::stringstream text(profiles_csv(r));
  std::string line;
  ASSERT_TRUE(std::getline(text, line));
  EXPECT_EQ(line, profiles_csv_header);
  std::vector<std::vector<std::string>> rows;
  while (std::getline(text, line)) rows.push_back(split(line));
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"C2", "linear", "1e-04", "cut", "2.8284271247461903", "-0.1", "0.99",
                                               "1e+300"}));
  EXPECT_EQ(rows[1][5], "0.30000000000000004");
  EXPECT_EQ(rows[1][6], "");  // NaN
  EXPECT_EQ(rows[2][6], "5e-324");
  EXPECT_EQ(rows[2][7], "");
  EXPECT_EQ(rows[3], (std::vector<std::string>{"C2", "linear", "1e-04", "radial", "2.8284271247461903", "0.5", "2",
                                               ""}));
  EXPECT_EQ(std::strtod(rows[2][5].c_str(), nullptr), 1.0 / 3.0);
  EXPECT_EQ(std::strtod(rows[0][4].c_str(), nullptr), 2 * std::sqrt(2.0));
}

}  // namespace
}  // namespace gp
