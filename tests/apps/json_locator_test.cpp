#include "apps/northfinder/json_locator.hpp"

#include <gtest/gtest.h>

namespace nf::app {
namespace {

TEST(JsonLocator, LinesOfNestedValues) {
  const std::string text =
      "{\n"
      "  \"latitude_deg\": 39.1,\n"
      "  \"positions\": [\n"
      "    {\"dial_deg\": 0,\n"
      "     \"rate_dph\": {\"y\": 12.3}},\n"
      "    {\"dial_deg\": 180, \"name\": \"a \\\" quoted, [tricky] {string}\",\n"
      "     \"rate_dph\": {\"y\": -12.3}}\n"
      "  ]\n"
      "}\n";
  const JsonLocator loc(text);
  EXPECT_EQ(loc.line_of(""), 1);
  EXPECT_EQ(loc.line_of("/latitude_deg"), 2);
  EXPECT_EQ(loc.line_of("/positions"), 3);
  EXPECT_EQ(loc.line_of("/positions/0"), 4);
  EXPECT_EQ(loc.line_of("/positions/0/rate_dph/y"), 5);
  EXPECT_EQ(loc.line_of("/positions/1/dial_deg"), 6);
  EXPECT_EQ(loc.line_of("/positions/1/rate_dph/y"), 7);
  // A missing key is reported at its enclosing object.
  EXPECT_EQ(loc.line_of("/positions/1/pitch_deg"), 6);
  EXPECT_EQ(loc.line_of("/nothing/here"), 1);
}

TEST(JsonLocator, PointerToField) {
  EXPECT_EQ(pointer_to_field("/positions/2/rate_dph/y"), "positions[2].rate_dph.y");
  EXPECT_EQ(pointer_to_field("/latitude_deg"), "latitude_deg");
  EXPECT_EQ(pointer_to_field(""), "");
  EXPECT_EQ(pointer_to_field("/a~1b/c~0d"), "a/b.c~d");
}

}  // namespace
}  // namespace nf::app
