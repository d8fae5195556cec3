// Tests for furrow's JSON writing: escapes, shortest round-trip numbers, and JsonWriter's two
// layouts (one element per line, inline), nesting, empty containers and the base indentation.
#include "furrow/core/json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace furrow {
namespace {

using Layout = JsonWriter::Layout;

TEST(JsonQuote, EscapesQuotesBackslashesAndControlCharacters) {
  EXPECT_EQ(JsonQuote("plain"), "\"plain\"");
  EXPECT_EQ(JsonQuote("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(JsonQuote("tab\there\n"), "\"tab\\u0009here\\u000a\"");
}

TEST(JsonNumber, ShortestRoundTripAndNullWhenNotFinite) {
  EXPECT_EQ(JsonNumber(0.1), "0.1");
  EXPECT_EQ(JsonNumber(1.0), "1");
  EXPECT_EQ(JsonNumber(-2.5e-7), "-2.5e-07");
  EXPECT_EQ(std::stod(JsonNumber(M_PI)), M_PI);
  EXPECT_EQ(JsonNumber(std::numeric_limits<double>::quiet_NaN()), "null");
  EXPECT_EQ(JsonNumber(std::numeric_limits<double>::infinity()), "null");
}

TEST(JsonWriter, LinesLayoutIndentsTwoSpacesPerLevel) {
  JsonWriter json;
  json.BeginObject();
  json.String("name", "x");
  json.BeginObject("inner");
  json.Integer("n", 3);
  json.NumberArray("t", {1.0, 0.5});
  json.EndObject();
  json.BeginArray("empty");
  json.EndArray();
  json.Bool("ok", true);
  json.EndObject();
  EXPECT_EQ(json.str(),
            "{\n  \"name\": \"x\",\n  \"inner\": {\n    \"n\": 3,\n    \"t\": [1, 0.5]\n  },\n"
            "  \"empty\": [],\n  \"ok\": true\n}");
}

TEST(JsonWriter, InlineLayoutAndContainersInsideInlineOnes) {
  JsonWriter json;
  json.BeginObject("", Layout::kInline);
  json.Integer("a", 1);
  json.BeginArray("list");  // inline too: inside an inline object
  json.BeginObject();
  json.Null("x");
  json.Number("y", std::optional<double>());
  json.Number("z", std::optional<double>(2.0));
  json.EndObject();
  json.BeginObject();
  json.EndObject();
  json.EndArray();
  json.EndObject();
  EXPECT_EQ(json.str(), "{\"a\": 1, \"list\": [{\"x\": null, \"y\": null, \"z\": 2}, {}]}");
}

TEST(JsonWriter, InlineElementsOfALinesArrayAndBaseIndent) {
  JsonWriter json(2);
  json.BeginObject();
  json.BeginArray("rows");
  for (int i = 0; i < 2; ++i) {
    json.BeginObject("", Layout::kInline);
    json.Integer("i", i);
    json.EndObject();
  }
  json.EndArray();
  json.Raw("raw", "[true]");
  json.EndObject();
  EXPECT_EQ(json.str(),
            "  {\n    \"rows\": [\n      {\"i\": 0},\n      {\"i\": 1}\n    ],\n"
            "    \"raw\": [true]\n  }");
}

}  // namespace
}  // namespace furrow
