// docs/PARAMETERS.md's "Valid ranges" table against the code, through a --config file:
// every parameter of --dump-config has a row, each bound is accepted and a value just
// beyond it is an error at the key's line that names the key. Also: duplicated keys and
// sections, and integers beyond their type.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include "bioloc/frontend/localization_config.hpp"
#include "formats_test_support.hpp"

namespace bioloc {
namespace {

struct DocumentedRange {
  double min = 0.0, max = 0.0;
  bool min_open = false, max_open = false;
  bool zero_also = false;  // "0 or [a, b]"
};

// `section.key` -> range, from the rows "| `key` | range | unit | why |" of the table.
std::map<std::string, DocumentedRange> documentedRanges() {
  const std::string doc = test::readBytes(std::string(BIOLOC_DOCS_DIR) + "/PARAMETERS.md");
  const std::size_t at = doc.find("## Valid ranges");
  EXPECT_NE(at, std::string::npos) << "docs/PARAMETERS.md has no 'Valid ranges' section";
  std::map<std::string, DocumentedRange> ranges;
  if (at == std::string::npos) return ranges;
  const std::regex row(
      R"(^\| `([a-z_]+\.[a-z_0-9]+)` \| (0 or )?([\[(])([-0-9.e]+), ([-0-9.e]+)([\])]) \|)");
  std::istringstream lines(doc.substr(at));
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (!std::regex_search(line, m, row)) continue;
    DocumentedRange r;
    r.zero_also = m[2].matched;
    r.min_open = m[3] == "(";
    r.min = std::strtod(m[4].str().c_str(), nullptr);
    r.max = std::strtod(m[5].str().c_str(), nullptr);
    r.max_open = m[6] == ")";
    EXPECT_TRUE(ranges.emplace(m[1], r).second) << "two rows for " << m[1];
  }
  return ranges;
}

// `section.key` -> default value text, from configToYaml of the defaults.
std::map<std::string, std::string> defaultValues() {
  std::map<std::string, std::string> values;
  std::istringstream lines(configToYaml(LocalizationConfig{}));
  std::string section;
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (line[0] != ' ') {
      section = line.substr(0, line.find(':'));
      continue;
    }
    const std::size_t colon = line.find(':');
    values[section + "." + line.substr(2, colon - 2)] = line.substr(colon + 2);
  }
  return values;
}

std::string text(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// Applies "section:\n  key: value\n"; returns the InputError's message, or "" if accepted.
std::string applyOne(const test::ScratchDir& dir, const std::string& key, const std::string& value,
                     std::size_t* line = nullptr) {
  const auto path = dir.file("one.yaml");
  const std::size_t dot = key.find('.');
  test::writeBytes(path, key.substr(0, dot) + ":\n  " + key.substr(dot + 1) + ": " + value + "\n");
  try {
    LocalizationConfig c;
    applyConfigYaml(path, c);
    return "";
  } catch (const InputError& e) {
    if (line != nullptr) *line = e.line();
    return e.what();
  }
}

bool isRangeError(const std::string& message) {
  return message.find("is outside its valid range") != std::string::npos;
}

TEST(ParameterRangesDoc, EveryNumericParameterHasARow) {
  const auto ranges = documentedRanges();
  for (const auto& [key, value] : defaultValues()) {
    char* end = nullptr;
    std::strtod(value.c_str(), &end);
    const bool numeric = !value.empty() && *end == '\0';  // not a boolean or an enum name
    if (!numeric || key.ends_with(".seed")) continue;     // seeds take any integer
    EXPECT_TRUE(ranges.count(key)) << key << " has no row in docs/PARAMETERS.md's ranges table";
  }
  EXPECT_GT(ranges.size(), 60u);
}

TEST(ParameterRangesDoc, DefaultsLieInsideTheDocumentedRanges) {
  const auto defaults = defaultValues();
  for (const auto& [key, r] : documentedRanges()) {
    ASSERT_TRUE(defaults.count(key)) << key << " is documented but is no parameter";
    const double v = std::strtod(defaults.at(key).c_str(), nullptr);
    const bool inside =
        (r.min_open ? v > r.min : v >= r.min) && (r.max_open ? v < r.max : v <= r.max);
    EXPECT_TRUE(inside || (r.zero_also && v == 0.0)) << key << " default " << v;
  }
}

TEST(ParameterRangesDoc, TheCodeChecksTheDocumentedBounds) {
  test::ScratchDir dir;
  for (const auto& [key, r] : documentedRanges()) {
    SCOPED_TRACE(key);
    // Just outside each end: open ends are themselves outside; integers step by 1.
    const bool integral = std::floor(r.min) == r.min && std::floor(r.max) == r.max &&
                          defaultValues().at(key).find_first_of(".e") == std::string::npos;
    const double below = r.min_open ? r.min
                         : integral ? r.min - 1.0
                                    : r.min - 1e-6 * std::max(1.0, std::abs(r.min));
    const double above = r.max_open ? r.max
                         : integral ? r.max + 1.0
                                    : r.max + 1e-6 * std::max(1.0, std::abs(r.max));
    for (const double outside : {below, above}) {
      if (r.zero_also && outside == 0.0) continue;
      std::size_t line = 0;
      const std::string message = applyOne(dir, key, text(outside), &line);
      EXPECT_NE(message.find(key), std::string::npos) << text(outside) << ": " << message;
      EXPECT_EQ(line, 2u) << message;
    }
    // The closed ends themselves are valid (other parameters may disagree with them, e.g.
    // min_particles at its maximum: that is no range error).
    if (!r.min_open) {
      EXPECT_FALSE(isRangeError(applyOne(dir, key, text(r.min)))) << r.min;
    }
    if (!r.max_open) {
      EXPECT_FALSE(isRangeError(applyOne(dir, key, text(r.max)))) << r.max;
    }
  }
}

TEST(ParameterRangesDoc, ARangeErrorIsAtTheLineOfItsKey) {
  test::ScratchDir dir;
  const auto path = dir.file("c.yaml");
  test::writeBytes(path,
                   "mcl:\n  alpha1: 0.1\nposecell:\n  observation_gamma: 3\n"
                   "  excitation_sigma_xy: 1000\n");
  test::expectInputError(
      [&] {
        LocalizationConfig c;
        applyConfigYaml(path, c);
      },
      path, 5);
}

TEST(ConfigDuplicateKeys, ASecondValueForAKeyIsAnErrorAtItsLine) {
  test::ScratchDir dir;
  const auto path = dir.file("dup.yaml");
  test::writeBytes(path, "posecell:\n  cell_size_xy: 0.1\n  max_beams: 30\n  cell_size_xy: 0.3\n");
  test::expectInputError(
      [&] {
        LocalizationConfig c;
        applyConfigYaml(path, c);
      },
      path, 4);
}

TEST(ConfigDuplicateKeys, ASectionGivenTwiceIsAnErrorAtItsLine) {
  test::ScratchDir dir;
  const auto path = dir.file("dup.yaml");
  test::writeBytes(path, "mcl:\n  alpha1: 0.1\nposecell:\n  max_beams: 30\nmcl:\n  alpha2: 0.3\n");
  test::expectInputError(
      [&] {
        LocalizationConfig c;
        applyConfigYaml(path, c);
      },
      path, 5);
}

TEST(ConfigIntegers, ValuesBeyondTheFieldTypeAreErrorsNotWrapped) {
  test::ScratchDir dir;
  // 2^32 + 5 used to be cast to int: 5 refinement iterations, silently.
  std::size_t line = 0;
  const std::string message = applyOne(dir, "posecell.refinement_iterations", "4294967301", &line);
  EXPECT_NE(message.find("posecell.refinement_iterations"), std::string::npos) << message;
  EXPECT_EQ(line, 2u);
}

}  // namespace
}  // namespace bioloc
