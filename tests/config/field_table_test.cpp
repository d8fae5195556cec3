// The table machinery on a test struct with every field kind, nested sections and enums.
#include "furrow/config/field_table.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "furrow/core/errors.hpp"

namespace furrow::config {
namespace {

enum class Mode { kFast, kSlow };
constexpr EnumName<Mode> kModeNames[] = {{Mode::kFast, "fast"}, {Mode::kSlow, "slow"}};

struct Inner {
  int n = 3;                 ///< count
  std::string name = "orb";  ///< a name
};

struct Outer {
  double x = 0.5;
  bool on = true;
  Mode mode = Mode::kFast;
  Inner inner;
};

struct Root {
  Outer outer;
};

std::vector<Field<Inner>> InnerFields() {
  return {NumberField("n", &Inner::n, "px", Range::Closed(1, 10), "a count"),
          TextField("name", &Inner::name, "a name")};
}

std::vector<Field<Outer>> OuterFields() {
  return Concat<Outer>({
      {NumberField("x", &Outer::x, "m", Range::Positive(), "a length"),
       FlagField("on", &Outer::on, "a switch"),
       ChoiceField("mode", &Outer::mode, kModeNames, "a mode")},
      Section("inner", &Outer::inner, InnerFields()),
  });
}

std::vector<Field<Root>> RootFields() {
  return Section("outer", &Root::outer, OuterFields());
}

Root Parse(const std::string& text) {
  Root root;
  ParseInto(text, "t.yaml", RootFields(), &root);
  return root;
}

std::optional<ConfigError> ErrorOf(const std::string& text) {
  try {
    Parse(text);
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no ConfigError for:\n" << text;
  return std::nullopt;
}

TEST(Range, ContainsAndText) {
  EXPECT_FALSE(Range::Positive().Contains(0.0));
  EXPECT_TRUE(Range::Positive().Contains(1e-300));
  EXPECT_EQ(Range::Positive().ToString(), "> 0");
  EXPECT_TRUE(Range::AtLeast(0).Contains(0.0));
  EXPECT_FALSE(Range::AtLeast(0).Contains(-1e-300));
  EXPECT_EQ(Range::AtLeast(1).ToString(), ">= 1");
  EXPECT_EQ(Range::Closed(0, 1).ToString(), "[0, 1]");
  EXPECT_EQ((Range{0.0, 0.5, true, true}).ToString(), "(0, 0.5)");
  EXPECT_FALSE((Range{0.0, 0.5, true, true}).Contains(0.5));
  EXPECT_EQ((Range{-std::numeric_limits<double>::infinity(), 5.0, false, false}).ToString(),
            "<= 5");
  EXPECT_EQ(Range::Any().ToString(), "any");
  EXPECT_TRUE(Range::Any().Contains(-1e300));
  EXPECT_FALSE(Range::Any().Contains(std::numeric_limits<double>::quiet_NaN()));
}

TEST(ParseInto, SetsEveryKindIncludingNestedSections) {
  const Root r = Parse(
      "outer:\n  x: 2\n  on: false\n  mode: slow\n  inner:\n    n: 7\n    name: \"a \\\"q\\\"\"\n");
  EXPECT_EQ(r.outer.x, 2.0);
  EXPECT_FALSE(r.outer.on);
  EXPECT_EQ(r.outer.mode, Mode::kSlow);
  EXPECT_EQ(r.outer.inner.n, 7);
  EXPECT_EQ(r.outer.inner.name, "a \"q\"");
}

TEST(ParseInto, StartsFromTheGivenStruct) {
  Root r;
  r.outer.inner.n = 9;
  ParseInto("outer: {x: 1}", "t.yaml", RootFields(), &r);
  EXPECT_EQ(r.outer.inner.n, 9);
  EXPECT_EQ(r.outer.x, 1.0);
}

TEST(ParseInto, IntegerErrors) {
  for (const std::string v : {"3.5", "\"3\"", "99999999999", "3e2", "0x10", "seven"}) {
    SCOPED_TRACE(v);
    const auto e = ErrorOf("outer: {inner: {n: " + v + "}}");
    ASSERT_TRUE(e);
    EXPECT_EQ(e->location(), "key outer.inner.n");
  }
  const auto e = ErrorOf("outer: {inner: {n: 11}}");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->reason(), "value 11 is out of range (allowed: [1, 10])");
}

TEST(ParseInto, BoolAcceptsOnlyTrueAndFalse) {
  EXPECT_TRUE(Parse("outer: {on: True}").outer.on);
  EXPECT_FALSE(Parse("outer: {on: FALSE}").outer.on);
  for (const std::string v : {"1", "yes", "\"true\"", "[true]"}) {
    SCOPED_TRACE(v);
    const auto e = ErrorOf("outer: {on: " + v + "}");
    ASSERT_TRUE(e);
    EXPECT_NE(e->reason().find("expected true or false"), std::string::npos);
  }
}

TEST(ParseInto, EnumUnknownNameSuggestsTheClosest) {
  const auto e = ErrorOf("outer: {mode: fsat}");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->reason(), "unknown value fsat (did you mean fast?); allowed: fast, slow");
}

TEST(ParseInto, StringTakesAnyScalarButNotAListOrNothing) {
  EXPECT_EQ(Parse("outer: {inner: {name: 123}}").outer.inner.name, "123");
  EXPECT_EQ(Parse("outer: {inner: {name: ''}}").outer.inner.name, "");
  EXPECT_TRUE(ErrorOf("outer: {inner: {name: [a]}}"));
  EXPECT_TRUE(ErrorOf("outer: {inner: {name: }}"));
}

TEST(ParseInto, UnknownNestedKeySuggestsTheClosest) {
  auto e = ErrorOf("outer:\n  inner:\n    nn: 3\n");
  ASSERT_TRUE(e);
  EXPECT_STREQ(e->what(), "t.yaml:key outer.inner.nn: unknown key (did you mean outer.inner.n?)");
  e = ErrorOf("outer:\n  iner: {n: 3}\n");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->reason(), "unknown key (did you mean outer.inner?)");
}

TEST(ParseInto, FieldGivenAMappingIsAWrongType) {
  const auto e = ErrorOf("outer: {x: {y: 1}}");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->location(), "key outer.x");
  EXPECT_EQ(e->reason(), "expected a number, got a mapping");
}

TEST(ParseInto, TopLevelFieldsAreKeysNotSections) {
  const std::vector<Field<Inner>> fields = InnerFields();
  Inner inner;
  ParseInto("n: 4\nname: x\n", "t.yaml", fields, &inner);
  EXPECT_EQ(inner.n, 4);
  try {
    ParseInto("m: 4\n", "t.yaml", fields, &inner);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "t.yaml:key m: unknown key (did you mean n?)");
  }
}

TEST(EmitYaml, NestsSectionsAndRoundTripsEveryKind) {
  Root r;
  r.outer.x = 0.1 + 0.2;
  r.outer.on = false;
  r.outer.mode = Mode::kSlow;
  r.outer.inner.n = 10;
  r.outer.inner.name = "  \"quoted\" \\ back\nline\ttab # not a comment \xc3\xa9";
  const std::string yaml = EmitYaml(RootFields(), r);
  EXPECT_EQ(yaml.rfind("outer:\n  x: 0.30000000000000004  # a length (m; range > 0)\n", 0), 0u)
      << yaml;
  EXPECT_NE(yaml.find("\n  inner:\n    n: 10  # a count (px; range [1, 10])\n"), std::string::npos)
      << yaml;
  const Root back = Parse(yaml);
  EXPECT_EQ(back.outer.x, r.outer.x);
  EXPECT_EQ(back.outer.on, r.outer.on);
  EXPECT_EQ(back.outer.mode, r.outer.mode);
  EXPECT_EQ(back.outer.inner.n, r.outer.inner.n);
  EXPECT_EQ(back.outer.inner.name, r.outer.inner.name);
}

TEST(EmitYaml, DoublesKeepLookingLikeDoubles) {
  Root r;
  r.outer.x = 3.0;
  EXPECT_NE(EmitYaml(RootFields(), r).find("x: 3.0  #"), std::string::npos);
  r.outer.x = 1e-300;
  EXPECT_NE(EmitYaml(RootFields(), r).find("x: 1e-300  #"), std::string::npos);
}

TEST(KeyDocs, DescribeEveryKindFromTheDefaults) {
  const std::vector<KeyDoc> docs = KeyDocs(RootFields());
  ASSERT_EQ(docs.size(), 5u);
  const auto expect = [&](std::size_t i, const std::string& key, const std::string& type,
                          const std::string& def, const std::string& unit,
                          const std::string& range) {
    EXPECT_EQ(docs[i].key, key);
    EXPECT_EQ(docs[i].type, type);
    EXPECT_EQ(docs[i].default_value, def);
    EXPECT_EQ(docs[i].unit, unit);
    EXPECT_EQ(docs[i].range, range);
  };
  expect(0, "outer.x", "double", "0.5", "m", "> 0");
  expect(1, "outer.on", "bool", "true", "-", "true, false");
  expect(2, "outer.mode", "enum", "fast", "-", "fast, slow");
  expect(3, "outer.inner.n", "int", "3", "px", "[1, 10]");
  expect(4, "outer.inner.name", "string", "\"orb\"", "-", "any");
}

TEST(CheckTable, RejectsMalformedTables) {
  const FieldSpec ok{"a.b", FieldKind::kDouble, "m", Range::Any(), {}, "doc"};
  EXPECT_NO_THROW(detail::CheckTable({ok}));
  FieldSpec bad = ok;
  EXPECT_THROW(detail::CheckTable({ok, ok}), InternalError);  // listed twice
  bad.key = "a";
  EXPECT_THROW(detail::CheckTable({ok, bad}), InternalError);  // field and section
  for (const std::string key : {"A.b", "a..b", "a.", ".a", "a.b-c", "1a"}) {
    bad.key = key;
    EXPECT_THROW(detail::CheckTable({bad}), InternalError) << key;
  }
  bad = ok;
  bad.doc = "";
  EXPECT_THROW(detail::CheckTable({bad}), InternalError);
  bad.doc = "a | b";
  EXPECT_THROW(detail::CheckTable({bad}), InternalError);
  bad = ok;
  bad.kind = FieldKind::kEnum;
  EXPECT_THROW(detail::CheckTable({bad}), InternalError);  // no names
  bad.choices = {"null"};
  EXPECT_THROW(detail::CheckTable({bad}), InternalError);
}

}  // namespace
}  // namespace furrow::config
