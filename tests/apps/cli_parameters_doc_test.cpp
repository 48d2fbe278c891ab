// docs/PARAMETERS.md shows the default parameters as `bioloc localize --dump-config`
// prints them; this keeps the page from going stale when a parameter is added or a
// default changes.
#include <gtest/gtest.h>

#include <string>

#include "cli_test_support.hpp"

namespace bioloc::test {
namespace {

// The body of the first ```yaml block after `heading` in a Markdown text; empty if none.
std::string yamlBlockAfter(const std::string& markdown, const std::string& heading) {
  const std::size_t at = markdown.find(heading);
  if (at == std::string::npos) return {};
  const std::string open = "```yaml\n";
  const std::size_t begin = markdown.find(open, at);
  if (begin == std::string::npos) return {};
  const std::size_t body = begin + open.size();
  const std::size_t end = markdown.find("\n```", body - 1);
  if (end == std::string::npos) return {};
  return markdown.substr(body, end + 1 - body);
}

TEST(CliParametersDoc, DefaultsBlockIsTheDumpOfTheDefaults) {
  const std::string doc = readBytes(std::string(BIOLOC_DOCS_DIR) + "/PARAMETERS.md");
  ASSERT_FALSE(doc.empty()) << "cannot read docs/PARAMETERS.md";
  const std::string block = yamlBlockAfter(doc, "## The defaults");
  ASSERT_FALSE(block.empty()) << "docs/PARAMETERS.md has no ```yaml block after its defaults "
                                 "heading";
  const CommandResult dump = runBioloc("localize --dump-config");
  ASSERT_EQ(dump.exit_code, 0) << dump.output;
  EXPECT_EQ(block, dump.output)
      << "docs/PARAMETERS.md is stale: paste `bioloc localize --dump-config` into its block";
}

}  // namespace
}  // namespace bioloc::test
