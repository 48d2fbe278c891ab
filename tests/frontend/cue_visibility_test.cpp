// meta.json's "cue_visible": read from CaseMeta::extra and validated.
#include "bioloc/frontend/cue_visibility.hpp"

#include <gtest/gtest.h>

#include "formats_test_support.hpp"

namespace bioloc {
namespace {

using test::expectInputError;

CaseMeta metaWith(const nlohmann::json& cue) {
  CaseMeta meta;
  meta.extra[kCueVisibleKey] = cue;
  return meta;
}

TEST(CueVisibility, AbsentOrNullMeansAWorldWithoutACue) {
  EXPECT_FALSE(cueVisibility(CaseMeta{}, "meta.json"));
  EXPECT_FALSE(cueVisibility(metaWith(nullptr), "meta.json"));
}

TEST(CueVisibility, ReadsSortedIntervalsThatMayTouch) {
  const auto cue = cueVisibility(metaWith({{1.5, 2.0}, {2.0, 2.0}, {10, 12.25}}), "meta.json");
  ASSERT_TRUE(cue);
  ASSERT_EQ(cue->size(), 3u);
  EXPECT_EQ((*cue)[0].begin, 1.5);
  EXPECT_EQ((*cue)[0].end, 2.0);
  EXPECT_EQ((*cue)[1].begin, 2.0);
  EXPECT_EQ((*cue)[2].end, 12.25);
  const auto empty = cueVisibility(metaWith(nlohmann::json::array()), "meta.json");
  ASSERT_TRUE(empty);
  EXPECT_TRUE(empty->empty());  // a cue never in view
}

TEST(CueVisibility, ReadsTheKeyAsTheSimulatorWritesIt) {
  test::ScratchDir dir;
  const auto path = dir.file("meta.json");
  test::writeBytes(path, R"({"scenario": "global", "cue_visible": [[3, 4.5]]})");
  const CaseMeta meta = readCaseMeta(path);
  const auto cue = cueVisibility(meta, path.string());
  ASSERT_TRUE(cue);
  ASSERT_EQ(cue->size(), 1u);
  EXPECT_EQ((*cue)[0].begin, 3.0);
  EXPECT_EQ((*cue)[0].end, 4.5);
}

TEST(CueVisibility, RejectsEveryOtherShapeNamingTheFile) {
  const std::vector<nlohmann::json> bad = {
      "always",                  // not a list
      {1.0, 2.0},                // a pair, not a list of pairs
      {{1.0, 2.0, 3.0}},         // three numbers
      {{1.0}},                   // one number
      {{"1", 2.0}},              // a string
      {{2.0, 1.0}},              // ends before it starts
      {{1.0, 3.0}, {2.0, 4.0}},  // overlaps the previous one
      {{5.0, 6.0}, {1.0, 2.0}},  // out of order
      nlohmann::json::object(),  // an object
  };
  for (const nlohmann::json& cue : bad) {
    expectInputError([&] { (void)cueVisibility(metaWith(cue), "case/meta.json"); },
                     "case/meta.json", 0);
  }
}

}  // namespace
}  // namespace bioloc
