#include "bioloc/frontend/sim/scenario.hpp"

#include <gtest/gtest.h>

#include "bioloc/core/error.hpp"

namespace bioloc::sim {
namespace {

TEST(Scenario, NamesRoundTrip) {
  for (const Scenario s : {Scenario::Tracking, Scenario::Global, Scenario::Kidnap}) {
    EXPECT_EQ(parseScenario(scenarioName(s)), s);
  }
  EXPECT_EQ(scenarioName(Scenario::Kidnap), "kidnap");
}

TEST(Scenario, UnknownNamesAreRejected) {
  EXPECT_THROW((void)parseScenario("Tracking"), ConfigError);
  EXPECT_THROW((void)parseScenario(""), ConfigError);
}

}  // namespace
}  // namespace bioloc::sim
