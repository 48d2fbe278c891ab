// End-to-end: `bioloc evaluate --status [--hypotheses]` on a hand-made run whose metrics are
// worked out by hand, the JSON it writes, and the inputs it refuses.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bioloc/frontend/case_directory.hpp"
#include "bioloc/frontend/status_log.hpp"
#include "bioloc/frontend/tum_io.hpp"
#include "cli_test_support.hpp"

namespace bioloc::test {
namespace {

// 10 s at 10 Hz along x, a kidnap at 5.0 s. The estimate holds the truth 0.05 m off,
// except 5.0 < t < 6.0 (1 m off, still "tracking": confidently wrong) and 6.0 <= t < 7.0
// (1 m off, "lost"). The cue is in view from 6.5 s to 7.0 s.
struct HandMadeRun {
  TempDir dir;
  std::string truth = dir.file("truth.tum");
  std::string estimate = dir.file("est.tum");
  std::string status = dir.file("status.csv");
  std::string hypotheses = dir.file("hypotheses.csv");
  std::string meta = dir.file("meta.json");
  std::string json = dir.file("result.json");

  HandMadeRun() {
    Trajectory t;
    Trajectory e;
    std::vector<StatusRecord> rows;
    std::vector<HypothesisRecord> hyps;
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    cov(0, 0) = cov(1, 1) = 0.0025;
    cov(2, 2) = 0.01;
    for (int i = 0; i < 100; ++i) {
      const double s = i / 10.0;
      t.push_back({s, {s, 0.0, 0.0}});
      const bool off = i > 50 && i < 70;
      e.push_back({s, {s, off ? 1.0 : 0.05, 0.0}});
      const auto said = i >= 60 && i < 70 ? LocalizationStatus::Lost : LocalizationStatus::Tracking;
      rows.push_back({s, said, 0.8, cov, 1});
      hyps.push_back({s, 1, e.back().pose, 0.6});
      // From 6.2 s the second hypothesis holds the truth.
      if (i >= 62) hyps.push_back({s, 2, {s + 0.1, 0.0, 0.0}, 0.3});
    }
    writeTum(truth, t);
    writeTum(estimate, e);
    writeStatusCsv(status, rows);
    writeHypothesesCsv(hypotheses, hyps);
    CaseMeta m;
    m.scenario = "kidnap";
    m.kidnaps = {5.0};
    m.extra["cue_visible"] = {{6.5, 7.0}};
    writeCaseMeta(meta, m);
  }

  [[nodiscard]] std::string base() const {
    return "evaluate --estimate " + estimate + " --groundtruth " + truth + " --meta " + meta;
  }
};

nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

TEST(CliEvaluateStatus, ReportsTheHandComputedMetrics) {
  HandMadeRun run;
  const CommandResult r = runBioloc(run.base() + " --status " + run.status + " --hypotheses " +
                                    run.hypotheses + " --json " + run.json);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("confidently wrong"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("kidnap at 5.00 s: detected (not tracking) after 1.00 s"),
            std::string::npos)
      << r.output;
  const nlohmann::json j = readJson(run.json);
  // The keys evaluate wrote before are all still there.
  for (const char* key : {"whole_run", "after_convergence", "convergence", "kidnaps", "unmatched",
                          "missing_groundtruth", "coverage"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  const nlohmann::json& s = j.at("status");
  EXPECT_EQ(s.at("poses"), 100);
  EXPECT_EQ(s.at("scored"), 100);
  EXPECT_EQ(s.at("confidently_wrong_poses"), 9);  // 5.1 .. 5.9
  EXPECT_NEAR(s.at("confidently_wrong").get<double>(), 0.09, 1e-12);
  EXPECT_NEAR(s.at("share").at("tracking").get<double>(), 0.9, 1e-12);
  EXPECT_NEAR(s.at("share").at("lost").get<double>(), 0.1, 1e-12);
  EXPECT_EQ(s.at("share").at("ambiguous"), 0.0);
  // NEES 1 on 81 tracking poses 0.05 m off, 1² / 0.0025 = 400 on the 9 wrong ones.
  const double mean = (81 * 1.0 + 9 * 400.0) / 90.0;
  EXPECT_EQ(s.at("nees").at("n"), 90);
  EXPECT_NEAR(s.at("nees").at("mean").get<double>(), mean, 1e-6);
  EXPECT_NEAR(s.at("nees").at("coverage_95").get<double>(), 81.0 / 90.0, 1e-12);
  EXPECT_NEAR(s.at("nees_position").at("mean").get<double>(), mean, 1e-6);
  ASSERT_EQ(s.at("kidnap_detection").size(), 1u);
  EXPECT_NEAR(s.at("kidnap_detection")[0].at("delay_s").get<double>(), 1.0, 1e-9);
  ASSERT_EQ(s.at("hypotheses").size(), 2u);
  EXPECT_EQ(s.at("hypotheses")[0].at("start"), true);
  EXPECT_NEAR(s.at("hypotheses")[0].at("delay_s").get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(s.at("hypotheses")[1].at("delay_s").get<double>(), 1.2, 1e-9);
  ASSERT_EQ(s.at("cue").size(), 2u);
  EXPECT_TRUE(s.at("cue")[0].at("sighting").is_null());  // not in view before the kidnap
  EXPECT_EQ(s.at("cue")[0].at("scored_before"), 51);     // 0.0 .. 5.0
  EXPECT_NEAR(s.at("cue")[1].at("sighting").get<double>(), 6.5, 1e-12);
  EXPECT_NEAR(s.at("cue")[1].at("delay_s").get<double>(), 0.5, 1e-9);  // tracking again at 7.0
  EXPECT_EQ(s.at("cue")[1].at("scored_before"), 14);                   // 5.1 .. 6.4
  EXPECT_EQ(s.at("cue")[1].at("wrong_before"), 9);
}

TEST(CliEvaluateStatus, WithoutStatusTheJsonHasNoStatusAndWithoutHypothesesNoneAreScored) {
  HandMadeRun run;
  CommandResult r = runBioloc(run.base() + " --json " + run.json);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(readJson(run.json).contains("status"));
  r = runBioloc(run.base() + " --status " + run.status + " --json " + run.json);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(readJson(run.json).at("status").at("hypotheses").is_null());
}

TEST(CliEvaluateStatus, AStatusFileThatDoesNotPairWithTheEstimateIsBadInput) {
  HandMadeRun run;
  std::vector<StatusRecord> rows = readStatusCsv(run.status);
  rows.pop_back();
  writeStatusCsv(run.status, rows);
  CommandResult r = runBioloc(run.base() + " --status " + run.status + " --json " + run.json);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(run.status + ": has 99 rows"), std::string::npos) << r.output;
  rows = readStatusCsv(run.dir.file("status.csv"));
  rows.push_back(rows.back());
  rows[4].stamp += 0.01;  // row 5 is line 6
  writeStatusCsv(run.status, rows);
  r = runBioloc(run.base() + " --status " + run.status);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(run.status + ":6: stamp"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(run.json));
}

TEST(CliEvaluateStatus, BadFilesAndOptionsAreRefusedBeforeAnyScoring) {
  HandMadeRun run;
  writeBytes(run.hypotheses, std::string(kHypothesesCsvHeader) + "\n0,2,0,0,0,0.5\n");
  CommandResult r = runBioloc(run.base() + " --status " + run.status + " --hypotheses " +
                              run.hypotheses + " --json " + run.json);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(run.hypotheses + ":2: rank 2"), std::string::npos) << r.output;
  // --hypotheses alone is a usage error.
  r = runBioloc(run.base() + " --hypotheses " + run.hypotheses);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--status"), std::string::npos) << r.output;
  // cue_visible is checked.
  CaseMeta m = readCaseMeta(run.meta);
  m.extra["cue_visible"] = {{7.0, 6.5}};
  writeCaseMeta(run.meta, m);
  r = runBioloc(run.base() + " --status " + run.status + " --json " + run.json);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(run.meta + ": \"cue_visible\""), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(run.json));
}

}  // namespace
}  // namespace bioloc::test
