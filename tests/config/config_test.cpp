// ParseConfig / LoadConfig / ToYaml on the real FurrowConfig table.
#include "furrow/config/config.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "furrow/core/errors.hpp"
#include "support/temp_dir.hpp"

namespace furrow::config {
namespace {

/// The ConfigError thrown by parsing `text` as "my.yaml"; nullopt (and a failure) when none is.
std::optional<ConfigError> ConfigErrorOf(const std::string& text) {
  try {
    ParseConfig(text, "my.yaml");
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no ConfigError for:\n" << text;
  return std::nullopt;
}

/// "a.b.c", "v" -> "a: {b: {c: v}}".
std::string FlowMapping(const std::string& key, const std::string& value) {
  const auto dot = key.find('.');
  if (dot == std::string::npos) return key + ": " + value;
  return key.substr(0, dot) + ": {" + FlowMapping(key.substr(dot + 1), value) + "}";
}

void ExpectDatasetEq(const datasets::DatasetConfig& a, const datasets::DatasetConfig& b) {
  EXPECT_EQ(a.max_pair_dt_s, b.max_pair_dt_s);
  EXPECT_EQ(a.rectify_alpha, b.rectify_alpha);
  EXPECT_EQ(a.gt_max_dt_s, b.gt_max_dt_s);
}

TEST(ParseConfig, EmptyOrCommentOnlyTextGivesTheDefaults) {
  const FurrowConfig defaults;
  for (const std::string text : {"", "# nothing here\n", "---\n", "dataset:\n", "dataset: {}\n"}) {
    SCOPED_TRACE(text);
    ExpectDatasetEq(ParseConfig(text, "my.yaml").dataset, defaults.dataset);
    EXPECT_EQ(ToYaml(ParseConfig(text, "my.yaml")), ToYaml(defaults));
  }
}

TEST(ParseConfig, OverridesOnlyTheGivenKeys) {
  const FurrowConfig c = ParseConfig("dataset:\n  rectify_alpha: 0.5\n", "my.yaml");
  EXPECT_EQ(c.dataset.rectify_alpha, 0.5);
  EXPECT_EQ(c.dataset.max_pair_dt_s, datasets::DatasetConfig().max_pair_dt_s);
  EXPECT_EQ(c.dataset.gt_max_dt_s, datasets::DatasetConfig().gt_max_dt_s);
}

TEST(ParseConfig, AcceptsEveryYamlNumberSpelling) {
  const FurrowConfig c =
      ParseConfig("dataset: {rectify_alpha: 1, max_pair_dt_s: 2.5e-3, gt_max_dt_s: +.25}\n", "x");
  EXPECT_EQ(c.dataset.rectify_alpha, 1.0);
  EXPECT_EQ(c.dataset.max_pair_dt_s, 2.5e-3);
  EXPECT_EQ(c.dataset.gt_max_dt_s, 0.25);
}

TEST(ParseConfig, UnknownKeyNamesFileKeyAndClosestKey) {
  const auto e = ConfigErrorOf("dataset:\n  max_pair_dt: 0.01\n");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->file(), "my.yaml");
  EXPECT_EQ(e->location(), "key dataset.max_pair_dt");
  EXPECT_STREQ(
      e->what(),
      "my.yaml:key dataset.max_pair_dt: unknown key (did you mean dataset.max_pair_dt_s?)");
}

TEST(ParseConfig, UnknownSectionNamesClosestSection) {
  const auto e = ConfigErrorOf("datset:\n  max_pair_dt_s: 0.01\n");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->location(), "section datset");
  EXPECT_EQ(e->reason(), "unknown section (did you mean dataset?)");
}

TEST(ParseConfig, KeyOutsideItsSectionSuggestsTheFullKey) {
  const auto e = ConfigErrorOf("gt_max_dt_s: 0.1\n");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->reason(), "unknown section (did you mean dataset.gt_max_dt_s?)");
}

TEST(ParseConfig, OutOfRangeNamesKeyValueAndRange) {
  auto e = ConfigErrorOf("dataset:\n  rectify_alpha: 1.5\n");
  ASSERT_TRUE(e);
  EXPECT_STREQ(e->what(),
               "my.yaml:key dataset.rectify_alpha: value 1.5 is out of range (allowed: [0, 1])");
  e = ConfigErrorOf("dataset:\n  max_pair_dt_s: -0.001\n");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->reason(), "value -0.001 is out of range (allowed: >= 0)");
}

TEST(ParseConfig, RangeEndsAreAccepted) {
  EXPECT_EQ(ParseConfig("dataset: {rectify_alpha: 0}", "x").dataset.rectify_alpha, 0.0);
  EXPECT_EQ(ParseConfig("dataset: {rectify_alpha: 1.0}", "x").dataset.rectify_alpha, 1.0);
  EXPECT_EQ(ParseConfig("dataset: {max_pair_dt_s: 0}", "x").dataset.max_pair_dt_s, 0.0);
}

TEST(ParseConfig, KeysBoundedByOtherKeysAreCheckedTogether) {
  // Issue 19: min_depth_m above max_depth_m was accepted and failed later as an internal error.
  auto e = ConfigErrorOf("frontend:\n  stereo:\n    min_depth_m: 60\n");
  ASSERT_TRUE(e);
  EXPECT_STREQ(e->what(),
               "my.yaml:key frontend.stereo.min_depth_m: value 60 must be less than "
               "frontend.stereo.max_depth_m (50)");
  e = ConfigErrorOf("loop: {geometry: {min_depth_m: 5, max_depth_m: 5}}");
  ASSERT_TRUE(e);
  EXPECT_NE(e->reason().find("less than loop.geometry.max_depth_m (5)"), std::string::npos);
  e = ConfigErrorOf("frontend: {orb: {min_fast: 30}}");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->reason(), "value 30 must be at most frontend.orb.ini_fast (20)");
  // Both moved together is fine, and equal is fine where the bound is not strict.
  const FurrowConfig c = ParseConfig(
      "frontend: {stereo: {min_depth_m: 60, max_depth_m: 80}, orb: {min_fast: 20}}", "x");
  EXPECT_EQ(c.frontend.stereo.min_depth_m, 60.0);
  EXPECT_EQ(c.frontend.orb.min_fast, 20);
}

TEST(ParseConfig, CountsAreCappedAndConfidencesOpen) {
  // Issue 19: a refine_rounds of 2^31-1 ran without end; a confidence of 1 was an OpenCV
  // assertion.
  auto e = ConfigErrorOf("frontend: {tracking: {refine_rounds: 2147483647}}");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->reason(), "value 2147483647 is out of range (allowed: [1, 100])");
  for (const char* key : {"frontend.tracking.ransac_confidence", "loop.geometry.ransac_confidence",
                          "loop.geometry.f_confidence"}) {
    for (const char* v : {"1", "0"}) {
      e = ConfigErrorOf(FlowMapping(key, v));
      ASSERT_TRUE(e) << key;
      EXPECT_EQ(e->reason(), "value " + std::string(v) + " is out of range (allowed: (0, 1))");
    }
  }
  for (const KeyDoc& k : AllKeys()) {
    if (k.type == "int") {
      EXPECT_NE(k.range.find(']'), std::string::npos) << k.key << " uncapped";
    }
  }
}

TEST(ParseConfig, AnIntegerWithALeadingZeroIsAnError) {
  const auto e = ConfigErrorOf("frontend: {orb: {features: 010}}");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->reason(),
            "integer 010 has a leading zero (decimal in YAML 1.2, octal in 1.1): write 10");
  EXPECT_EQ(ConfigErrorOf("frontend: {orb: {features: -00}}")->reason().substr(0, 30),
            "integer -00 has a leading zero");
  EXPECT_EQ(ParseConfig("frontend: {orb: {features: 100}}", "x").frontend.orb.features, 100);
  EXPECT_EQ(ParseConfig("frontend: {tracking: {octave_tolerance: 0}}", "x")
                .frontend.tracking.octave_tolerance,
            0);
}

TEST(ParseConfig, WrongTypeIsAnErrorNamingTheKey) {
  for (const std::string value :
       {"abc", "\"0.5\"", "'0.5'", "[1, 2]", "{a: 1}", "true", "", "~", "0.5 s", "1,5"}) {
    SCOPED_TRACE(value);
    const auto e = ConfigErrorOf("dataset:\n  rectify_alpha: " + value + "\n");
    ASSERT_TRUE(e);
    EXPECT_EQ(e->location(), "key dataset.rectify_alpha");
    EXPECT_NE(e->reason().find("expected a number"), std::string::npos) << e->reason();
  }
}

TEST(ParseConfig, NonFiniteNumbersAreErrors) {
  for (const std::string value : {".nan", ".NaN", "nan", ".inf", "-.inf", "+.Inf", "inf"}) {
    SCOPED_TRACE(value);
    const auto e = ConfigErrorOf("dataset:\n  gt_max_dt_s: " + value + "\n");
    ASSERT_TRUE(e);
    EXPECT_EQ(e->location(), "key dataset.gt_max_dt_s");
    EXPECT_EQ(e->reason(), "expected a finite number, got " + value);
  }
  const auto e = ConfigErrorOf("dataset:\n  gt_max_dt_s: 1e999\n");
  ASSERT_TRUE(e);
  EXPECT_NE(e->reason().find("range of a double"), std::string::npos);
}

TEST(ParseConfig, SectionMustBeAMapping) {
  const auto e = ConfigErrorOf("dataset: 3\n");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->location(), "section dataset");
  EXPECT_EQ(e->reason(), "is a section: expected a mapping of keys, got 3");
}

TEST(ParseConfig, DocumentMustBeAMapping) {
  for (const std::string text : {"- dataset\n", "just words\n"}) {
    SCOPED_TRACE(text);
    const auto e = ConfigErrorOf(text);
    ASSERT_TRUE(e);
    EXPECT_EQ(e->location(), "");
    EXPECT_NE(e->reason().find("expected a mapping of sections"), std::string::npos);
  }
}

TEST(ParseConfig, KeyGivenTwiceIsAnError) {
  const auto e = ConfigErrorOf("dataset:\n  gt_max_dt_s: 0.1\n  gt_max_dt_s: 0.2\n");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->location(), "key dataset.gt_max_dt_s");
  EXPECT_EQ(e->reason(), "given twice");
}

TEST(ParseConfig, InvalidYamlSyntaxIsAnInputErrorWithLine) {
  try {
    ParseConfig("dataset:\n  max_pair_dt_s: [0.1\n  gt_max_dt_s: 2\n", "my.yaml");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    FAIL() << "syntax errors are InputError, not ConfigError: " << e.what();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "my.yaml");
    EXPECT_EQ(e.location().rfind("line ", 0), 0u) << e.location();
    EXPECT_NE(e.reason().find("invalid YAML"), std::string::npos);
  }
}

TEST(LoadConfig, ReadsTheFileAndNamesItInErrors) {
  const testing::TempDir dir;
  const std::string good = dir.Write("good.yaml", "dataset:\n  gt_max_dt_s: 0.05\n");
  EXPECT_EQ(LoadConfig(good).dataset.gt_max_dt_s, 0.05);
  const std::string bad = dir.Write("bad.yaml", "dataset:\n  gt_max_dt: 0.05\n");
  try {
    LoadConfig(bad);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), bad);
    EXPECT_EQ(std::string(e.what()),
              bad + ":key dataset.gt_max_dt: unknown key (did you mean dataset.gt_max_dt_s?)");
  }
}

TEST(LoadConfig, MissingFileIsAnInputErrorNamingIt) {
  const std::string path = "/nonexistent/furrow/my.yaml";
  try {
    LoadConfig(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.reason(), "no such file");
  }
  const testing::TempDir dir;
  EXPECT_THROW(LoadConfig(dir.File("")), InputError);  // a directory
}

TEST(ToYaml, RoundTripsThroughParseConfigExactly) {
  FurrowConfig c;
  c.dataset.max_pair_dt_s = 0.1 + 0.2;
  c.dataset.rectify_alpha = 1.0 / 3.0;
  c.dataset.gt_max_dt_s = 1e-300;
  const std::string yaml = ToYaml(c);
  const FurrowConfig back = ParseConfig(yaml, "run.yaml");
  ExpectDatasetEq(back.dataset, c.dataset);
  EXPECT_EQ(ToYaml(back), yaml);
  ExpectDatasetEq(ParseConfig(ToYaml(FurrowConfig()), "run.yaml").dataset, FurrowConfig().dataset);
}

TEST(ToYaml, ListsEveryKeyWithItsValueAndDoc) {
  const std::string yaml = ToYaml(FurrowConfig());
  for (const KeyDoc& k : AllKeys()) {
    const std::string leaf = k.key.substr(k.key.rfind('.') + 1);
    const std::string line = "  " + leaf + ": " + k.default_value + "  # " + k.doc;
    EXPECT_NE(yaml.find(line), std::string::npos) << line << "\nnot in\n" << yaml;
  }
  EXPECT_NE(yaml.find("\ndataset:\n  max_pair_dt_s: 0.002  # "), std::string::npos) << yaml;
}

TEST(AllKeys, DefaultsComeFromTheStructs) {
  const std::vector<KeyDoc> keys = AllKeys();
  ASSERT_GE(keys.size(), 3u);
  EXPECT_EQ(keys[0].key, "dataset.max_pair_dt_s");
  EXPECT_EQ(keys[0].type, "double");
  EXPECT_EQ(keys[0].default_value, "0.002");
  EXPECT_EQ(keys[0].unit, "s");
  EXPECT_EQ(keys[0].range, ">= 0");
  EXPECT_EQ(keys[1].default_value, "0.0");
  EXPECT_EQ(keys[1].range, "[0, 1]");
}

TEST(AllKeys, EveryDefaultIsInsideItsRange) {
  // Parsing each default on its own checks it against its own type and range.
  for (const KeyDoc& k : AllKeys()) {
    EXPECT_NO_THROW(ParseConfig(FlowMapping(k.key, k.default_value), "defaults")) << k.key;
  }
}

}  // namespace
}  // namespace furrow::config
