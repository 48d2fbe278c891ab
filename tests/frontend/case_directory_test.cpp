// CaseMeta (meta.json) round trips and validation; CaseDirectory's file layout.

#include "bioloc/frontend/case_directory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <stdexcept>

#include "formats_test_support.hpp"

namespace bioloc {
namespace {

using test::expectInputError;
using test::ScratchDir;
using test::writeBytes;

TEST(CaseMeta, RoundTripKeepsEveryFieldAndExtraKeys) {
  CaseMeta meta;
  meta.scenario = "kidnap";
  meta.initial_pose = Pose2D{1.0 / 3.0, -2.718281828459045, 0.1};
  meta.initial_sigma = std::array<double, 2>{0.25, 0.05};
  meta.kidnaps = {12.5, 40.125, 40.125, 1e9 + 0.123456};
  meta.extra = {{"source", "freiburg-079"}, {"seed", 7}, {"nested", {{"a", {1, 2, 3}}}}};
  ScratchDir dir;
  const auto path = dir.file("meta.json");
  writeCaseMeta(path, meta);
  EXPECT_FALSE(std::filesystem::exists(dir.file("meta.json.tmp")));
  const CaseMeta back = readCaseMeta(path);
  EXPECT_EQ(back.scenario, "kidnap");
  ASSERT_TRUE(back.initial_pose.has_value());
  EXPECT_EQ(back.initial_pose->x, meta.initial_pose->x);  // JSON numbers round trip exactly
  EXPECT_EQ(back.initial_pose->y, meta.initial_pose->y);
  EXPECT_EQ(back.initial_pose->theta, meta.initial_pose->theta);
  ASSERT_TRUE(back.initial_sigma.has_value());
  EXPECT_EQ(*back.initial_sigma, *meta.initial_sigma);
  EXPECT_EQ(back.kidnaps, meta.kidnaps);
  EXPECT_EQ(back.extra, meta.extra);
}

TEST(CaseMeta, NullAndAbsentOptionalsReadAsEmpty) {
  ScratchDir dir;
  const auto written = dir.file("written.json");
  CaseMeta meta;
  meta.scenario = "global";
  writeCaseMeta(written, meta);
  const CaseMeta back = readCaseMeta(written);
  EXPECT_EQ(back.scenario, "global");
  EXPECT_FALSE(back.initial_pose.has_value());
  EXPECT_FALSE(back.initial_sigma.has_value());
  EXPECT_TRUE(back.kidnaps.empty());
  EXPECT_TRUE(back.extra.empty());

  const auto minimal = dir.file("minimal.json");
  writeBytes(minimal, "{\"scenario\": \"tracking\", \"initial_pose\": [1, 2, 3]}\n");
  const CaseMeta m = readCaseMeta(minimal);
  EXPECT_EQ(m.scenario, "tracking");
  ASSERT_TRUE(m.initial_pose.has_value());
  EXPECT_EQ(m.initial_pose->theta, 3.0);
  EXPECT_FALSE(m.initial_sigma.has_value());
  EXPECT_TRUE(m.kidnaps.empty());
}

TEST(CaseMeta, SyntaxErrorsNameTheLine) {
  ScratchDir dir;
  const auto path = dir.file("syntax.json");
  writeBytes(path, "{\n  \"scenario\": \"global\",\n  \"initial_pose\": [1, 2,, 3]\n}\n");
  expectInputError([&] { readCaseMeta(path); }, path, 3);
  const auto truncated = dir.file("truncated.json");
  writeBytes(truncated, "{\n  \"scenario\": \"global\",\n");
  try {
    readCaseMeta(truncated);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), truncated.string());
    EXPECT_GE(e.line(), 2u) << e.what();
    EXPECT_LE(e.line(), 3u) << e.what();
  }
}

struct BadMeta {
  const char* name;
  const char* json;
};

void PrintTo(const BadMeta& value, std::ostream* os) { *os << value.name; }

class CaseMetaBadInput : public testing::TestWithParam<BadMeta> {};

TEST_P(CaseMetaBadInput, ThrowsInputErrorNamingTheFile) {
  ScratchDir dir;
  const auto path = dir.file(std::string(GetParam().name) + ".json");
  writeBytes(path, GetParam().json);
  expectInputError([&] { readCaseMeta(path); }, path, 0);
}

INSTANTIATE_TEST_SUITE_P(
    EachClass, CaseMetaBadInput,
    testing::Values(
        BadMeta{"not_an_object", "[1, 2, 3]"}, BadMeta{"missing_scenario", "{}"},
        BadMeta{"unknown_scenario", "{\"scenario\": \"teleport\"}"},
        BadMeta{"scenario_not_string", "{\"scenario\": 3}"},
        BadMeta{"pose_too_short", "{\"scenario\": \"tracking\", \"initial_pose\": [1, 2]}"},
        BadMeta{"pose_not_numbers",
                "{\"scenario\": \"tracking\", \"initial_pose\": [1, \"2\", 3]}"},
        BadMeta{"pose_object", "{\"scenario\": \"tracking\", \"initial_pose\": {\"x\": 1}}"},
        BadMeta{"sigma_negative", "{\"scenario\": \"tracking\", \"initial_sigma\": [-1, 0.1]}"},
        BadMeta{"sigma_too_long", "{\"scenario\": \"tracking\", \"initial_sigma\": [1, 2, 3]}"},
        BadMeta{"kidnaps_not_array", "{\"scenario\": \"kidnap\", \"kidnaps\": 5}"},
        BadMeta{"kidnaps_null", "{\"scenario\": \"kidnap\", \"kidnaps\": null}"},
        BadMeta{"kidnaps_unsorted", "{\"scenario\": \"kidnap\", \"kidnaps\": [5, 4]}"},
        BadMeta{"kidnaps_strings", "{\"scenario\": \"kidnap\", \"kidnaps\": [\"5\"]}"}),
    [](const testing::TestParamInfo<BadMeta>& param_info) {
      return std::string(param_info.param.name);
    });

TEST(CaseMeta, MissingFileIsAnInputError) {
  ScratchDir dir;
  expectInputError([&] { readCaseMeta(dir.file("meta.json")); }, dir.file("meta.json"), 0);
}

TEST(CaseMeta, WriteRejectsWhatReadWouldReject) {
  ScratchDir dir;
  const auto path = dir.file("meta.json");
  CaseMeta meta;
  meta.scenario = "somewhere";
  EXPECT_THROW(writeCaseMeta(path, meta), std::invalid_argument);
  meta = CaseMeta{};
  meta.initial_pose = Pose2D{NAN, 0, 0};
  EXPECT_THROW(writeCaseMeta(path, meta), std::invalid_argument);
  meta = CaseMeta{};
  meta.initial_sigma = std::array<double, 2>{0.1, -0.1};
  EXPECT_THROW(writeCaseMeta(path, meta), std::invalid_argument);
  meta = CaseMeta{};
  meta.kidnaps = {3, 2};
  EXPECT_THROW(writeCaseMeta(path, meta), std::invalid_argument);
  meta = CaseMeta{};
  meta.extra = {{"scenario", "global"}};  // would silently override the field
  EXPECT_THROW(writeCaseMeta(path, meta), std::invalid_argument);
  meta = CaseMeta{};
  meta.extra = nlohmann::json::array();
  EXPECT_THROW(writeCaseMeta(path, meta), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(CaseDirectory, NamesTheCaseFiles) {
  const CaseDirectory dir{"/data/case1"};
  EXPECT_EQ(dir.mapYaml(), std::filesystem::path("/data/case1/map.yaml"));
  EXPECT_EQ(dir.runLog(), std::filesystem::path("/data/case1/run.log"));
  EXPECT_EQ(dir.groundTruth(), std::filesystem::path("/data/case1/groundtruth.tum"));
  EXPECT_EQ(dir.meta(), std::filesystem::path("/data/case1/meta.json"));
  EXPECT_EQ(dir.landmarks(), std::filesystem::path("/data/case1/landmarks.txt"));
}

}  // namespace
}  // namespace bioloc
