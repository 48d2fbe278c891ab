// `bioloc compare` draws its figures with the scripts, which read the map and the
// trajectories through the Python module bioloc of the same build.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_process.hpp"

namespace bioloc::test {
namespace {

bool isPng(const fs::path& path) {
  const std::string bytes = readBytes(path);
  return bytes.size() > 1000 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

TEST(CompareFigures, AreDrawnThroughThePythonModule) {
  if (!fs::exists(fs::path(BIOLOC_CLI).parent_path().parent_path() / "python" / "bioloc")) {
    GTEST_SKIP() << "this build has no Python module (BIOLOC_BUILD_PYTHON=OFF)";
  }
  ScratchDir tmp;
  copyShortCase(tmp.file("case"));
  ProcessOptions o;
  o.cwd = tmp.path();
  // A PYTHONPATH that cannot hold bioloc: compare must put its own module first.
  ::setenv("PYTHONPATH", tmp.file("nowhere").c_str(), 1);
  const ProcessResult r = bioloc(
      {"compare", "--case", "case", "--methods", "posecell", "--runs", "1", "--output", "out"}, o);
  ::unsetenv("PYTHONPATH");
  ASSERT_TRUE(r.exited && r.exit_code == 0) << r.describe();
  EXPECT_FALSE(contains(r.output, "no figures")) << r.output;
  EXPECT_FALSE(contains(r.output, "Traceback")) << r.output;
  for (const char* figure : {"trajectories.png", "errors.png"}) {
    EXPECT_TRUE(isPng(tmp.file("out") / figure)) << figure;
  }
}

}  // namespace
}  // namespace bioloc::test
