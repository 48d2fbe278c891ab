// `bioloc simulate --world campus` and its size options: a bad value is one line of error
// and exit 2, and nothing is written; a good one writes the case.
#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <vector>

#include "cli_process.hpp"
#include "support/scratch_files.hpp"

namespace bioloc::test {
namespace {

struct BadOption {
  std::vector<std::string> args;
  const char* named;  // what the error line names
};

// gtest prints a parameter it cannot print as its bytes; show the options instead.
void PrintTo(const BadOption& option, std::ostream* out) {
  for (const std::string& arg : option.args) *out << arg << ' ';
  *out << "-> names " << option.named;
}

class SimulateBadOption : public ::testing::TestWithParam<BadOption> {};

TEST_P(SimulateBadOption, IsOneLineOfErrorAndWritesNothing) {
  ScratchDir dir;
  std::vector<std::string> args{"simulate", "--quiet", "--output", dir.file("case").string()};
  args.insert(args.end(), GetParam().args.begin(), GetParam().args.end());
  const ProcessResult r = bioloc(args);
  EXPECT_TRUE(r.exited && r.exit_code == 2) << r.describe();
  EXPECT_TRUE(isOneLineErrorNaming(r, GetParam().named)) << r.describe();
  EXPECT_FALSE(fs::exists(dir.file("case")));
}

INSTANTIATE_TEST_SUITE_P(
    Campus, SimulateBadOption,
    ::testing::Values(BadOption{{"--world", "campus", "--free-area", "99"}, "--free-area"},
                      BadOption{{"--world", "campus", "--free-area", "100001"}, "--free-area"},
                      BadOption{{"--world", "campus", "--free-area", "nan"}, "--free-area"},
                      BadOption{{"--world", "campus", "--free-area", "lots"}, "--free-area"},
                      BadOption{{"--world", "maze", "--free-area", "500"}, "campus"},
                      BadOption{{"--map-resolution", "0"}, "--map-resolution"},
                      BadOption{{"--map-resolution", "2"}, "--map-resolution"},
                      BadOption{{"--world", "campus", "--free-area", "100000", "--map-resolution",
                                 "0.01"},
                                "resolution"},
                      BadOption{{"--cruise-speed", "1.0,0.5"}, "cruise"},
                      BadOption{{"--cruise-speed", "-1,0.5"}, "--cruise-speed"}));

TEST(SimulateCampus, WritesACaseOfTheRequestedSize) {
  ScratchDir dir;
  const ProcessResult r =
      bioloc({"simulate", "--world", "campus", "--free-area", "400", "--map-resolution", "0.1",
              "--gzip-log", "--duration", "5", "--beams", "36", "--quiet", "--output",
              dir.file("case").string()});
  ASSERT_TRUE(r.exited && r.exit_code == 0) << r.describe();
  EXPECT_TRUE(contains(r.output, "world campus")) << r.output;
  EXPECT_TRUE(fs::exists(dir.file("case") / "run.log.gz"));
  EXPECT_FALSE(fs::exists(dir.file("case") / "run.log"));
  EXPECT_TRUE(contains(readBytes(dir.file("case") / "map.yaml"), "resolution: 0.1"));
  EXPECT_TRUE(contains(readBytes(dir.file("case") / "meta.json"), "\"free_area\": 400.0"));
}

}  // namespace
}  // namespace bioloc::test
